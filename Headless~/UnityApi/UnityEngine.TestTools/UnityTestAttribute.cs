using System;
using System.Collections;
using NUnit.Framework;
using NUnit.Framework.Interfaces;
using NUnit.Framework.Internal;
using NUnit.Framework.Internal.Builders;
using NUnit.Framework.Internal.Commands;

namespace UnityEngine.TestTools
{
    // Unity Test Framework (assembly UnityEngine.TestRunner): a test method that returns IEnumerator and runs as a coroutine.
    // Twin: NUnit builds it as a test (like UTF, with a dummy expected result so the IEnumerator return is accepted) and runs
    // it on UnityTwin.PlayerLoop: `yield return null` is one frame, WaitForFixedUpdate one fixed step.
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = false, Inherited = false)]
    public partial class UnityTestAttribute : NUnitAttribute, ISimpleTestBuilder, IImplyFixture, IWrapTestMethod
    {
        readonly NUnitTestCaseBuilder m_Builder = new NUnitTestCaseBuilder();

        TestMethod ISimpleTestBuilder.BuildFrom(IMethodInfo method, NUnit.Framework.Internal.Test suite)
        {
            var parameters = new TestCaseParameters { ExpectedResult = new object(), HasExpectedResult = true };
            return m_Builder.BuildTestMethod(method, suite, parameters); // the expected result is never compared: the command below runs it
        }

        TestCommand ICommandWrapper.Wrap(TestCommand command) => new CoroutineCommand(command.Test);

        sealed class CoroutineCommand : TestCommand
        {
            public CoroutineCommand(NUnit.Framework.Internal.Test test) : base(test) { }

            public override TestResult Execute(TestExecutionContext context)
            {
                var method = (TestMethod)Test;
                try
                {
                    var routine = (IEnumerator)method.Method.Invoke(context.TestObject, new object[0]);
                    UnityTwin.PlayerLoop.Run(routine);
                    context.CurrentResult.SetResult(ResultState.Success);
                }
                catch (Exception e)
                {
                    Exception inner = e is System.Reflection.TargetInvocationException t && t.InnerException != null ? t.InnerException : e;
                    context.CurrentResult.RecordException(inner);
                }
                return context.CurrentResult;
            }
        }
    }
}
