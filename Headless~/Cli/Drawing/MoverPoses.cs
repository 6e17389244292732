using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Where the moving terrain is drawn: each mover at the time of the default (fixed-step) model's last contact on it, or,
    /// when that model never touched it, at the end of that model's first flight (its first contact or the end of the search).
    /// </summary>
    internal static class MoverPoses
    {
        /// <summary>The time (seconds from the start) each moving <c>terrain[i]</c> is drawn at; absent for static shapes.</summary>
        public static Dictionary<int, float> Times(ScenePanel panel)
        {
            var times = new Dictionary<int, float>();
            ModelRun run = panel.Runs.Find(r => r.Model == MotionModel.FixedStep);
            Scenario s = panel.Entry.Scenario;
            if (run == null) return times;
            float end = run.Hit ? run.Result.Time : System.Math.Max(0, run.PathCount - 2) * run.Step;
            for (int i = 0; i < s.Terrain.Count; i++)
                if (s.Terrain[i].Moves) times[i] = end;
            SceneGeometry world = panel.Entry.World;
            if (run.Hit && s.Terrain[System.Math.Max(0, world.TerrainIndexOf(run.Result.SurfaceId))].Moves)
                times[world.TerrainIndexOf(run.Result.SurfaceId)] = run.Result.Time;
            if (run.Bounces != null)
            {
                for (int k = 0; k < run.Bounces.Result.Count; k++)
                {
                    LandingResult c = run.Bounces.Contacts[k].Contact;
                    int index = world.TerrainIndexOf(c.SurfaceId);
                    if (index >= 0 && s.Terrain[index].Moves) times[index] = c.Time;
                }
            }
            return times;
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
