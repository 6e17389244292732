using System;
using System.Globalization;
using System.Linq;
using System.Numerics;
using System.Text;
using System.Xml.Linq;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// <c>draw</c> on valid but extreme input: far from the origin, or with far more terrain than the view shows. The drawing
    /// must finish, stay small (its size follows the view, not the terrain) and never end in an internal error.
    /// </summary>
    public sealed class DrawLimitsTests
    {
        static readonly XNamespace s_Svg = "http://www.w3.org/2000/svg";

        [Test]
        public void Ticks_FarFromTheOrigin_BoundedAndIncreasing()
        {
            // At 1e16 neighbouring doubles are 2 apart, so adding a 0.5 step to x never moves it; the ticks come from an index.
            var ticks = GridPainter.Ticks(1e16 - 5, 1e16 + 5, 0.5);

            Assert.That(ticks.Count, Is.InRange(1, GridPainter.MaxTicks));
            for (int i = 1; i < ticks.Count; i++)
                Assert.That(ticks[i], Is.GreaterThan(ticks[i - 1]), "tick " + i);
            Assert.That(ticks.First(), Is.GreaterThanOrEqualTo(1e16 - 5));
            Assert.That(ticks.Last(), Is.LessThanOrEqualTo(1e16 + 5));
        }

        [Test]
        public void Ticks_NearTheOrigin_EveryMultipleOfTheStep()
        {
            var ticks = GridPainter.Ticks(-1.2, 3.1, 0.5);

            Assert.That(ticks, Is.EqualTo(new[] { -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0 }).Within(1e-12));
        }

        [Test]
        public void Draw_BodyAt1e16_FinishesWithASmallDrawing()
        {
            string file = TempFiles.Write(ScenarioJson.With("scenarios[0].body.position", "[1e16, 2]"));

            CliRun run = CliRun.Of("draw", file);

            Assert.That(run.Stderr, Does.Not.Contain("internal error"));
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(XDocument.Parse(run.Stdout).Root.Name, Is.EqualTo(s_Svg + "svg"));
            Assert.That(run.Stdout.Length, Is.LessThan(100_000), "characters of SVG");
        }

        [Test]
        public void Draw_HugeChainUnderAShortJump_SvgSizeFollowsTheView()
        {
            // 200 001 points 0.1 m apart over 20 km of floor, with a jump of a few metres near x = 0.
            var points = new StringBuilder();
            for (int i = -100_000; i <= 100_000; i++)
                points.Append(i == -100_000 ? "" : ",").Append('[').Append((i * 0.1).ToString("R", CultureInfo.InvariantCulture)).Append(",0]");
            string file = TempFiles.Write(ScenarioJson.With("scenarios[0].terrain", "[{\"type\": \"edge-chain\", \"points\": [" + points + "]}]"));

            CliRun run = CliRun.Of("draw", file);

            Assert.That(run.Stderr, Does.Not.Contain("internal error"));
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            XDocument svg = XDocument.Parse(run.Stdout);
            int terrainPoints = svg.Descendants(s_Svg + "polyline").Where(e => (string)e.Attribute("stroke-width") == "3")
                .Sum(e => ((string)e.Attribute("points")).Split(' ').Length);
            Assert.That(terrainPoints, Is.InRange(2, 2_000), "terrain points written");
            Assert.That(run.Stdout.Length, Is.LessThan(300_000), "characters of SVG (the file is " + new System.IO.FileInfo(file).Length + " bytes)");
        }

        [Test]
        public void Draw_ManyScenarios_DrawsAtMostMaxPanelsAndSaysSo()
        {
            int count = FigureWriter.MaxPanels + 12;
            var root = System.Text.Json.Nodes.JsonNode.Parse(ScenarioJson.Valid);
            var scenarios = root["scenarios"].AsArray();
            string one = scenarios[0].ToJsonString();
            scenarios.Clear();
            for (int i = 0; i < count; i++)
            {
                var copy = System.Text.Json.Nodes.JsonNode.Parse(one);
                copy["name"] = "s" + i;
                scenarios.Add(copy);
            }
            string path = TempFiles.Write(root.ToJsonString());

            CliRun run = CliRun.Of("draw", path);

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            XDocument svg = XDocument.Parse(run.Stdout);
            Assert.That(svg.Descendants(s_Svg + "g").Count(g => (string)g.Attribute("class") == "panel"), Is.EqualTo(FigureWriter.MaxPanels));
            Assert.That(svg.Descendants(s_Svg + "text").Any(t => t.Value.Contains("the first " + FigureWriter.MaxPanels + " of " + count + " scenarios drawn")), Is.True);
        }

        [Test]
        public void ViewClip_TwoAndAHalfMillionPointChain_KeepsOnlyTheVisibleStretch()
        {
            // A 10 m window on a 250 km zigzag of 2.5 million points, 0.1 m apart.
            var chain = new Vector2[2_500_000];
            for (int i = 0; i < chain.Length; i++)
                chain[i] = new Vector2((i - chain.Length / 2) * 0.1f, (i & 1) * 0.05f);
            var world = WorldBox.Empty;
            world.Include(new Vector2(-5, -1));
            world.Include(new Vector2(5, 1));
            var view = new Viewport(world, 0, 0, 740, 370);

            var pieces = ViewClip.Polyline(view, chain, false);

            int kept = pieces.Sum(p => p.Length);
            double margin = 24 / view.Scale; // the clip margin, in world units
            int visible = (int)Math.Ceiling((view.MaxX - view.MinX + 2 * margin) / 0.1) + 2;
            Assert.That(pieces, Has.Count.EqualTo(1), "one continuous stretch");
            Assert.That(kept, Is.InRange(visible - 4, visible), "points kept");
            foreach (Vector2 p in pieces[0])
                Assert.That(p.X, Is.InRange(-24f - 1e-3f, 740f + 24f + 1e-3f), "pixel x inside the clip margin");
        }

        [Test]
        public void ViewClip_PolygonCrossingTheView_CutToTheGrownView()
        {
            var world = WorldBox.Empty;
            world.Include(new Vector2(0, 0));
            world.Include(new Vector2(10, 5));
            var view = new Viewport(world, 0, 0, 740, 370);
            var huge = new[] { new Vector2(-1e6f, -1e6f), new Vector2(1e6f, -1e6f), new Vector2(1e6f, 2.5f), new Vector2(-1e6f, 2.5f) };

            Vector2[] cut = ViewClip.Polygon(view, huge);

            float top = view.PixelY(2.5);
            Assert.That(cut, Has.Length.EqualTo(4), "the rectangle stays a rectangle");
            foreach (Vector2 p in cut)
            {
                Assert.That(p.X, Is.InRange(-24.01f, 764.01f));
                Assert.That(p.Y, Is.EqualTo(top).Within(0.01f).Or.EqualTo(370f + 24f).Within(0.01f));
            }
        }
    }
}
