using System;
using System.IO;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// The <c>accuracy</c> mode: landing error of every contender against independent ground truth, the closed-form models
    /// against the engine, and the fixed-step model against the ghost loop (the same registration rule, every step cast). Deterministic (fixed seeds, no timing).
    /// </summary>
    public static class AccuracyReport
    {
        /// <summary>Random launches per single-body case (the batch case uses its 1 000 agents).</summary>
        public const int LaunchesPerCase = 2000;

        /// <summary>Writes the three tables.</summary>
        /// <param name="writer">Destination.</param>
        public static void Write(TextWriter writer)
        {
            var truthTable = new MarkdownTable(
                "Case", "Contender", "Truth", "Launches", "Compared", "Wrong surface", "Landing missed", "Step ≠ truth",
                "Time err median (ms)", "Time err worst (ms)", "Point err median (mm)", "Point err worst (mm)");
            var engineTable = new MarkdownTable(
                "Case", "Contender", "Compared", "Time err mean signed (ms)", "Time err median (ms)", "Time err worst (ms)",
                "Point err median (mm)", "Point err worst (mm)");
            var ghostTable = new MarkdownTable(
                "Case", "Launches", "Landed ≠", "Surface ≠", "Step ≠", "Time diff max (ms)", "Point diff max (mm)", "Point diff > 0.1 mm");

            foreach (CaseKind kind in Enum.GetValues<CaseKind>())
            {
                Workload work = Workloads.ForCase(kind, kind == CaseKind.Batch ? Workloads.BatchAgents : LaunchesPerCase);
                TruthHit[] parabola = Runs.Parabola(work);
                TruthHit[] engine = Runs.Engine(work, true);
                TruthHit[] bare = Runs.Engine(work, false);
                Outcome[] fixedStep = null, ghost = null;
                foreach (Contender c in Contenders.All)
                {
                    Outcome[] outcomes = Runs.Predict(c, work, out _);
                    bool closed = Contenders.IsClosedForm(c);
                    AddTruthRow(truthTable, kind, c, closed ? "parabola" : "Box2D rule, double", outcomes, closed ? parabola : engine, !closed);
                    if (closed)
                        AddEngineRow(engineTable, kind, c, outcomes, bare);
                    if (c == Contender.FixedStep)
                        fixedStep = outcomes;
                    if (c == Contender.Ghost)
                        ghost = outcomes;
                }
                AddGhostRow(ghostTable, kind, fixedStep, ghost);
            }

            writer.WriteLine("### Landing error against ground truth");
            writer.WriteLine();
            writer.WriteLine("Paper and analytic: closed-form parabola–segment intersection in double. Fixed-step and ghost loop (\"Box2D rule, double\"):");
            writer.WriteLine("Box2D's recurrence iterated in double at 50 Hz and the engine's registration rule decided exactly in double on each step");
            writer.WriteLine("(continuous: a step whose sweep gets within T − 0.25·slop, T = 0.005, registers in that step where the separation is T;");
            writer.WriteLine("otherwise a step ending within the 0.01 skin registers in the next step at that pose).");
            writer.WriteLine("Errors use launches where both the contender and the truth land; \"Landing missed\" counts the rest.");
            writer.WriteLine("A tie is a step mismatch at the same instant (within 1 µs): the contact falls on a step boundary.");
            writer.WriteLine();
            truthTable.Write(writer);
            writer.WriteLine("### Closed-form models against the engine (step bias)");
            writer.WriteLine();
            writer.WriteLine("Truth: Box2D's recurrence at 50 Hz in double, without skin (the engine path's geometric touch).");
            writer.WriteLine("Positive signed error: the prediction lands later than the engine body.");
            writer.WriteLine();
            engineTable.Write(writer);
            writer.WriteLine("### Fixed-step model against the ghost loop");
            writer.WriteLine();
            writer.WriteLine("Same launches, same rule (the ghost loop casts every step exactly); required: identical step everywhere and every point within 0.1 mm.");
            writer.WriteLine();
            ghostTable.Write(writer);
        }

        static void AddTruthRow(MarkdownTable table, CaseKind kind, Contender c, string truthName, Outcome[] outcomes, TruthHit[] truth, bool checkStep)
        {
            var time = new Samples();
            var point = new Samples();
            int wrongSurface = 0, missed = 0, wrongStep = 0, ties = 0;
            for (int i = 0; i < outcomes.Length; i++)
            {
                Outcome o = outcomes[i];
                TruthHit t = truth[i];
                if (o.Landed != t.Landed)
                {
                    missed++;
                    continue;
                }
                if (!t.Landed)
                    continue;
                if (o.SurfaceId != t.SurfaceId)
                    wrongSurface++;
                if (checkStep && o.Step != t.Step)
                {
                    wrongStep++;
                    if (Math.Abs(o.Time - t.Time) < 1e-6)
                        ties++; // the same instant, named as the end of one step or the start of the next
                }
                time.Add(1000.0 * Math.Abs(o.Time - t.Time));
                point.Add(1000.0 * new Vector2d(t.X, t.Y).DistanceTo(o.Body));
            }
            table.Add(kind.ToString(), c.ToString(), truthName, MarkdownTable.Int(outcomes.Length), MarkdownTable.Int(time.Count),
                MarkdownTable.Int(wrongSurface), MarkdownTable.Int(missed), checkStep ? StepCell(wrongStep, ties) : "–",
                MarkdownTable.Num(time.Median), MarkdownTable.Num(time.Max), MarkdownTable.Num(point.Median), MarkdownTable.Num(point.Max));
        }

        static string StepCell(int mismatches, int ties) =>
            MarkdownTable.Int(mismatches) + (ties > 0 ? " (" + MarkdownTable.Int(ties) + (ties == 1 ? " tie)" : " ties)") : string.Empty);

        static void AddEngineRow(MarkdownTable table, CaseKind kind, Contender c, Outcome[] outcomes, TruthHit[] engine)
        {
            var signed = new Samples();
            var time = new Samples();
            var point = new Samples();
            for (int i = 0; i < outcomes.Length; i++)
            {
                if (!outcomes[i].Landed || !engine[i].Landed)
                    continue;
                double dt = 1000.0 * (outcomes[i].Time - engine[i].Time);
                signed.Add(dt);
                time.Add(Math.Abs(dt));
                point.Add(1000.0 * new Vector2d(engine[i].X, engine[i].Y).DistanceTo(outcomes[i].Body));
            }
            table.Add(kind.ToString(), c.ToString(), MarkdownTable.Int(time.Count), MarkdownTable.Num(signed.Mean),
                MarkdownTable.Num(time.Median), MarkdownTable.Num(time.Max), MarkdownTable.Num(point.Median), MarkdownTable.Num(point.Max));
        }

        static void AddGhostRow(MarkdownTable table, CaseKind kind, Outcome[] fixedStep, Outcome[] ghost)
        {
            int landed = 0, surface = 0, step = 0, far = 0;
            double timeMax = 0.0, pointMax = 0.0;
            for (int i = 0; i < ghost.Length; i++)
            {
                Outcome f = fixedStep[i], g = ghost[i];
                if (f.Landed != g.Landed)
                {
                    landed++;
                    continue;
                }
                if (!g.Landed)
                    continue;
                if (f.SurfaceId != g.SurfaceId)
                    surface++;
                if (f.Step != g.Step)
                    step++;
                double d = 1000.0 * Vector2d.From(g.Body).DistanceTo(f.Body);
                if (d > 0.1)
                    far++;
                pointMax = Math.Max(pointMax, d);
                timeMax = Math.Max(timeMax, 1000.0 * Math.Abs(f.Time - g.Time));
            }
            table.Add(kind.ToString(), MarkdownTable.Int(ghost.Length), MarkdownTable.Int(landed), MarkdownTable.Int(surface),
                MarkdownTable.Int(step), MarkdownTable.Num(timeMax), MarkdownTable.Num(pointMax), MarkdownTable.Int(far));
        }
    }
}
