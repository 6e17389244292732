using System;
using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// Plans where the two feet go for a predicted landing. The feet are spread along the landing surface's tangent, then each is
    /// dropped onto the real ground by a short cast, so slopes, uneven ground and step edges give each foot its own height and tilt.
    /// Pure given the caster; no allocation, no exceptions.
    /// </summary>
    public static class LandingFootPlacement
    {
        /// <summary>cos 80°: the gravity probe axis is used only when gravity is within 80° of −normal (points into the surface).</summary>
        const float k_MinGravityIntoSurface = 0.17364818f;

        /// <summary>
        /// Places both feet for <paramref name="contact"/>.
        /// <list type="number">
        /// <item><description>Tentative points: contact ± tangent · <see cref="LandingFootSettings.StanceWidth"/>/2, on the tangent line.</description></item>
        /// <item><description>Each is probed with one exact point sweep from <see cref="LandingFootSettings.ProbeHeight"/> above it to
        /// <see cref="LandingFootSettings.ProbeDepth"/> below it, along the probe axis (gravity, or −normal when gravity is zero or more than
        /// 80° away from −normal; or −normal by setting). A hit moves the foot onto the surface and takes its normal; a miss, a probe that
        /// starts inside a solid, an unsupported probe or a zero-length probe keep the tangent-line point and the landing normal.</description></item>
        /// <item><description>Each foot's rotation turns +Y onto its normal; the weight comes from the time to land.</description></item>
        /// </list>
        /// Pass a point-probe caster for exact foot heights: an inflated probe reports its contact point, found earlier on edges.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; a struct caster is neither boxed nor copied.</typeparam>
        /// <param name="caster">Casts against the world (at most two casts).</param>
        /// <param name="contact">The landing to prepare for.</param>
        /// <param name="settings">Stance, probes, lead time and crouch.</param>
        /// <returns>The feet; on invalid input a fallback with a status (see <see cref="LandingFeetStatus"/>).</returns>
        public static LandingFeet Place<TCaster>(ref TCaster caster, in LandingContact contact, in LandingFootSettings settings)
            where TCaster : ISegmentCaster
        {
            Vector2 point = contact.Point;
            if (settings.Validate() != FootSettingsProblem.None)
                return Fallback(LandingFeetStatus.InvalidSettings, point);
            if (!Finite.IsWithin(point, FootPlacementLimits.MaxCoordinate) || !Finite.IsFinite(contact.TimeToLand)
                || !Finite.IsFinite(contact.ImpactVelocity) || !Finite.IsFinite(contact.Gravity)
                || !TryNormalize(contact.Normal, out Vector2 normal))
                return Fallback(LandingFeetStatus.InvalidContact, point);

            // The tangent is the normal turned clockwise (+X on ground facing +Y); the probe axis is the unit "down" of the casts.
            var tangent = new Vector2(normal.Y, -normal.X);
            Vector2 down = -normal;
            if (settings.ProbeAxis == FootProbeAxis.Gravity && TryNormalize(contact.Gravity, out Vector2 gravityDown)
                && Vector2.Dot(gravityDown, normal) < -k_MinGravityIntoSurface)
                down = gravityDown;

            Vector2 halfStance = tangent * (0.5f * settings.StanceWidth);
            FootTarget left = ProbeFoot(ref caster, point - halfStance, normal, down, settings.ProbeHeight, settings.ProbeDepth);
            FootTarget right = ProbeFoot(ref caster, point + halfStance, normal, down, settings.ProbeHeight, settings.ProbeDepth);
            float speed = LandingCurves.NormalImpactSpeed(contact.ImpactVelocity, normal);
            return new LandingFeet(
                LandingFeetStatus.Placed, left, right, settings.BlendWeight(contact.TimeToLand), normal, tangent, -down, speed);
        }

        /// <summary>
        /// World Z rotation (radians, counterclockwise positive, in [−π, π]) that turns +Y onto <paramref name="unitNormal"/>:
        /// rotating (0, 1) by θ gives (−sin θ, cos θ), so θ = atan2(−n.x, n.y). A zero or non-finite normal gives 0.
        /// </summary>
        /// <param name="unitNormal">Surface normal (unit length expected).</param>
        /// <returns>The rotation in radians.</returns>
        public static float RotationFromNormal(Vector2 unitNormal)
        {
            if (!Finite.IsFinite(unitNormal) || unitNormal == Vector2.Zero)
                return 0f;
            return MathF.Atan2(-unitNormal.X, unitNormal.Y);
        }

        static FootTarget ProbeFoot<TCaster>(
            ref TCaster caster, Vector2 tentative, Vector2 normal, Vector2 down, float height, float depth)
            where TCaster : ISegmentCaster
        {
            if (height + depth > 0f && caster.SupportsProbe)
            {
                var query = new SweepQuery(tentative - down * height, tentative + down * depth, 0f, false);
                if (caster.Cast(in query, out CastHit hit) && !hit.StartedInside
                    && Finite.IsWithin(hit.Point, FootPlacementLimits.MaxCoordinate))
                {
                    Vector2 hitNormal = TryNormalize(hit.Normal, out Vector2 unit) ? unit : normal;
                    return new FootTarget(hit.Point, hitNormal, RotationFromNormal(hitNormal), true, hit.SurfaceId);
                }
            }

            return new FootTarget(tentative, normal, RotationFromNormal(normal), false, 0);
        }

        static LandingFeet Fallback(LandingFeetStatus status, Vector2 point)
        {
            Vector2 at = Finite.IsWithin(point, FootPlacementLimits.MaxCoordinate) ? point : Vector2.Zero;
            var up = new Vector2(0f, 1f);
            var foot = new FootTarget(at, up, 0f, false, 0);
            return new LandingFeet(status, foot, foot, 0f, up, new Vector2(1f, 0f), up, 0f);
        }

        static bool TryNormalize(Vector2 v, out Vector2 unit)
        {
            double length = Math.Sqrt((double)v.X * v.X + (double)v.Y * v.Y);
            if (length > 1e-20 && !double.IsInfinity(length) && !double.IsNaN(length))
            {
                unit = new Vector2((float)(v.X / length), (float)(v.Y / length));
                return true;
            }

            unit = default;
            return false;
        }
    }
}
