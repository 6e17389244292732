using System;
using NUnit.Framework;
using NUnit.Framework.Interfaces;
using UnityTwin;

[assembly: Touchdown.Tests.Headless.TwinTestAction]

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// What the Unity Test Framework's PlayMode runner does around every test, for the twin: a fresh player before the test
    /// (<see cref="PlayerLoop.ResetWorld"/>), and after it a failure for any error or exception logged and not expected with
    /// LogAssert. Applied to every test of the assembly. With <c>TOUCHDOWN_BOX2D=off</c> every test reports itself ignored (NOT RUN).
    /// </summary>
    [AttributeUsage(AttributeTargets.Assembly)]
    public sealed class TwinTestAction : Attribute, ITestAction
    {
        /// <inheritdoc />
        public ActionTargets Targets => ActionTargets.Test;

        /// <inheritdoc />
        public void BeforeTest(ITest test)
        {
            if (Touchdown.Box2D.Box2DLibrary.SkippedOnPurpose)
                Assert.Ignore("NOT RUN: TOUCHDOWN_BOX2D=off builds without the Box2D shim the twin's physics needs.");
            Touchdown.Box2D.Box2DLibrary.Require();
            PlayerLoop.ResetWorld();
            LogExpectations.Clear();
        }

        /// <inheritdoc />
        public void AfterTest(ITest test)
        {
            string problem = LogExpectations.Check();
            PlayerLoop.ResetWorld();
            if (problem != null)
                Assert.Fail(problem);
        }
    }
}
