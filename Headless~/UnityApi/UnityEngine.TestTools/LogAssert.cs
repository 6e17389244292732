using System.Text.RegularExpressions;
using NUnit.Framework;

namespace UnityEngine.TestTools
{
    // Unity Test Framework: LogAssert. Twin: checks UnityTwin.LogCapture. An expected message is consumed by the first matching
    // entry; NoUnexpectedReceived fails on any error or exception not expected (the twin harness calls it after every test).
    public static partial class LogAssert
    {
        public static bool ignoreFailingMessages { get => UnityTwin.LogExpectations.IgnoreFailing; set => UnityTwin.LogExpectations.IgnoreFailing = value; }
        public static void Expect(LogType type, string message) => UnityTwin.LogExpectations.Expect(type, message, null);
        public static void Expect(LogType type, Regex message) => UnityTwin.LogExpectations.Expect(type, null, message);
        public static void NoUnexpectedReceived()
        {
            string problem = UnityTwin.LogExpectations.Check();
            if (problem != null)
                Assert.Fail(problem);
        }
    }
}
