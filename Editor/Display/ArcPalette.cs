namespace Touchdown.Display
{
    /// <summary>
    /// The colour of each <see cref="ArcOutcome"/>, and the fade of an arc that finds no landing. The editor's gizmo preferences
    /// hold one (Preferences ▸ Touchdown); <see cref="Default"/> uses the colour-blind-safe Okabe–Ito hues, lightened for the
    /// dark Scene view.
    /// </summary>
    internal struct ArcPalette
    {
        /// <summary>Strips a no-landing arc is cut into so it can fade toward its end (one line strip per colour).</summary>
        public const int FadeChunks = 6;

        /// <summary>Opacity factor of the last strip of a no-landing arc (the first has 1; linear in between).</summary>
        public const float FadeEndFactor = 0.15f;

        /// <summary>Landing on walkable ground (bluish green).</summary>
        public DisplayColor Ground;

        /// <summary>Hitting a wall first (orange).</summary>
        public DisplayColor Wall;

        /// <summary>Hitting a ceiling first (reddish purple).</summary>
        public DisplayColor Ceiling;

        /// <summary>No landing within the window (grey; drawn fading toward the end of the arc).</summary>
        public DisplayColor NoLanding;

        /// <summary>A prediction that could not run: the colour of its label (vermilion).</summary>
        public DisplayColor Invalid;

        /// <summary>The default colours.</summary>
        public static ArcPalette Default => new ArcPalette
        {
            Ground = new DisplayColor(0.20f, 0.85f, 0.60f, 1f),
            Wall = new DisplayColor(1.00f, 0.70f, 0.10f, 1f),
            Ceiling = new DisplayColor(0.90f, 0.55f, 0.75f, 1f),
            NoLanding = new DisplayColor(0.75f, 0.75f, 0.75f, 0.9f),
            Invalid = new DisplayColor(0.95f, 0.40f, 0.10f, 1f),
        };

        /// <summary>The colour of <paramref name="outcome"/>; fully transparent for <see cref="ArcOutcome.None"/> and undefined values.</summary>
        /// <param name="outcome">Any outcome.</param>
        /// <returns>The palette entry.</returns>
        public DisplayColor ColorFor(ArcOutcome outcome)
        {
            switch (outcome)
            {
                case ArcOutcome.Ground: return Ground;
                case ArcOutcome.Wall: return Wall;
                case ArcOutcome.Ceiling: return Ceiling;
                case ArcOutcome.NoLanding: return NoLanding;
                case ArcOutcome.Invalid: return Invalid;
                default: return default;
            }
        }

        /// <summary>
        /// The colour of strip <paramref name="chunk"/> of <paramref name="chunkCount"/> along an arc: <see cref="ColorFor"/>, and for
        /// <see cref="ArcOutcome.NoLanding"/> its opacity times <see cref="FadeFactor"/>, so the arc fades out where the search ended.
        /// </summary>
        /// <param name="outcome">The arc's outcome.</param>
        /// <param name="chunk">0-based strip index from the launch (clamped into range).</param>
        /// <param name="chunkCount">Strips in the arc (fewer than 2: no fade).</param>
        /// <returns>The strip's colour.</returns>
        public DisplayColor ChunkColor(ArcOutcome outcome, int chunk, int chunkCount)
        {
            DisplayColor color = ColorFor(outcome);
            return outcome == ArcOutcome.NoLanding ? color.ScaleAlpha(FadeFactor(chunk, chunkCount)) : color;
        }

        /// <summary>
        /// Opacity factor of strip <paramref name="chunk"/> of <paramref name="chunkCount"/>: 1 for the first, falling linearly to
        /// <see cref="FadeEndFactor"/> for the last. The index is clamped into [0, <paramref name="chunkCount"/> − 1]; fewer than 2 strips give 1.
        /// </summary>
        /// <param name="chunk">0-based strip index.</param>
        /// <param name="chunkCount">Strips in the arc.</param>
        /// <returns>The factor in [<see cref="FadeEndFactor"/>, 1].</returns>
        public static float FadeFactor(int chunk, int chunkCount)
        {
            if (chunkCount < 2 || chunk <= 0)
                return 1f;
            if (chunk >= chunkCount - 1)
                return FadeEndFactor;
            return 1f - (1f - FadeEndFactor) * chunk / (chunkCount - 1);
        }
    }
}
