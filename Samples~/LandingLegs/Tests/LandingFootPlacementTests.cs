using System;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class LandingFootPlacementTests
    {
        const float k_Tol = 1e-5f;
        static readonly Vector2 s_Gravity = new Vector2(0f, -9.81f);
        static readonly Vector2 s_Up = new Vector2(0f, 1f);
        static readonly float s_Tan30 = (float)Math.Tan(Math.PI / 6.0);
        static readonly Vector2 s_SlopeNormal = new Vector2(-0.5f, (float)(Math.Sqrt(3.0) / 2.0));

        static LandingFootSettings Settings(float stance)
        {
            LandingFootSettings settings = LandingFootSettings.Default;
            settings.StanceWidth = stance;
            return settings;
        }

        static LandingContact Contact(Vector2 point, Vector2 normal, float timeToLand = 0.1f) =>
            new LandingContact(point, normal, timeToLand, new Vector2(2f, -5f), s_Gravity);

        [Test]
        public void Place_FlatGroundBelowPredictedContact_BothFeetAtGroundHeightUnrotated()
        {
            var caster = new PolylineGroundCaster(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            // The contact is predicted 0.1 above the real ground; the probes find the ground.
            LandingFeet feet = LandingFootPlacement.Place(ref caster, Contact(new Vector2(1f, 0.1f), s_Up), Settings(0.5f));

            Assert.That(feet.Status, Is.EqualTo(LandingFeetStatus.Placed));
            AssertNear(feet.Left.Position, new Vector2(0.75f, 0f));
            AssertNear(feet.Right.Position, new Vector2(1.25f, 0f));
            Assert.That(feet.Left.Rotation, Is.EqualTo(0f).Within(k_Tol));
            Assert.That(feet.Right.Rotation, Is.EqualTo(0f).Within(k_Tol));
            Assert.That(feet.Left.HitSurface && feet.Right.HitSurface, Is.True);
            Assert.That(caster.CastCount, Is.EqualTo(2), "one probe per foot, through the caller's caster");
        }

        static readonly TestCaseData[] s_SlopeAxes =
        {
            new TestCaseData(FootProbeAxis.Gravity).SetName("Place_ThirtyDegreeSlopeGravityProbe_FeetOnSlopeLineRotatedThirty"),
            new TestCaseData(FootProbeAxis.SurfaceNormal).SetName("Place_ThirtyDegreeSlopeNormalProbe_FeetOnSlopeLineRotatedThirty"),
        };

        [TestCaseSource(nameof(s_SlopeAxes))]
        public void Place_ThirtyDegreeSlope_FeetOnSlopeLineRotatedThirty(FootProbeAxis axis)
        {
            // Ground y = x·tan 30°, normal (−sin 30°, cos 30°); the feet go ±0.3 along (cos 30°, sin 30°) from the contact.
            var caster = new PolylineGroundCaster(new Vector2(-10f, -10f * s_Tan30), new Vector2(10f, 10f * s_Tan30));
            LandingFootSettings settings = Settings(0.6f);
            settings.ProbeAxis = axis;
            var contact = Contact(new Vector2(1f, s_Tan30), s_SlopeNormal);
            LandingFeet feet = LandingFootPlacement.Place(ref caster, contact, settings);

            var along = new Vector2((float)Math.Cos(Math.PI / 6.0), 0.5f);
            AssertNear(feet.Left.Position, contact.Point - 0.3f * along);
            AssertNear(feet.Right.Position, contact.Point + 0.3f * along);
            Assert.That(feet.Left.Position.Y, Is.EqualTo(feet.Left.Position.X * s_Tan30).Within(k_Tol));
            Assert.That(feet.Right.Position.Y, Is.EqualTo(feet.Right.Position.X * s_Tan30).Within(k_Tol));
            Assert.That(feet.Left.Rotation, Is.EqualTo(Math.PI / 6.0).Within(k_Tol));
            Assert.That(feet.Right.Rotation, Is.EqualTo(Math.PI / 6.0).Within(k_Tol));
            AssertNear(feet.Tangent, along);
        }

        static readonly TestCaseData[] s_AxisOverFlatGround =
        {
            // Tentative feet ±0.3·(cos 30°, sin 30°) = (±0.3·cos 30°, ±0.15). Straight down they land at x = ±0.3·cos 30°;
            // along −n = (sin 30°, −cos 30°) they slide 0.15·tan 30° further out, to x = ±0.2·√3.
            new TestCaseData(FootProbeAxis.Gravity, 0.3 * Math.Cos(Math.PI / 6.0), new Vector2(0f, 1f))
                .SetName("Place_TiltedContactOverFlatGroundGravityProbe_FeetStraightBelowTentative"),
            new TestCaseData(FootProbeAxis.SurfaceNormal, 0.2 * Math.Sqrt(3.0), new Vector2(-0.5f, (float)(Math.Sqrt(3.0) / 2.0)))
                .SetName("Place_TiltedContactOverFlatGroundNormalProbe_FeetAlongMinusNormal"),
        };

        [TestCaseSource(nameof(s_AxisOverFlatGround))]
        public void Place_TiltedContactOverFlatGround_FeetFollowProbeAxis(FootProbeAxis axis, double footX, Vector2 probeUp)
        {
            var caster = new PolylineGroundCaster(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            LandingFootSettings settings = Settings(0.6f);
            settings.ProbeAxis = axis;
            LandingFeet feet = LandingFootPlacement.Place(ref caster, Contact(Vector2.Zero, s_SlopeNormal), settings);

            AssertNear(feet.ProbeUp, probeUp);
            AssertNear(feet.Left.Position, new Vector2((float)-footX, 0f));
            AssertNear(feet.Right.Position, new Vector2((float)footX, 0f));
            Assert.That(feet.Left.Rotation, Is.EqualTo(0f).Within(k_Tol));
        }

        [Test]
        public void Place_StepEdgeBetweenFeet_FeetGetTheirOwnHeights()
        {
            // Floor y = 0 for x ≤ 0, step top y = 0.2 for x ≥ 0. Contact (−0.05, 0), stance 0.4: tentative feet at x = −0.25 and
            // x = 0.15 on y = 0; probes from y = 0.5 straight down hit y = 0 and y = 0.2.
            var caster = new PolylineGroundCaster(
                new Vector2(-10f, 0f), new Vector2(0f, 0f), new Vector2(0f, 0.2f), new Vector2(10f, 0.2f));
            LandingFeet feet = LandingFootPlacement.Place(ref caster, Contact(new Vector2(-0.05f, 0f), s_Up), Settings(0.4f));

            AssertNear(feet.Left.Position, new Vector2(-0.25f, 0f));
            AssertNear(feet.Right.Position, new Vector2(0.15f, 0.2f));
            Assert.That(feet.Left.Rotation, Is.EqualTo(0f).Within(k_Tol));
            Assert.That(feet.Right.Rotation, Is.EqualTo(0f).Within(k_Tol));
            Assert.That(feet.Left.SurfaceId, Is.Not.EqualTo(feet.Right.SurfaceId));
        }

        [Test]
        public void Place_FlatMeetsSlope_EachFootTakesItsGroundHeightAndTilt()
        {
            // Flat for x ≤ 0, then rising at 30°. Contact (−0.05, 0), stance 0.5: feet probe at x = −0.3 and x = 0.2;
            // the right one lands on the slope at y = 0.2·tan 30°.
            var caster = new PolylineGroundCaster(new Vector2(-10f, 0f), Vector2.Zero, new Vector2(10f, 10f * s_Tan30));
            LandingFeet feet = LandingFootPlacement.Place(ref caster, Contact(new Vector2(-0.05f, 0f), s_Up), Settings(0.5f));

            AssertNear(feet.Left.Position, new Vector2(-0.3f, 0f));
            AssertNear(feet.Right.Position, new Vector2(0.2f, 0.2f * s_Tan30));
            Assert.That(feet.Left.Rotation, Is.EqualTo(0f).Within(k_Tol));
            Assert.That(feet.Right.Rotation, Is.EqualTo(Math.PI / 6.0).Within(k_Tol));
            AssertNear(feet.Right.Normal, s_SlopeNormal);
        }

        [Test]
        public void Place_NothingUnderFeet_FeetKeptOnTangentLine()
        {
            var caster = new PolylineGroundCaster();
            var contact = Contact(new Vector2(1f, s_Tan30), s_SlopeNormal);
            LandingFeet feet = LandingFootPlacement.Place(ref caster, contact, Settings(0.6f));

            var along = new Vector2((float)Math.Cos(Math.PI / 6.0), 0.5f);
            Assert.That(feet.Status, Is.EqualTo(LandingFeetStatus.Placed));
            Assert.That(feet.Left.HitSurface || feet.Right.HitSurface, Is.False);
            AssertNear(feet.Left.Position, contact.Point - 0.3f * along);
            AssertNear(feet.Right.Position, contact.Point + 0.3f * along);
            AssertNear(feet.Left.Normal, s_SlopeNormal);
            Assert.That(feet.Left.Rotation, Is.EqualTo(Math.PI / 6.0).Within(k_Tol));
        }

        [Test]
        public void Place_ZeroGravity_ProbesAlongMinusNormal()
        {
            var caster = new PolylineGroundCaster(new Vector2(-10f, -10f * s_Tan30), new Vector2(10f, 10f * s_Tan30));
            var contact = new LandingContact(new Vector2(1f, s_Tan30), s_SlopeNormal, 0f, Vector2.Zero, Vector2.Zero);
            LandingFeet feet = LandingFootPlacement.Place(ref caster, contact, Settings(0.6f));

            AssertNear(feet.ProbeUp, s_SlopeNormal);
            Assert.That(feet.Left.HitSurface && feet.Right.HitSurface, Is.True);
        }

        [Test]
        public void Place_TimeToLandAndImpact_WeightAndNormalSpeedReported()
        {
            var caster = new PolylineGroundCaster(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            LandingFootSettings settings = Settings(0.5f);
            LandingFeet half = LandingFootPlacement.Place(
                ref caster, Contact(Vector2.Zero, s_Up, settings.LeadTime / 2f), settings);
            LandingFeet early = LandingFootPlacement.Place(
                ref caster, Contact(Vector2.Zero, s_Up, settings.LeadTime * 2f), settings);

            Assert.That(half.Weight, Is.EqualTo(0.5f).Within(k_Tol));
            Assert.That(early.Weight, Is.EqualTo(0f));
            Assert.That(half.NormalImpactSpeed, Is.EqualTo(5f).Within(k_Tol));
        }

        static readonly TestCaseData[] s_BadContacts =
        {
            new TestCaseData(new Vector2(float.NaN, 0f), s_Up, 0.1f).SetName("Place_NaNContactPoint_InvalidContactNoCasts"),
            new TestCaseData(Vector2.Zero, Vector2.Zero, 0.1f).SetName("Place_ZeroNormal_InvalidContactNoCasts"),
            new TestCaseData(Vector2.Zero, s_Up, float.NaN).SetName("Place_NaNTimeToLand_InvalidContactNoCasts"),
        };

        [TestCaseSource(nameof(s_BadContacts))]
        public void Place_BadContact_InvalidContactNoCasts(Vector2 point, Vector2 normal, float timeToLand)
        {
            var caster = new PolylineGroundCaster(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            LandingFeet feet = LandingFootPlacement.Place(ref caster, Contact(point, normal, timeToLand), Settings(0.5f));

            Assert.That(feet.Status, Is.EqualTo(LandingFeetStatus.InvalidContact));
            Assert.That(feet.Weight, Is.EqualTo(0f));
            Assert.That(Finite.IsFinite(feet.Left.Position) && Finite.IsFinite(feet.Right.Position), Is.True);
            Assert.That(caster.CastCount, Is.EqualTo(0));
        }

        [Test]
        public void Place_InvalidSettings_InvalidSettingsNoCasts()
        {
            var caster = new PolylineGroundCaster(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            LandingFeet feet = LandingFootPlacement.Place(ref caster, Contact(Vector2.Zero, s_Up), Settings(float.NaN));

            Assert.That(feet.Status, Is.EqualTo(LandingFeetStatus.InvalidSettings));
            Assert.That(feet.Weight, Is.EqualTo(0f));
            Assert.That(caster.CastCount, Is.EqualTo(0));
        }

        [Test]
        public void TryFromResult_NoPrediction_False()
        {
            LandingResult none = default;
            Assert.That(LandingContact.TryFromResult(none, s_Gravity, out _), Is.False);
        }

        static void AssertNear(Vector2 actual, Vector2 expected)
        {
            Assert.That(actual.X, Is.EqualTo(expected.X).Within(k_Tol), "x");
            Assert.That(actual.Y, Is.EqualTo(expected.Y).Within(k_Tol), "y");
        }
    }
}
