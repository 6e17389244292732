using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// When the moving terrain is drawn: each mover at the time of every contact the default (fixed-step) model makes on it,
    /// in order (the first is its main pose), or, when that model never touches it, at the end of that model's first flight
    /// (its first contact or the end of the search).
    /// </summary>
    internal static class MoverPoses
    {
        /// <summary>The times (seconds from the start) each moving <c>terrain[i]</c> is drawn at; absent for static shapes.</summary>
        public static Dictionary<int, List<float>> Times(ScenePanel panel)
        {
            var times = new Dictionary<int, List<float>>();
            ModelRun run = panel.Runs.Find(r => r.Model == MotionModel.FixedStep);
            if (run == null) return times;
            Scenario s = panel.Entry.Scenario;
            SceneGeometry world = panel.Entry.World;
            for (int i = 0; i < s.Terrain.Count; i++)
                if (s.Terrain[i].Moves) times[i] = new List<float>();
            if (run.Bounces != null)
                for (int k = 0; k < run.Bounces.Result.Count; k++) Add(times, world, run.Bounces.Contacts[k].Contact);
            else if (run.Hit)
                Add(times, world, run.Result);
            float end = run.Hit ? run.Result.Time : System.Math.Max(0, run.PathCount - 2) * run.Step;
            foreach (List<float> list in times.Values)
                if (list.Count == 0) list.Add(end);
            return times;
        }

        static void Add(Dictionary<int, List<float>> times, SceneGeometry world, in LandingResult contact)
        {
            if (times.TryGetValue(world.TerrainIndexOf(contact.SurfaceId), out List<float> list)) list.Add(contact.Time);
        }

        /// <summary><paramref name="shape"/> as it is at <paramref name="time"/>: a box becomes the polygon of its corners.</summary>
        public static TerrainSpec At(TerrainSpec shape, float time)
        {
            var mover = new TerrainMover(null, shape.Velocity, shape.AngularVelocity, shape.Pivot);
            var posed = new TerrainSpec { Kind = shape.Kind, Path = shape.Path, TwoSided = shape.TwoSided, Radius = shape.Radius, Size = shape.Size };
            posed.Center = mover.PositionOf(shape.Center, time);
            posed.Angle = shape.Angle + shape.AngularVelocity * time;
            if (shape.Points != null)
            {
                posed.Points = new Vector2[shape.Points.Length];
                for (int i = 0; i < shape.Points.Length; i++) posed.Points[i] = mover.PositionOf(shape.Points[i], time);
            }
            return posed;
        }
    }
}
