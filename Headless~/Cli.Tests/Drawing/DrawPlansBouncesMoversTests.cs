using System;
using System.Globalization;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// What <c>draw</c> shows of plans, bounces and movers agrees with what <c>plan</c> and <c>predict</c> print for the same
    /// example files: the planned launch speed, the blocked part, one numbered ring per later contact, and each mover's pose time.
    /// </summary>
    public sealed class DrawPlansBouncesMoversTests
    {
        static string Draw(string file)
        {
            CliRun run = CliRun.Of("draw", TempFiles.Example(file));
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            return run.Stdout;
        }

        static JsonElement Results(params string[] args)
        {
            CliRun run = CliRun.Of(args);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            return run.Json.GetProperty("results");
        }

        static string Label(double value, int decimals) => value.ToString("F" + decimals, CultureInfo.InvariantCulture);

        [Test]
        public void Draw_Plan_LaunchArrowIsThePlannedSpeed_BlockedPartDrawn()
        {
            string svg = Draw("jump-planner.json");
            JsonElement plans = Results("plan", TempFiles.Example("jump-planner.json"));

            foreach (JsonElement plan in plans.EnumerateArray())
            {
                JsonElement v = plan.GetProperty("velocity");
                double speed = Math.Sqrt(v[0].GetDouble() * v[0].GetDouble() + v[1].GetDouble() * v[1].GetDouble());
                Assert.That(svg, Does.Contain(">v\u2080 " + Label(speed, 2) + " m/s<"), plan.GetProperty("name").GetString());
                Assert.That(svg, Does.Contain(">fixed-step<"));
            }
            int blocked = plans.EnumerateArray().Count(p => p.GetProperty("status").GetString() == "blocked");
            Assert.That(blocked, Is.GreaterThan(0), "the example holds a blocked plan");
            Assert.That(Regex.Matches(svg, "stroke=\"#c0122c\" stroke-width=\"1.6\" stroke-dasharray").Count, Is.GreaterThanOrEqualTo(blocked),
                "the cut-off part of each blocked arc is drawn");
            Assert.That(Regex.Matches(svg, ">blocked v ").Count, Is.EqualTo(3 * blocked), "each model's legend line says blocked");
        }

        [Test]
        public void Draw_Bounces_OneNumberedRingPerLaterContact()
        {
            string svg = Draw("bounces.json");
            JsonElement results = Results("predict", TempFiles.Example("bounces.json"));

            int later = results.EnumerateArray().Sum(r => r.GetProperty("contacts").GetArrayLength() - 1);
            int numbers = Regex.Matches(svg, "class=\"halo small bold\" text-anchor=\"middle\" fill=\"#1f5fbf\">\\d+<").Count;
            Assert.That(later, Is.GreaterThan(0));
            Assert.That(numbers, Is.EqualTo(later), "fixed-step contacts after the first are numbered");
        }

        [Test]
        public void Draw_Movers_PosedAtTheirFirstContact()
        {
            string svg = Draw("moving-platforms.json");
            JsonElement results = Results("predict", TempFiles.Example("moving-platforms.json"));

            foreach (JsonElement r in results.EnumerateArray())
            {
                JsonElement first = r.TryGetProperty("contacts", out JsonElement contacts) ? contacts[0] : r;
                Assert.That(svg, Does.Contain("at t = " + Label(first.GetProperty("time").GetDouble(), 3) + " s<"), r.GetProperty("name").GetString());
            }
        }
    }
}
