using System.Collections.Generic;
using System.Text;
using NUnit.Framework;

namespace Touchdown.Cli.Fuzz
{
    /// <summary>
    /// Inputs the fuzzer found (shrunk by hand), kept as fixed cases so they stay fixed: each must be rejected with exit 2
    /// and one whole message per line, like every fuzz input.
    /// </summary>
    public class FoundInputsTests
    {
        static IEnumerable<TestCaseData> Cases()
        {
            yield return new TestCaseData("{\"scenarios\": [{\"name\": \"\\udfff\"}]}", new string[0]).SetName("Predict_UnpairedSurrogateInAString_IsBadInput");
            yield return new TestCaseData("{\"scenarios\": [{\"\\ud800\": 1}]}", new string[0]).SetName("Predict_UnpairedSurrogateInAFieldName_IsBadInput");
            yield return new TestCaseData("{\"scenarios\": [{\"name\": \"a\\nb\"}]}", new string[0]).SetName("Predict_LineBreakInARejectedScenarioName_StaysOneLine");
            yield return new TestCaseData("{\"scenarios\": [{\"name\": \"ok\", \"x\\r\\ny\": 1}]}", new string[0]).SetName("Predict_LineBreakInAnUnknownFieldName_StaysOneLine");
            yield return new TestCaseData("{\"scenarios\": [{\"name\": \"ok\"}]}", new[] { "--model", "analytic\n" }).SetName("Predict_LineBreakInAnOptionValue_StaysOneLine");
            yield return new TestCaseData("{\"scenarios\": [{\"name\": \"ok\"}]}", new[] { "--step", "0.02\u2028x" }).SetName("Predict_LineSeparatorInAnOptionValue_StaysOneLine");
            yield return new TestCaseData(TenThousandPoints(), new string[0]).SetName("Predict_TenThousandPointsAsScenarios_EachRejectedCheaply");
        }

        /// <summary>A <c>scenarios</c> array of 10 000 <c>[x, y]</c> points (a "huge array" mutation): 10 000 one-line rejections.</summary>
        static string TenThousandPoints()
        {
            var text = new StringBuilder("{\"scenarios\": [");
            for (int i = 0; i < 10000; i++) text.Append(i == 0 ? "" : ",").Append('[').Append(i).Append(", 0.5]");
            return text.Append("]}").ToString();
        }

        [TestCaseSource(nameof(Cases))]
        public void Predict_FoundInput_IsRejectedWithOneLineMessages(string json, string[] options)
        {
            string file = System.IO.Path.Combine(TestContext.CurrentContext.WorkDirectory, "found-input-" + TestContext.CurrentContext.Test.Name + ".json");
            string failure = FuzzRun.Check(Encoding.UTF8.GetBytes(json), file, new List<string>(options), out int exitCode, out string stderr, out _);
            Assert.That(failure, Is.Null, FuzzRun.Quote(stderr, 400));
            Assert.That(exitCode, Is.EqualTo(Program.ExitBadInput));
        }
    }
}
