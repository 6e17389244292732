using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// The per-frame pose step of a two-legged landing rig, after <see cref="LandingFootPlacement"/> has planted the feet: the
    /// pelvis drop that lets the lower foot reach, then for each leg the blend from the air pose to the planted ankle by the IK
    /// weight, fed to <see cref="TwoBoneIk"/>. The crouch (<see cref="LandingFootSettings.CrouchDepth"/>) is added to the drop by
    /// the caller. Pure, allocation-free, never throws; non-finite input gives finite output (see each method).
    /// </summary>
    /// <remarks>
    /// A frame of a rig: <c>drop = HipDrop(weight, DropToReach(front…), DropToReach(back…))</c>, lower the pelvis by crouch + drop,
    /// then <c>Solve</c> each leg from where its hip now is.
    /// </remarks>
    public static class LandingLegPose
    {
        /// <summary>
        /// Fraction of the full leg that <see cref="DropToReach"/> aims for: the drop leaves the knee slightly bent, away from the
        /// fully straight leg where the IK's knee snaps.
        /// </summary>
        public const float ComfortableReach = 0.97f;

        /// <summary>The ankle of a foot planted on <paramref name="foot"/>: <c>position + normal · ankleHeight</c> (world units).</summary>
        /// <param name="foot">The foot target from <see cref="LandingFootPlacement.Place"/>.</param>
        /// <param name="ankleHeight">Ankle above the sole (world units); negative or NaN counts as 0.</param>
        /// <returns>The ankle position; the foot position itself when the height is 0.</returns>
        public static Vector2 PlantedAnkle(in FootTarget foot, float ankleHeight) =>
            foot.Position + foot.Normal * NonNegative(ankleHeight);

        /// <summary>
        /// How far the hip must drop along −<paramref name="up"/> for the ankle to come within <see cref="ComfortableReach"/> of the
        /// full leg.
        /// </summary>
        /// <param name="restHip">The hip joint with the pelvis at rest (world units).</param>
        /// <param name="plantedAnkle">Where the ankle is planted (world units), e.g. from <see cref="PlantedAnkle"/>.</param>
        /// <param name="up">Unit up (−gravity direction).</param>
        /// <param name="legLength">Upper + lower bone length (world units).</param>
        /// <returns>The drop d (world units, ≥ 0): 0 when the ankle is already within reach, or for non-finite input.</returns>
        public static float DropToReach(Vector2 restHip, Vector2 plantedAnkle, Vector2 up, float legLength)
        {
            // With v = ankle − hip and R the comfortable reach, the lowered hip reaches when |v + d·up|² = R²:
            //   d² + 2(v·up)·d + |v|² − R² = 0,   smaller root   d = −(v·up) − √((v·up)² − |v|² + R²).
            // Without a real root (the ankle is farther than R sideways) the closest approach d = −(v·up) is taken.
            Vector2 v = plantedAnkle - restHip;
            float along = Vector2.Dot(v, up);
            float reach = ComfortableReach * legLength;
            float discriminant = along * along - v.LengthSquared() + reach * reach;
            float drop = discriminant >= 0f ? -along - System.MathF.Sqrt(discriminant) : -along;
            return drop > 0f && Finite.IsFinite(drop) ? drop : 0f;
        }

        /// <summary>
        /// The pelvis drop of a two-legged rig: the larger of the two legs' <see cref="DropToReach"/>, capped at
        /// <see cref="LandingLegSettings.MaxHipDrop"/>, scaled by the weight so it eases in and out with the feet.
        /// </summary>
        /// <param name="settings">Gives <see cref="LandingLegSettings.MaxHipDrop"/> (negative or NaN counts as 0).</param>
        /// <param name="weight">IK weight, clamped to [0, 1] (NaN counts as 0).</param>
        /// <param name="frontDrop">One leg's needed drop (world units); negative or NaN counts as 0.</param>
        /// <param name="backDrop">The other leg's needed drop (world units); negative or NaN counts as 0.</param>
        /// <returns><c>weight · min(max(frontDrop, backDrop), MaxHipDrop)</c> (world units, ≥ 0; +∞ drops are capped).</returns>
        public static float HipDrop(in LandingLegSettings settings, float weight, float frontDrop, float backDrop)
        {
            float needed = System.Math.Max(NonNegative(frontDrop), NonNegative(backDrop));
            return Unit(weight) * System.Math.Min(needed, NonNegative(settings.MaxHipDrop));
        }

        /// <summary>The knee side for the way the character faces: <paramref name="bendFacingRight"/> itself facing +X, mirrored facing −X.</summary>
        /// <param name="bendFacingRight">The knee side while facing +X; an undefined value counts as counterclockwise.</param>
        /// <param name="facingRight">True when the character faces +X.</param>
        /// <returns>The knee side to pass to <see cref="Solve"/>.</returns>
        public static BendDirection FacingBend(BendDirection bendFacingRight, bool facingRight)
        {
            BendDirection bend = bendFacingRight == BendDirection.Clockwise ? BendDirection.Clockwise : BendDirection.CounterClockwise;
            if (facingRight)
                return bend;
            return bend == BendDirection.Clockwise ? BendDirection.CounterClockwise : BendDirection.Clockwise;
        }

        /// <summary>
        /// Poses one leg hanging from <paramref name="hip"/> (already lowered by crouch and hip drop):
        /// the air ankle hangs along <paramref name="airDirection"/> at <see cref="LandingLegSettings.AirExtension"/> of the leg, the
        /// target blends from it to the planted ankle and the sole normal from up to the planted normal, both linearly by the weight
        /// (0: air pose exactly, 1: the planted ankle exactly), and <see cref="TwoBoneIk"/> bends the knee to the target.
        /// </summary>
        /// <param name="settings">Gives <see cref="LandingLegSettings.AirExtension"/> (clamped to [0, 1], NaN counts as 0).</param>
        /// <param name="hip">The hip joint this frame (world units).</param>
        /// <param name="upperLength">Hip → knee (world units, ≥ 0).</param>
        /// <param name="lowerLength">Knee → ankle (world units, ≥ 0).</param>
        /// <param name="airDirection">Unit hip → ankle of the air pose, already mirrored for the facing (e.g. −up, or the rest pose's direction).</param>
        /// <param name="plantedAnkle">Where the ankle is planted (world units).</param>
        /// <param name="plantedNormal">Unit ground normal under the planted foot.</param>
        /// <param name="up">Unit up (−gravity direction); non-finite counts as +Y.</param>
        /// <param name="weight">IK weight, clamped to [0, 1] (NaN counts as 0).</param>
        /// <param name="bend">Knee side (see <see cref="FacingBend"/>).</param>
        /// <returns>The target, the sole's normal and rotation, and the IK pose (<see cref="TwoBoneIkStatus.InvalidInput"/> and a straight leg for non-finite positions).</returns>
        public static LandingLegSolution Solve(in LandingLegSettings settings, Vector2 hip, float upperLength, float lowerLength,
            Vector2 airDirection, Vector2 plantedAnkle, Vector2 plantedNormal, Vector2 up, float weight, BendDirection bend)
        {
            // target = air + w·(planted − air), normal = up + w·(n − up): straight-line blends, renormalised for the sole.
            float w = Unit(weight);
            Vector2 unitUp = Finite.IsFinite(up) ? up : Vector2.UnitY;
            Vector2 air = hip + airDirection * (Unit(settings.AirExtension) * (upperLength + lowerLength));
            Vector2 target = air + (plantedAnkle - air) * w;
            Vector2 normal = unitUp + (plantedNormal - unitUp) * w;
            Vector2 sole = normal.LengthSquared() > 1e-12f ? Vector2.Normalize(normal) : unitUp; // false for NaN
            if (!(sole.LengthSquared() > 0.5f))
                sole = unitUp; // the blend overflowed
            TwoBonePose ik = TwoBoneIk.Solve(hip, upperLength, lowerLength, target, bend);
            return new LandingLegSolution(target, sole, LandingFootPlacement.RotationFromNormal(sole), ik);
        }

        static float NonNegative(float value) => value > 0f ? value : 0f; // false for NaN

        static float Unit(float value) => value > 0f ? (value < 1f ? value : 1f) : 0f;
    }
}
