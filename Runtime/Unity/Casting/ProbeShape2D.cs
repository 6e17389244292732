using System;
using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// One primitive that a <see cref="PhysicsShapeCaster"/> or <see cref="PhysicsColliderCaster"/> sweeps through a PhysicsScene2D:
    /// a ray, circle, capsule or box, placed at <see cref="Offset"/> from the probe centre (the point the core predicts, the body's
    /// centre of mass). The shape keeps its angle during the flight: rotation is not predicted (freeze the body's rotation).
    /// Factories never throw; an unusable shape reports <see cref="IsValid"/> false and the prediction returns
    /// <see cref="LandingStatus.UnsupportedProbe"/>.
    /// </summary>
    internal readonly struct ProbeShape2D
    {
        /// <summary>Which primitive; never <see cref="CastShape.AttachedColliders"/>.</summary>
        public readonly CastShape Kind;

        /// <summary>World-space offset from the probe centre to the shape's centre (the ray's origin), in world units.</summary>
        public readonly Vector2 Offset;

        /// <summary>Circle radius (world units); 0 for the other kinds.</summary>
        public readonly float Radius;

        /// <summary>Capsule or box size (total width and height, world units); zero for the other kinds.</summary>
        public readonly Vector2 Size;

        /// <summary>Capsule or box rotation, degrees counter-clockwise.</summary>
        public readonly float Angle;

        /// <summary>Capsule axis.</summary>
        public readonly CapsuleDirection2D Direction;

        ProbeShape2D(CastShape kind, Vector2 offset, float radius, Vector2 size, float angle, CapsuleDirection2D direction)
        {
            Kind = kind;
            Offset = offset;
            Radius = radius;
            Size = size;
            Angle = angle;
            Direction = direction;
        }

        /// <summary>A ray (a point probe) starting at <paramref name="offset"/> from the probe centre.</summary>
        /// <param name="offset">World-space offset, e.g. from the centre of mass to the feet.</param>
        /// <returns>The shape.</returns>
        public static ProbeShape2D Ray(Vector2 offset) => new ProbeShape2D(CastShape.Ray, offset, 0f, default, 0f, default);

        /// <summary>A circle.</summary>
        /// <param name="offset">World-space offset of its centre from the probe centre.</param>
        /// <param name="radius">Radius in world units; must be finite and &gt; 0 for <see cref="IsValid"/>.</param>
        /// <returns>The shape.</returns>
        public static ProbeShape2D Circle(Vector2 offset, float radius) => new ProbeShape2D(CastShape.Circle, offset, radius, default, 0f, default);

        /// <summary>A capsule.</summary>
        /// <param name="offset">World-space offset of its centre from the probe centre.</param>
        /// <param name="size">Total width and height (world units, both finite and &gt; 0).</param>
        /// <param name="direction">Capsule axis.</param>
        /// <param name="angle">Rotation in degrees counter-clockwise.</param>
        /// <returns>The shape.</returns>
        public static ProbeShape2D Capsule(Vector2 offset, Vector2 size, CapsuleDirection2D direction, float angle) =>
            new ProbeShape2D(CastShape.Capsule, offset, 0f, size, angle, direction);

        /// <summary>A box.</summary>
        /// <param name="offset">World-space offset of its centre from the probe centre.</param>
        /// <param name="size">Width and height (world units, both finite and &gt; 0).</param>
        /// <param name="angle">Rotation in degrees counter-clockwise.</param>
        /// <returns>The shape.</returns>
        public static ProbeShape2D Box(Vector2 offset, Vector2 size, float angle) => new ProbeShape2D(CastShape.Box, offset, 0f, size, angle, default);

        /// <summary>
        /// The primitive equivalent to an attached collider at its current world pose: CircleCollider2D (radius × the larger of
        /// |lossyScale.x|, |lossyScale.y|), CapsuleCollider2D and BoxCollider2D (size × |lossyScale|; a box's edge radius grows it
        /// by 2 × edgeRadius, a square-cornered superset of the rounded box). Other collider types are not supported.
        /// </summary>
        /// <param name="collider">The collider (null gives false). Whether it is enabled or a trigger is not checked here.</param>
        /// <param name="probeCentre">The probe centre the offset is measured from (world units, the body's centre of mass).</param>
        /// <param name="shape">The shape; default when the method returns false.</param>
        /// <returns>False for a null or unsupported collider (Polygon, Edge, Composite, Custom ...).</returns>
        public static bool TryFromCollider(Collider2D collider, Vector2 probeCentre, out ProbeShape2D shape)
        {
            shape = default;
            if (collider == null)
                return false;
            Transform t = collider.transform;
            Vector2 centre = t.TransformPoint(collider.offset);
            Vector3 scale = t.lossyScale;
            float sx = Math.Abs(scale.x), sy = Math.Abs(scale.y);
            float angle = t.eulerAngles.z;
            switch (collider)
            {
                case CircleCollider2D circle:
                    shape = Circle(centre - probeCentre, circle.radius * Math.Max(sx, sy));
                    return true;
                case CapsuleCollider2D capsule:
                    shape = Capsule(centre - probeCentre, new Vector2(capsule.size.x * sx, capsule.size.y * sy), capsule.direction, angle);
                    return true;
                case BoxCollider2D box:
                    float grow = 2f * Math.Max(0f, box.edgeRadius);
                    shape = Box(centre - probeCentre, new Vector2(box.size.x * sx + grow, box.size.y * sy + grow), angle);
                    return true;
                default:
                    return false;
            }
        }

        /// <summary>True when every value is finite and the sizes are positive (a ray only needs a finite offset).</summary>
        public bool IsValid
        {
            get
            {
                if (!Finite(Offset.x) || !Finite(Offset.y) || !Finite(Angle))
                    return false;
                switch (Kind)
                {
                    case CastShape.Ray: return true;
                    case CastShape.Circle: return Finite(Radius) && Radius > 0f;
                    case CastShape.Capsule:
                    case CastShape.Box: return Finite(Size.x) && Finite(Size.y) && Size.x > 0f && Size.y > 0f;
                    default: return false;
                }
            }
        }

        /// <summary>
        /// One Unity query for this shape grown by <paramref name="inflation"/>: a ray becomes a circle of that radius, a circle's
        /// radius grows by it, a capsule's and a box's size by twice it (exact for the capsule, a superset at a box's corners).
        /// </summary>
        internal int Cast(PhysicsScene2D scene, Vector2 origin, Vector2 direction, float distance, float inflation,
            ContactFilter2D filter, RaycastHit2D[] results)
        {
            Vector2 grow = new Vector2(2f * inflation, 2f * inflation);
            switch (Kind)
            {
                case CastShape.Ray:
                    return inflation > 0f
                        ? scene.CircleCast(origin, inflation, direction, distance, filter, results)
                        : scene.Raycast(origin, direction, distance, filter, results);
                case CastShape.Circle:
                    return scene.CircleCast(origin, Radius + inflation, direction, distance, filter, results);
                case CastShape.Capsule:
                    return scene.CapsuleCast(origin, Size + grow, Direction, Angle, direction, distance, filter, results);
                case CastShape.Box:
                    return scene.BoxCast(origin, Size + grow, Angle, direction, distance, filter, results);
                default:
                    return 0;
            }
        }

        /// <summary>
        /// This shape described as Box2D sums contact distances: a circle's or capsule's radius less <paramref name="skin"/>, to be
        /// cast with <paramref name="skin"/> more contact skin (only the sum of radii and skins decides a contact, and Box2D's
        /// time-of-impact target then matches the core's). Rays and boxes, whose own rounding is at most a skin, are unchanged.
        /// A round shape thinner than two skins keeps at least half its radius.
        /// </summary>
        /// <param name="skin">The skin to move from the shape into the contact skin (≥ 0).</param>
        /// <returns>The shape to cast.</returns>
        internal ProbeShape2D WithoutSkin(float skin)
        {
            switch (Kind)
            {
                case CastShape.Circle:
                    return Circle(Offset, Math.Max(Radius - skin, 0.5f * Radius));
                case CastShape.Capsule:
                    var size = new Vector2(Math.Max(Size.x - 2f * skin, 0.5f * Size.x), Math.Max(Size.y - 2f * skin, 0.5f * Size.y));
                    return Capsule(Offset, size, Direction, Angle);
                default:
                    return this;
            }
        }

        /// <summary>
        /// The colliders the probe, inflated by <paramref name="inflation"/>, overlaps at <paramref name="origin"/>: an overlap
        /// query, which <c>Physics2D.queriesStartInColliders</c> does not affect. Allocation-free.
        /// </summary>
        /// <param name="scene">The physics scene to query.</param>
        /// <param name="origin">The probe's centre.</param>
        /// <param name="inflation">Added to the shape on every side, ≥ 0.</param>
        /// <param name="filter">Which colliders count.</param>
        /// <param name="results">Caller-owned buffer.</param>
        /// <returns>Colliders written to <paramref name="results"/>.</returns>
        internal int Overlap(PhysicsScene2D scene, Vector2 origin, float inflation, ContactFilter2D filter, Collider2D[] results)
        {
            Vector2 grow = new Vector2(2f * inflation, 2f * inflation);
            switch (Kind)
            {
                case CastShape.Ray:
                    return inflation > 0f
                        ? scene.OverlapCircle(origin, inflation, filter, results)
                        : scene.OverlapPoint(origin, filter, results);
                case CastShape.Circle:
                    return scene.OverlapCircle(origin, Radius + inflation, filter, results);
                case CastShape.Capsule:
                    return scene.OverlapCapsule(origin, Size + grow, Direction, Angle, filter, results);
                case CastShape.Box:
                    return scene.OverlapBox(origin, Size + grow, Angle, filter, results);
                default:
                    return 0;
            }
        }

        static bool Finite(float value) => !float.IsNaN(value) && !float.IsInfinity(value);
    }
}
