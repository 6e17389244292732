using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Text;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// Draws the documentation's two pictures on the twin: what the Scene-view gizmo draws (its own code, through the draw
    /// recorder) and a strip of the Landing Legs sample's first seconds. Writes SVG, then PNG with rsvg-convert.
    /// Usage: dotnet run --project Headless~/PlayMode.Render -- [output folder, default Documentation~/images]
    /// </summary>
    public static class Program
    {
        static readonly Color k_Paper = new Color(0.97f, 0.97f, 0.96f);
        static readonly Color k_Solid = new Color(0.55f, 0.55f, 0.58f);

        /// <summary>Entry point.</summary>
        public static int Main(string[] args)
        {
            string folder = args.Length > 0 ? args[0] : Path.Combine(FindPackageRoot(), "Documentation~", "images");
            Directory.CreateDirectory(folder);
            Write(Path.Combine(folder, "gizmo-twin"), Gizmo());
            Write(Path.Combine(folder, "landing-legs-strip"), Strip());
            return 0;
        }

        static string Gizmo()
        {
            PlayerLoop.ResetWorld();
            Physics2D.simulationMode = SimulationMode2D.Script;
            EditorCalls.HandleSize = 1.6f;
            var boxes = new List<BoxCollider2D>
            {
                Box("Ground", new Vector2(0f, -0.5f), new Vector2(16f, 1f), 0f),
                Box("Platform", new Vector2(3.2f, 1.6f), new Vector2(2.4f, 0.4f), 0f),
                Box("Ramp", new Vector2(-4.5f, 0.2f), new Vector2(3f, 0.6f), 15f),
            };
            var go = new GameObject("Body");
            go.transform.position = new Vector3(-2.5f, 1.4f, 0f);
            Rigidbody2D body = go.AddComponent<Rigidbody2D>();
            body.freezeRotation = true;
            body.SetLinearVelocity(new Vector2(3.6f, 7.2f));
            go.AddComponent<CircleCollider2D>().radius = 0.4f;
            LandingPredictor predictor = go.AddComponent<LandingPredictor>();
            predictor.UpdateMode = PredictionUpdateMode.Manual;
            Physics2D.SyncTransforms();

            List<DrawCall> calls = GizmoDraw.Selected(predictor);

            var svg = new Svg(new Rect(-6.5f, -1.2f, 12f, 6.2f), 80f);
            foreach (BoxCollider2D box in boxes)
                svg.Polygon(Corners(box), k_Solid);
            svg.Circle(go.transform.position, 0.4f, new Color(0.2f, 0.35f, 0.7f), 2f);
            Draw(svg, calls);
            svg.Text(new Vector3(-6.3f, 4.7f, 0f), "LandingPredictor gizmo (its draw calls, recorded on the twin)", new Color(0.2f, 0.2f, 0.2f), 16f);
            return svg.Document(k_Paper);
        }

        static void Draw(Svg svg, List<DrawCall> calls)
        {
            foreach (DrawCall call in calls)
            {
                switch (call.Source)
                {
                    case DrawSource.Gizmos:
                    case DrawSource.DebugDrawLine:
                        svg.Line(call.From, call.To, call.Color, 3f);
                        break;
                    case DrawSource.Handles:
                        if (call.Radius > 0f)
                            svg.Circle(call.From, call.Radius, call.Color, 2f);
                        else
                            svg.Line(call.From, call.To, call.Color, 2f);
                        break;
                    case DrawSource.Label:
                        svg.Text(call.From, call.Text ?? "", new Color(call.Color.r * 0.7f, call.Color.g * 0.7f, call.Color.b * 0.7f), 15f);
                        break;
                }
            }
        }

        // Eight frames of the sample's start in two rows, all through one fixed camera over the level's left part.
        static string Strip()
        {
            PlayerLoop.ResetWorld();
            var run = new DemoRun();
            run.Run(200, recordLines: true);
            int[] frames = { 20, 34, 44, 54, 64, 74, 84, 110 };
            var view = new Rect(-11.8f, -0.9f, 8.4f, 5.2f);
            const float scale = 46f;
            const int columns = 4, gap = 6;
            var panels = new StringBuilder();
            int panelWidth = 0, panelHeight = 0;
            for (int i = 0; i < frames.Length; i++)
            {
                DemoRun.FrameState f = run.Frames[Math.Min(frames[i], run.Frames.Count - 1)];
                var panel = new Svg(view, scale);
                foreach (var (color, triangle) in f.Meshes)
                    panel.Polygon(triangle, color);
                foreach (var (color, points) in f.Lines)
                    panel.Polyline(points, color, 3f);
                panel.Text(new Vector3(view.X + 0.15f, view.Y + view.Height - 0.4f, 0f),
                    $"t = {f.FixedSteps * 0.02f:F2} s · {f.Prediction.Status}", new Color(0.2f, 0.2f, 0.2f), 14f);
                panelWidth = panel.Width;
                panelHeight = panel.Height;
                int x = (i % columns) * (panelWidth + gap), y = (i / columns) * (panelHeight + gap);
                panels.Append(panel.Group(x, y));
                panels.Append($"<rect x=\"{x}\" y=\"{y}\" width=\"{panelWidth}\" height=\"{panelHeight}\" fill=\"none\" stroke=\"#999\"/>");
            }
            int rows = (frames.Length + columns - 1) / columns;
            int width = columns * (panelWidth + gap) - gap, height = rows * (panelHeight + gap) - gap;
            return $"<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\"><rect width=\"100%\" height=\"100%\" fill=\"#eef2fa\"/>{panels}</svg>";
        }

        static BoxCollider2D Box(string name, Vector2 centre, Vector2 size, float angle)
        {
            var go = new GameObject(name);
            go.transform.position = centre;
            go.transform.eulerAngles = new Vector3(0f, 0f, angle);
            BoxCollider2D box = go.AddComponent<BoxCollider2D>();
            box.size = size;
            return box;
        }

        static Vector3[] Corners(BoxCollider2D box)
        {
            Vector2 h = box.size * 0.5f;
            Transform t = box.transform;
            return new[]
            {
                t.TransformPoint(new Vector2(-h.x, -h.y)), t.TransformPoint(new Vector2(h.x, -h.y)),
                t.TransformPoint(new Vector2(h.x, h.y)), t.TransformPoint(new Vector2(-h.x, h.y)),
            };
        }

        static void Write(string basePath, string svg)
        {
            File.WriteAllText(basePath + ".svg", svg);
            var start = new ProcessStartInfo("rsvg-convert", $"-o \"{basePath}.png\" \"{basePath}.svg\"") { UseShellExecute = false };
            using (Process p = Process.Start(start))
            {
                p.WaitForExit();
                if (p.ExitCode != 0)
                    throw new InvalidOperationException("rsvg-convert failed for " + basePath + ".svg");
            }
            File.Delete(basePath + ".svg");
            Console.WriteLine("wrote " + basePath + ".png");
        }

        static string FindPackageRoot()
        {
            for (string dir = AppContext.BaseDirectory; dir != null; dir = Path.GetDirectoryName(dir))
            {
                if (File.Exists(Path.Combine(dir, "package.json")) && Directory.Exists(Path.Combine(dir, "Headless~")))
                    return dir;
            }
            throw new InvalidOperationException("package root (package.json) not found above " + AppContext.BaseDirectory);
        }
    }
}
