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
        // After the file and the exact JSON path, the line must name these facts in order (what was expected, the range,
        // the value given), not a sentence: see ErrorLine.
        static TestCaseData Case(string name, string path, string rawJson, string expectedPath, params string[] facts) =>
            new TestCaseData(path, rawJson, expectedPath, facts).SetName("Predict_" + name + "_RejectedWithPath");

        static IEnumerable<TestCaseData> Cases()
        {
            // Wrong types.
            yield return Case("NameIsNumber", "scenarios[0].name", "5", "scenarios[0].name", "string", "5");
            yield return Case("GravityIsString", "scenarios[0].gravity", "\"down\"", "scenarios[0].gravity", "[x, y]", "string");
            yield return Case("VelocityComponentIsString", "scenarios[0].body.velocity[1]", "\"fast\"", "scenarios[0].body.velocity[1]", "number", "\"fast\"");
            yield return Case("PositionHasThreeComponents", "scenarios[0].body.position", "[1, 2, 3]", "scenarios[0].body.position", "[x, y]", "3");
            yield return Case("BodyIsArray", "scenarios[0].body", "[]", "scenarios[0].body", "body", "array");
            yield return Case("TerrainIsObject", "scenarios[0].terrain", "{}", "scenarios[0].terrain", "array", "object");
            yield return Case("TwoSidedIsString", "scenarios[0].terrain[0].twoSided", "\"yes\"", "scenarios[0].terrain[0].twoSided", "true", "false");
            yield return Case("MaxStepsIsFraction", "scenarios[0].predictor.maxSteps", "2.5", "scenarios[0].predictor.maxSteps", "integer", "2.5");
            yield return Case("GravityScaleIsNull", "scenarios[0].body.gravityScale", "null", "scenarios[0].body.gravityScale", "number", "null");
            yield return Case("ScenarioIsString", "scenarios[0]", "\"jump\"", "scenarios[0]", "scenario", "string");
            // Missing required fields.
            yield return Case("MissingBody", "scenarios[0].body", null, "scenarios[0].body", "missing");
            yield return Case("MissingVelocity", "scenarios[0].body.velocity", null, "scenarios[0].body.velocity", "missing");
            yield return Case("MissingShape", "scenarios[0].body.shape", null, "scenarios[0].body.shape", "missing");
            yield return Case("MissingFixedDeltaTime", "scenarios[0].fixedDeltaTime", null, "scenarios[0].fixedDeltaTime", "missing");
            yield return Case("MissingTimeStep", "scenarios[0].predictor.timeStep", null, "scenarios[0].predictor.timeStep", "missing");
            yield return Case("MissingTerrainType", "scenarios[0].terrain[2].type", null, "scenarios[0].terrain[2].type", "missing");
            yield return Case("MissingCircleRadius", "scenarios[0].terrain[2].radius", null, "scenarios[0].terrain[2].radius", "missing");
            yield return Case("MissingName", "scenarios[0].name", null, "scenarios[0].name", "missing");
            // Non-finite numbers (JSON has no NaN literal; numbers beyond the float range are infinite to the core).
            yield return Case("VelocityOverflowsDouble", "scenarios[0].body.velocity[1]", "1e999", "scenarios[0].body.velocity[1]", "float", "3.4028235E+38", "1e999");
            yield return Case("GravityOverflowsFloat", "scenarios[0].gravity[0]", "-1e39", "scenarios[0].gravity[0]", "float", "3.4028235E+38", "-1e39");
            yield return Case("BoxAngleOverflows", "scenarios[0].terrain[1].angle", "-1e400", "scenarios[0].terrain[1].angle", "float");
            // Negative or zero sizes, and values outside the core's limits.
            yield return Case("NegativeBoxWidth", "scenarios[0].terrain[1].size[0]", "-2", "scenarios[0].terrain[1].size[0]", "positive", "-2");
            yield return Case("ZeroCircleRadius", "scenarios[0].terrain[2].radius", "0", "scenarios[0].terrain[2].radius", "positive", "0");
            yield return Case("NegativeBodyRadius", "scenarios[0].body.shape", "{\"type\": \"circle\", \"radius\": -1}", "scenarios[0].body.shape.radius", "positive", "-1");
            yield return Case("NegativeBodyBoxHeight", "scenarios[0].body.shape", "{\"type\": \"box\", \"size\": [1, -1]}", "scenarios[0].body.shape.size[1]", "positive", "-1");
            yield return Case("ZeroCapsuleWidth", "scenarios[0].body.shape", "{\"type\": \"capsule\", \"size\": [0, 1]}", "scenarios[0].body.shape.size[0]", "positive", "0");
            yield return Case("ZeroFixedDeltaTime", "scenarios[0].fixedDeltaTime", "0", "scenarios[0].fixedDeltaTime", "time step", "[0.0001, 1]", "0");
            yield return Case("NegativeContactOffset", "scenarios[0].contactOffset", "-0.01", "scenarios[0].contactOffset", "contact offset", "[0, 1]");
            yield return Case("NegativeDamping", "scenarios[0].body.linearDamping", "-1", "scenarios[0].body.linearDamping", "damping", "[0,");
            yield return Case("GroundAngleAbove89", "scenarios[0].maxGroundAngle", "95", "scenarios[0].maxGroundAngle", "angle", "[0, 89]", "95");
            yield return Case("ZeroMaxSteps", "scenarios[0].predictor.maxSteps", "0", "scenarios[0].predictor.maxSteps", "integer", "[1, 100000]", "0");
            yield return Case("ZeroMaxTime", "scenarios[0].predictor.maxTime", "0", "scenarios[0].predictor.maxTime", "positive");
            // Degenerate and non-convex polygons, degenerate chains.
            yield return Case("PolygonWithTwoPoints", "scenarios[0].terrain[3].points", "[[0, 0], [1, 0]]", "scenarios[0].terrain[3].points", "3 to 8", "2");
            yield return Case("PolygonWithNinePoints", "scenarios[0].terrain[3].points", Circle(9), "scenarios[0].terrain[3].points", "3 to 8", "9");
            yield return Case("CollinearPolygon", "scenarios[0].terrain[3].points", "[[0, 0], [1, 1], [2, 2]]", "scenarios[0].terrain[3].points", "degenerate");
            yield return Case("PolygonRepeatsPoint", "scenarios[0].terrain[3].points", "[[0, 0], [0, 0], [1, 1]]", "scenarios[0].terrain[3].points[1]", "previous point");
            yield return Case("PolygonClosedByHand", "scenarios[0].terrain[3].points", "[[0, 0], [1, 0], [1, 1], [0, 0]]", "scenarios[0].terrain[3].points[3]", "first point");
            yield return Case("DartPolygon", "scenarios[0].terrain[3].points", "[[0, 0], [2, 1], [0, 2], [1, 1]]", "scenarios[0].terrain[3].points", "convex");
            yield return Case("PentagramPolygon", "scenarios[0].terrain[3].points", Pentagram(), "scenarios[0].terrain[3].points", "more than once");
            yield return Case("EdgeChainWithOnePoint", "scenarios[0].terrain[0].points", "[[0, 0]]", "scenarios[0].terrain[0].points", "at least 2", "1");
            yield return Case("EdgeChainZeroLengthEdge", "scenarios[0].terrain[0].points", "[[0, 0], [1, 0], [1, 0]]", "scenarios[0].terrain[0].points[2]", "previous point");
            // Unknown shape types and unknown fields.
            yield return Case("UnknownTerrainType", "scenarios[0].terrain[1].type", "\"triangle\"", "scenarios[0].terrain[1].type", "terrain type", "\"triangle\"");
            yield return Case("UnknownBodyShape", "scenarios[0].body.shape", "{\"type\": \"sphere\"}", "scenarios[0].body.shape.type", "shape", "\"sphere\"");
            yield return Case("MisspeltField", "scenarios[0].body.velocty", "[1, 2]", "scenarios[0].body.velocty", "unknown field");
            yield return Case("FieldOfOtherShapeType", "scenarios[0].terrain[2].size", "[1, 1]", "scenarios[0].terrain[2].size", "unknown field", "circle");
            yield return Case("BodyFieldOfOtherShapeType", "scenarios[0].body.shape", "{\"type\": \"point\", \"radius\": 1}", "scenarios[0].body.shape.radius", "unknown field", "point");
            yield return Case("DescriptionIsNumber", "scenarios[0].description", "5", "scenarios[0].description", "string", "5");
            yield return Case("UnknownCollisionDetection", "scenarios[0].body.collisionDetection", "\"sometimes\"", "scenarios[0].body.collisionDetection", "\"continuous\"", "\"discrete\"", "\"sometimes\"");
            yield return Case("PredictorIsNull", "scenarios[0].predictor", "null", "scenarios[0].predictor", "predictor", "null");
            yield return Case("PointsAreNull", "scenarios[0].terrain[0].points", "null", "scenarios[0].terrain[0].points", "points", "null");
            yield return Case("PointComponentIsString", "scenarios[0].terrain[0].points[2]", "[6, \"two\"]", "scenarios[0].terrain[0].points[2][1]", "number", "string");
            // Out of the reference casters' range, which .NET would report as "(Parameter 'center')".
            yield return Case("TerrainFarAway", "scenarios[0].terrain[1].center", "[1e30, 0]", "scenarios[0].terrain[1].center[0]", "coordinate", "1E+09");
            yield return Case("ChainPointFarAway", "scenarios[0].terrain[0].points[1]", "[2, -1e30]", "scenarios[0].terrain[0].points[1][1]", "coordinate");
        }

        // Bounce and moving-terrain fields (materials, bounces, terrain motion).
        static IEnumerable<TestCaseData> BounceAndMoverCases()
        {
            yield return new TestCaseData("scenarios[0].predictor.bounces", "-1", "scenarios[0].predictor.bounces", new[] { "integer", "[0, 999]", "-1" }).SetName("Bounces_Negative");
            yield return new TestCaseData("scenarios[0].predictor.bounces", "1.5", "scenarios[0].predictor.bounces", new[] { "integer" }).SetName("Bounces_Fraction");
            yield return new TestCaseData("scenarios[0].predictor.bounces", "null", "scenarios[0].predictor.bounces", new string[0]).SetName("Bounces_Null");
            yield return new TestCaseData("scenarios[0].body.restitution", "-0.5", "scenarios[0].body.restitution", new[] { "restitution", "[0, 1000000]", "-0.5" }).SetName("Restitution_Negative");
            yield return new TestCaseData("scenarios[0].terrain[1].friction", "-1", "scenarios[0].terrain[1].friction", new[] { "friction" }).SetName("TerrainFriction_Negative");
            yield return new TestCaseData("scenarios[0].terrain[1].velocity", "[1]", "scenarios[0].terrain[1].velocity", new string[0]).SetName("TerrainVelocity_OneComponent");
            yield return new TestCaseData("scenarios[0].terrain[2].velocity", "[1e30, 0]", "scenarios[0].terrain[2].velocity[0]", new[] { "speed" }).SetName("TerrainVelocity_Huge");
            yield return new TestCaseData("scenarios[0].terrain[0].angularVelocity", "1e6", "scenarios[0].terrain[0].angularVelocity", new[] { "angular velocity" }).SetName("AngularVelocity_Huge");
        }

        [TestCaseSource(nameof(Cases))]
        [TestCaseSource(nameof(BounceAndMoverCases))]
        public void Predict_BadField_ExitTwoWithOneLineNamingThePath(string path, string rawJson, string expectedPath, string[] facts)
        {
            string file = TempFiles.Write(ScenarioJson.With(path, rawJson));

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, file + ": " + expectedPath, facts);
            Assert.That(run.Stderr, Does.Not.Contain("   at ").And.Not.Contain("Exception"), "no stack trace");
        }

        [TestCaseSource(nameof(Cases))]
        [TestCaseSource(nameof(BounceAndMoverCases))]
        public void Draw_BadField_ExitTwoWithOneLineNamingThePath(string path, string rawJson, string expectedPath, string[] facts)
        {
            string file = TempFiles.Write(ScenarioJson.With(path, rawJson));

            CliRun run = CliRun.Of("draw", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, file + ": " + expectedPath, facts);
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
