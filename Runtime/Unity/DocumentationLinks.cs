namespace Touchdown
{
    /// <summary>Where the package's documentation lives; the one source for every <c>[HelpURL]</c> and inspector link.</summary>
    internal static class DocumentationLinks
    {
        /// <summary>The package's documentation folder (Documentation~ in the repository).</summary>
        public const string Root = "https://github.com/touchdown-dev/touchdown/blob/main/Documentation~/";

        /// <summary>The LandingPredictor manual: properties, status table, script API, limits.</summary>
        public const string LandingPredictor = Root + "landing-predictor.md";

        /// <summary>The Scene-view gizmo, the inspector and the in-game arc renderer.</summary>
        public const string GizmoAndInspector = Root + "gizmo-and-inspector.md";
    }
}
