using NUnit.Framework;
using Touchdown.Box2D;

namespace Touchdown.Conformance
{
    /// <summary>Base of the conformance fixtures: fails when Box2D is missing, reports NOT RUN when skipped on purpose.</summary>
    public abstract class RequiresBox2D
    {
        /// <summary>Checks the shim once per fixture.</summary>
        [OneTimeSetUp]
        public void RequireBox2D()
        {
            if (Box2DLibrary.SkippedOnPurpose && !Box2DLibrary.IsAvailable)
                Assert.Ignore("NOT RUN: Box2D conformance skipped (TOUCHDOWN_BOX2D=off)");
            Box2DLibrary.Require();
        }
    }
}
