using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>The contact velocity solve and the material mixing against their closed forms.</summary>
    public class ContactResponseTests
    {
        static readonly Vector2 k_Up = Vector2.UnitY;

        [TestCase(0.5f, -4f)]
        [TestCase(0.8f, -2.5f)]
        [TestCase(1.0f, -1.01f)]
        public void Resolve_AboveThreshold_ReversesTheNormalSpeedScaledByRestitution(float e, float vy)
        {
            Vector2 after = ContactResponse.Resolve(new Vector2(0f, vy), k_Up, 0.4f, e, 1f, out bool bounced);
            Assert.That(bounced, Is.True);
            Assert.That(after.Y, Is.EqualTo(-e * vy).Within(1e-6f));
            Assert.That(after.X, Is.EqualTo(0f).Within(1e-6f));
        }

        [TestCase(-0.99f)]
        [TestCase(-1.0f)]
        [TestCase(-0.2f)]
        public void Resolve_AtOrBelowThreshold_StopsTheNormalMotion(float vy)
        {
            Vector2 after = ContactResponse.Resolve(new Vector2(0f, vy), k_Up, 0.4f, 0.9f, 1f, out bool bounced);
            Assert.That(bounced, Is.False);
            Assert.That(after.Y, Is.EqualTo(0f).Within(1e-7f));
        }

        [Test]
        public void Resolve_SlidingContact_LosesFrictionTimesTheNormalImpulse()
        {
            // vₙ = −3, e = 0.5 → Pₙ = 4.5; μ = 0.2 → the tangent speed drops by 0.9 (it does not reach 0).
            Vector2 after = ContactResponse.Resolve(new Vector2(5f, -3f), k_Up, 0.2f, 0.5f, 1f, out _);
            Assert.That(after.X, Is.EqualTo(5f - 0.2f * 4.5f).Within(1e-5f));
            Assert.That(after.Y, Is.EqualTo(1.5f).Within(1e-6f));
        }

        [Test]
        public void Resolve_StickingContact_StopsTheTangentMotion()
        {
            Vector2 after = ContactResponse.Resolve(new Vector2(0.5f, -3f), k_Up, 0.8f, 0f, 1f, out bool bounced);
            Assert.That(bounced, Is.False);
            Assert.That(after.Length(), Is.EqualTo(0f).Within(1e-6f));
        }

        [Test]
        public void Resolve_OnASlope_WorksInTheSurfaceFrame()
        {
            // 30° slope, normal (−sin, cos). Approach along −n at 4 m/s plus 1 m/s down the slope; μ = 0.1, e = 0.25.
            double a = Math.PI / 6.0;
            var n = new Vector2((float)-Math.Sin(a), (float)Math.Cos(a));
            var t = new Vector2(n.Y, -n.X);
            Vector2 v = -4f * n + 1f * t;
            Vector2 after = ContactResponse.Resolve(v, n, 0.1f, 0.25f, 1f, out _);
            float normalImpulse = 4f + 1f; // from −4 to +1
            Assert.That(Vector2.Dot(after, n), Is.EqualTo(1f).Within(1e-5f));
            Assert.That(Vector2.Dot(after, t), Is.EqualTo(1f - 0.1f * normalImpulse).Within(1e-5f));
        }

        [Test]
        public void Resolve_SeparatingVelocity_IsUnchanged()
        {
            var v = new Vector2(2f, 3f);
            Assert.That(ContactResponse.Resolve(v, k_Up, 1f, 1f, 1f, out bool bounced), Is.EqualTo(v));
            Assert.That(bounced, Is.False);
        }

        [Test]
        public void Combine_Defaults_AreBox2DsMixing()
        {
            SurfaceMaterial.Combine(new SurfaceMaterial(0.9f, 0.2f), new SurfaceMaterial(0.1f, 0.7f), out float friction, out float restitution);
            Assert.That(friction, Is.EqualTo(Math.Sqrt(0.9 * 0.1)).Within(1e-6));
            Assert.That(restitution, Is.EqualTo(0.7f));
        }

        [Test]
        public void Combine_DefaultMaterialAndObjectInitializer_MixAsTheConstructorDoes()
        {
            // A material built without the constructor (default, an object initializer, Unity deserialization) follows
            // the same rule: √(f₁·f₂) and max(r₁, r₂), never an average.
            var initialised = new SurfaceMaterial { Friction = 0.9f, Bounciness = 0.2f };
            SurfaceMaterial.Combine(initialised, new SurfaceMaterial { Friction = 0.1f, Bounciness = 0.7f }, out float friction, out float restitution);
            Assert.That(friction, Is.EqualTo(Math.Sqrt(0.9 * 0.1)).Within(1e-6));
            Assert.That(restitution, Is.EqualTo(0.7f));
            SurfaceMaterial.Combine(default, new SurfaceMaterial(0.5f, 0.3f), out friction, out restitution);
            Assert.That(friction, Is.EqualTo(0f));
            Assert.That(restitution, Is.EqualTo(0.3f));
        }
    }
}
