using System.Collections.Generic;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// Every class of bad scenario input: exit code 2 and exactly one stderr line that starts with the file and the JSON path
    /// of the bad field, never a stack trace. Each case breaks one field of an otherwise valid file.
    /// </summary>
    public sealed class BadScenarioTests
    {
        static TestCaseData Case(string name, string path, string rawJson, string expectedPath, string expectedProblem) =>
            new TestCaseData(path, rawJson, expectedPath, expectedProblem).SetName("Predict_" + name + "_RejectedWithPath");

        static IEnumerable<TestCaseData> Cases()
        {
            // Wrong types.
            yield return Case("NameIsNumber", "scenarios[0].name", "5", "scenarios[0].name", "expected a string, got the number 5");
            yield return Case("GravityIsString", "scenarios[0].gravity", "\"down\"", "scenarios[0].gravity", "expected [x, y], got a string");
            yield return Case("VelocityComponentIsString", "scenarios[0].body.velocity[1]", "\"fast\"", "scenarios[0].body.velocity[1]", "expected a number, got a string \"fast\"");
            yield return Case("PositionHasThreeComponents", "scenarios[0].body.position", "[1, 2, 3]", "scenarios[0].body.position", "expected [x, y] (2 numbers), got 3 elements");
            yield return Case("BodyIsArray", "scenarios[0].body", "[]", "scenarios[0].body", "expected a body (an object), got an array");
            yield return Case("TerrainIsObject", "scenarios[0].terrain", "{}", "scenarios[0].terrain", "expected an array of terrain shapes, got an object");
            yield return Case("TwoSidedIsString", "scenarios[0].terrain[0].twoSided", "\"yes\"", "scenarios[0].terrain[0].twoSided", "expected true or false");
            yield return Case("MaxStepsIsFraction", "scenarios[0].predictor.maxSteps", "2.5", "scenarios[0].predictor.maxSteps", "expected an integer, got 2.5");
            yield return Case("GravityScaleIsNull", "scenarios[0].body.gravityScale", "null", "scenarios[0].body.gravityScale", "expected a number, got null");
            yield return Case("ScenarioIsString", "scenarios[0]", "\"jump\"", "scenarios[0]", "expected a scenario (an object), got a string");
            // Missing required fields.
            yield return Case("MissingBody", "scenarios[0].body", null, "scenarios[0].body", "missing required field");
            yield return Case("MissingVelocity", "scenarios[0].body.velocity", null, "scenarios[0].body.velocity", "missing required field");
            yield return Case("MissingShape", "scenarios[0].body.shape", null, "scenarios[0].body.shape", "missing required field");
            yield return Case("MissingFixedDeltaTime", "scenarios[0].fixedDeltaTime", null, "scenarios[0].fixedDeltaTime", "missing required field");
            yield return Case("MissingTimeStep", "scenarios[0].predictor.timeStep", null, "scenarios[0].predictor.timeStep", "missing required field");
            yield return Case("MissingTerrainType", "scenarios[0].terrain[2].type", null, "scenarios[0].terrain[2].type", "missing required field");
            yield return Case("MissingCircleRadius", "scenarios[0].terrain[2].radius", null, "scenarios[0].terrain[2].radius", "missing required field");
            yield return Case("MissingName", "scenarios[0].name", null, "scenarios[0].name", "missing required field");
            // Non-finite numbers (JSON has no NaN literal; numbers beyond the float range are infinite to the core).
            yield return Case("VelocityOverflowsDouble", "scenarios[0].body.velocity[1]", "1e999", "scenarios[0].body.velocity[1]", "expected a number within the 32-bit float range (\u00b13.4028235E+38), got 1e999");
            yield return Case("GravityOverflowsFloat", "scenarios[0].gravity[0]", "-1e39", "scenarios[0].gravity[0]", "expected a number within the 32-bit float range (\u00b13.4028235E+38), got -1e39");
            yield return Case("BoxAngleOverflows", "scenarios[0].terrain[1].angle", "-1e400", "scenarios[0].terrain[1].angle", "expected a number within the 32-bit float range");
            // Negative or zero sizes, and values outside the core's limits.
            yield return Case("NegativeBoxWidth", "scenarios[0].terrain[1].size[0]", "-2", "scenarios[0].terrain[1].size[0]", "expected a positive number, got -2");
            yield return Case("ZeroCircleRadius", "scenarios[0].terrain[2].radius", "0", "scenarios[0].terrain[2].radius", "expected a positive number, got 0");
            yield return Case("NegativeBodyRadius", "scenarios[0].body.shape", "{\"type\": \"circle\", \"radius\": -1}", "scenarios[0].body.shape.radius", "expected a positive number, got -1");
            yield return Case("NegativeBodyBoxHeight", "scenarios[0].body.shape", "{\"type\": \"box\", \"size\": [1, -1]}", "scenarios[0].body.shape.size[1]", "expected a positive number, got -1");
            yield return Case("ZeroCapsuleWidth", "scenarios[0].body.shape", "{\"type\": \"capsule\", \"size\": [0, 1]}", "scenarios[0].body.shape.size[0]", "expected a positive number, got 0");
            yield return Case("ZeroFixedDeltaTime", "scenarios[0].fixedDeltaTime", "0", "scenarios[0].fixedDeltaTime", "expected a time step (seconds) in [0.0001, 1], got 0");
            yield return Case("NegativeContactOffset", "scenarios[0].contactOffset", "-0.01", "scenarios[0].contactOffset", "expected a contact offset (world units) in [0, 1]");
            yield return Case("NegativeDamping", "scenarios[0].body.linearDamping", "-1", "scenarios[0].body.linearDamping", "expected a damping (per second) in [0,");
            yield return Case("GroundAngleAbove89", "scenarios[0].maxGroundAngle", "95", "scenarios[0].maxGroundAngle", "expected an angle (degrees) in [0, 89], got 95");
            yield return Case("ZeroMaxSteps", "scenarios[0].predictor.maxSteps", "0", "scenarios[0].predictor.maxSteps", "expected an integer in [1, 100000], got 0");
            yield return Case("ZeroMaxTime", "scenarios[0].predictor.maxTime", "0", "scenarios[0].predictor.maxTime", "expected a positive duration");
            // Degenerate and non-convex polygons, degenerate chains.
            yield return Case("PolygonWithTwoPoints", "scenarios[0].terrain[3].points", "[[0, 0], [1, 0]]", "scenarios[0].terrain[3].points", "expected 3 to 8 points, got 2");
            yield return Case("PolygonWithNinePoints", "scenarios[0].terrain[3].points", Circle(9), "scenarios[0].terrain[3].points", "expected 3 to 8 points, got 9");
            yield return Case("CollinearPolygon", "scenarios[0].terrain[3].points", "[[0, 0], [1, 1], [2, 2]]", "scenarios[0].terrain[3].points", "degenerate");
            yield return Case("PolygonRepeatsPoint", "scenarios[0].terrain[3].points", "[[0, 0], [0, 0], [1, 1]]", "scenarios[0].terrain[3].points[1]", "repeats the previous point");
            yield return Case("PolygonClosedByHand", "scenarios[0].terrain[3].points", "[[0, 0], [1, 0], [1, 1], [0, 0]]", "scenarios[0].terrain[3].points[3]", "repeats the first point");
            yield return Case("DartPolygon", "scenarios[0].terrain[3].points", "[[0, 0], [2, 1], [0, 2], [1, 1]]", "scenarios[0].terrain[3].points", "not convex");
            yield return Case("PentagramPolygon", "scenarios[0].terrain[3].points", Pentagram(), "scenarios[0].terrain[3].points", "winds around more than once");
            yield return Case("EdgeChainWithOnePoint", "scenarios[0].terrain[0].points", "[[0, 0]]", "scenarios[0].terrain[0].points", "expected at least 2 points, got 1");
            yield return Case("EdgeChainZeroLengthEdge", "scenarios[0].terrain[0].points", "[[0, 0], [1, 0], [1, 0]]", "scenarios[0].terrain[0].points[2]", "repeats the previous point");
            // Unknown shape types and unknown fields.
            yield return Case("UnknownTerrainType", "scenarios[0].terrain[1].type", "\"triangle\"", "scenarios[0].terrain[1].type", "unknown terrain type \"triangle\"");
            yield return Case("UnknownBodyShape", "scenarios[0].body.shape", "{\"type\": \"sphere\"}", "scenarios[0].body.shape.type", "unknown body shape type \"sphere\"");
            yield return Case("MisspeltField", "scenarios[0].body.velocty", "[1, 2]", "scenarios[0].body.velocty", "unknown field");
            yield return Case("FieldOfOtherShapeType", "scenarios[0].terrain[2].size", "[1, 1]", "scenarios[0].terrain[2].size", "unknown field for a circle terrain shape");
            yield return Case("BodyFieldOfOtherShapeType", "scenarios[0].body.shape", "{\"type\": \"point\", \"radius\": 1}", "scenarios[0].body.shape.radius", "unknown field for a point body shape");
            yield return Case("DescriptionIsNumber", "scenarios[0].description", "5", "scenarios[0].description", "expected a string, got the number 5");
            yield return Case("UnknownCollisionDetection", "scenarios[0].body.collisionDetection", "\"sometimes\"", "scenarios[0].body.collisionDetection", "expected \"continuous\" or \"discrete\", got a string \"sometimes\"");
            yield return Case("PredictorIsNull", "scenarios[0].predictor", "null", "scenarios[0].predictor", "expected predictor settings (an object), got null");
            yield return Case("PointsAreNull", "scenarios[0].terrain[0].points", "null", "scenarios[0].terrain[0].points", "expected an array of [x, y] points, got null");
            yield return Case("PointComponentIsString", "scenarios[0].terrain[0].points[2]", "[6, \"two\"]", "scenarios[0].terrain[0].points[2][1]", "expected a number, got a string");
            // Out of the reference casters' range, which .NET would report as "(Parameter 'center')".
            yield return Case("TerrainFarAway", "scenarios[0].terrain[1].center", "[1e30, 0]", "scenarios[0].terrain[1].center[0]", "expected a coordinate within \u00b11E+09 world units");
            yield return Case("ChainPointFarAway", "scenarios[0].terrain[0].points[1]", "[2, -1e30]", "scenarios[0].terrain[0].points[1][1]", "expected a coordinate within");
        }

        // Bounce and moving-terrain fields (materials, bounces, terrain motion).
        static IEnumerable<TestCaseData> BounceAndMoverCases()
        {
            yield return new TestCaseData("scenarios[0].predictor.bounces", "-1", "scenarios[0].predictor.bounces", "expected an integer in [0, 999], got -1").SetName("Bounces_Negative");
            yield return new TestCaseData("scenarios[0].predictor.bounces", "1.5", "scenarios[0].predictor.bounces", "expected an integer").SetName("Bounces_Fraction");
            yield return new TestCaseData("scenarios[0].predictor.bounces", "null", "scenarios[0].predictor.bounces", "expected").SetName("Bounces_Null");
            yield return new TestCaseData("scenarios[0].body.restitution", "-0.5", "scenarios[0].body.restitution", "expected a restitution in [0, 1000000], got -0.5").SetName("Restitution_Negative");
            yield return new TestCaseData("scenarios[0].terrain[1].friction", "-1", "scenarios[0].terrain[1].friction", "expected a friction coefficient in").SetName("TerrainFriction_Negative");
            yield return new TestCaseData("scenarios[0].terrain[1].velocity", "[1]", "scenarios[0].terrain[1].velocity", "").SetName("TerrainVelocity_OneComponent");
            yield return new TestCaseData("scenarios[0].terrain[2].velocity", "[1e30, 0]", "scenarios[0].terrain[2].velocity[0]", "expected a speed").SetName("TerrainVelocity_Huge");
            yield return new TestCaseData("scenarios[0].terrain[0].angularVelocity", "1e6", "scenarios[0].terrain[0].angularVelocity", "expected an angular velocity").SetName("AngularVelocity_Huge");
        }

        [TestCaseSource(nameof(Cases))]
        [TestCaseSource(nameof(BounceAndMoverCases))]
        public void Predict_BadField_ExitTwoWithOneLineNamingThePath(string path, string rawJson, string expectedPath, string expectedProblem)
        {
            string file = TempFiles.Write(ScenarioJson.With(path, rawJson));

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            Assert.That(run.ErrorLines[0], Does.StartWith(file + ": " + expectedPath + ": "));
            Assert.That(run.ErrorLines[0], Does.Contain(expectedProblem));
            Assert.That(run.Stderr, Does.Not.Contain("   at ").And.Not.Contain("Exception"), "no stack trace");
        }

        [TestCaseSource(nameof(Cases))]
        [TestCaseSource(nameof(BounceAndMoverCases))]
        public void Draw_BadField_ExitTwoWithOneLineNamingThePath(string path, string rawJson, string expectedPath, string expectedProblem)
        {
            string file = TempFiles.Write(ScenarioJson.With(path, rawJson));

            CliRun run = CliRun.Of("draw", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            Assert.That(run.ErrorLines[0], Does.StartWith(file + ": " + expectedPath + ": "));
            Assert.That(run.ErrorLines[0], Does.Contain(expectedProblem));
        }

        static string Circle(int n)
        {
            var points = new List<string>();
            for (int i = 0; i < n; i++)
            {
                double a = 2 * System.Math.PI * i / n;
                points.Add("[" + System.Math.Cos(a).ToString("R", System.Globalization.CultureInfo.InvariantCulture) + ", "
                    + System.Math.Sin(a).ToString("R", System.Globalization.CultureInfo.InvariantCulture) + "]");
            }
            return "[" + string.Join(", ", points) + "]";
        }

        /// <summary>A five-pointed star drawn in one stroke: every turn is the same way, but the outline winds twice.</summary>
        static string Pentagram()
        {
            var points = new List<string>();
            for (int i = 0; i < 5; i++)
            {
                double a = System.Math.PI / 2 + 4 * System.Math.PI * i / 5;
                points.Add("[" + System.Math.Cos(a).ToString("R", System.Globalization.CultureInfo.InvariantCulture) + ", "
                    + System.Math.Sin(a).ToString("R", System.Globalization.CultureInfo.InvariantCulture) + "]");
            }
            return "[" + string.Join(", ", points) + "]";
        }
    }
}
