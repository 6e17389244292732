using System;
using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class LabelCacheTests
    {
        [Test]
        public void Get_SameValueTwice_SameString()
        {
            var cache = new LabelCache();
            string first = cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.42f, 21);
            Assert.That(cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.42f, 21), Is.SameAs(first));
            Assert.That(first, Is.EqualTo("0.42 s \u00B7 step 21"));
        }

        [Test]
        public void Get_TimesRoundingToSameHundredth_SameString()
        {
            var cache = new LabelCache();
            string first = cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.4212f, 21);
            Assert.That(cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.4188f, 21), Is.SameAs(first));
        }

        [Test]
        public void Get_ValueChanges_NewText()
        {
            var cache = new LabelCache();
            cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.42f, 21);
            Assert.That(cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.40f, 20), Is.EqualTo("0.40 s \u00B7 step 20"));
        }

        [Test]
        public void Get_FieldsTheStatusDoesNotShow_SameString()
        {
            var cache = new LabelCache();
            string first = cache.Get(LandingStatus.InvalidSettings, SurfaceKind.None, 1f, 3);
            Assert.That(cache.Get(LandingStatus.InvalidSettings, SurfaceKind.Wall, 7f, 9), Is.SameAs(first));
        }

        [Test]
        public void Get_TwoLabelsAlternatingWithinCapacity_EachKeepsItsString()
        {
            var cache = new LabelCache(2);
            string a = cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.5f, 25);
            string b = cache.Get(LandingStatus.NoLanding, SurfaceKind.None, 10f, 0);
            Assert.That(cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.5f, 25), Is.SameAs(a));
            Assert.That(cache.Get(LandingStatus.NoLanding, SurfaceKind.None, 10f, 0), Is.SameAs(b));
        }

        [Test]
        public void Get_MoreLabelsThanCapacity_OldestRebuiltWithSameText()
        {
            var cache = new LabelCache(1);
            string a = cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.5f, 25);
            cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.6f, 30);
            string again = cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 0.5f, 25);
            Assert.That(again, Is.Not.SameAs(a));
            Assert.That(again, Is.EqualTo(a));
        }

        [Test]
        public void Get_AFlightCountdownShownTwice_SecondPassAllocatesNoNewString()
        {
            // A 2 s countdown at 60 frames per second: 120 texts; the second flight must reuse every one of them.
            var cache = new LabelCache();
            var first = new string[120];
            for (int frame = 0; frame < first.Length; frame++)
                first[frame] = cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 2f - frame / 60f, 100 - frame * 5 / 6);
            for (int frame = 0; frame < first.Length; frame++)
                Assert.That(cache.Get(LandingStatus.Landed, SurfaceKind.Ground, 2f - frame / 60f, 100 - frame * 5 / 6), Is.SameAs(first[frame]), $"frame {frame}");
        }

        [Test]
        public void Get_NoPrediction_EmptyString()
        {
            Assert.That(new LabelCache().Get(LandingStatus.None, SurfaceKind.None, 0f, 0), Is.Empty);
        }

        [Test]
        public void Constructor_ZeroCapacity_ThrowsArgumentException()
        {
            Assert.That(() => new LabelCache(0), Throws.ArgumentException);
        }
    }
}
