using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>A block of landing labels (pixels) for runs that land close together, and where it goes.</summary>
    internal sealed class LabelBlock
    {
        public const float LineHeight = 15f;
        const float k_CharWidth = 6.7f; // bold 11.5 px DejaVu Sans

        public Vector2 Contact;
        public Vector2 Normal;
        public Vector2 Side;
        public List<ModelRun> Runs = new List<ModelRun>();
        public float Left, Top, Width, Height;

        public static string Text(ModelRun run) =>
            Names.Of(run.Model) + "  t = " + Svg.Label(run.Result.Time, 4) + " s, step " + run.Result.Step;

        /// <summary>
        /// Tries spots (kept inside <paramref name="area"/>: pixel x, y, width, height) beyond the normal arrow's tip on either side, and beside the contact, and keeps the one that hides
        /// the fewest path points without covering an earlier block, <paramref name="obstacles"/> or terrain, preferring near spots.
        /// </summary>
        public void Place(Vector4 area, List<LabelBlock> earlier, List<Vector2> pathPixels, List<Vector4> obstacles, TerrainPixels terrain)
        {
            int chars = 0;
            foreach (ModelRun run in Runs) chars = Math.Max(chars, Text(run).Length);
            Width = chars * k_CharWidth;
            Height = Runs.Count * LineHeight;
            // Half the block's extent along the normal and along the side: a rectangle's support in a direction d is
            // |d.x|·W/2 + |d.y|·H/2, so a block beside a wall's horizontal normal is offset by half its width, not its height.
            float alongNormal = Math.Abs(Normal.X) * Width / 2 + Math.Abs(Normal.Y) * Height / 2;
            float alongSide = Math.Abs(Side.X) * Width / 2 + Math.Abs(Side.Y) * Height / 2;
            float bestScore = float.PositiveInfinity, bestLeft = 0, bestTop = 0;
            foreach (float distance in new[] { 50f, 85f, 125f, 170f, -1f })
            {
                foreach (float sign in new[] { 1f, -1f })
                {
                    Vector2 centre = distance > 0
                        ? Contact + Normal * (distance + alongNormal) + Side * sign * (alongSide + 10f)
                        : Contact + Side * sign * (alongSide + 30f) + Normal * (alongNormal + 8f);
                    Left = Math.Min(Math.Max(centre.X - Width / 2, area.X + 6), area.X + area.Z - Width - 6);
                    Top = Math.Min(Math.Max(centre.Y - Height / 2, area.Y + 6), area.Y + area.W - Height - 6);
                    float score = Score(earlier, pathPixels, obstacles, terrain) + Math.Abs(distance) * 0.05f + (sign < 0 ? 2f : 0f);
                    if (score < bestScore)
                    {
                        bestScore = score;
                        bestLeft = Left;
                        bestTop = Top;
                    }
                }
            }
            Left = bestLeft;
            Top = bestTop;
        }

        public Vector2 NearestEdgePoint(Vector2 p) =>
            new Vector2(Math.Min(Math.Max(p.X, Left - 3), Left + Width + 3), Math.Min(Math.Max(p.Y, Top - 2), Top + Height + 2));

        float Score(List<LabelBlock> earlier, List<Vector2> pathPixels, List<Vector4> obstacles, TerrainPixels terrain)
        {
            float score = 0;
            foreach (LabelBlock o in earlier)
                if (Overlaps(o.Left, o.Top, o.Width, o.Height)) score += 1000;
            foreach (Vector4 o in obstacles)
                if (Overlaps(o.X, o.Y, o.Z, o.W)) score += 1000;
            score += 60 * terrain.Covered(Left - 3, Top - 2, Width + 6, Height + 4);
            foreach (Vector2 p in pathPixels)
                if (p.X > Left - 6 && p.X < Left + Width + 6 && p.Y > Top - 6 && p.Y < Top + Height + 6) score += 10;
            if (Contact.X > Left - 10 && Contact.X < Left + Width + 10 && Contact.Y > Top - 10 && Contact.Y < Top + Height + 10) score += 500;
            return score;
        }

        bool Overlaps(float left, float top, float width, float height) =>
            Left < left + width + 8 && left < Left + Width + 8 && Top < top + height + 6 && top < Top + Height + 6;
    }
}
