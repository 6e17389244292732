namespace Touchdown.Editor
{
    // Serialized property paths of LandingPredictor that the inspector anchors help boxes to, draws inline or edits directly. They
    // must match the serialized fields in Runtime/Unity (LandingPredictor.cs and PredictorSettings.cs) exactly: serialized
    // names are permanent, a rename there needs one here. An anchor that no longer matches does not lose its help box: the
    // inspector draws unplaced boxes after the last field.
    internal static class PredictorFieldNames
    {
        public const string Script = "m_Script";
        public const string Settings = "m_Settings";
        public const string TimeStep = Settings + "." + nameof(PredictorSettings.TimeStep);
        public const string GroundLayers = Settings + "." + nameof(PredictorSettings.GroundLayers);
        public const string CapsuleDirection = Settings + "." + nameof(PredictorSettings.CapsuleDirection);
        public const string PreviewLaunchVelocity = "m_PreviewLaunchVelocity";
        public const string PreviewJumpTarget = "m_PreviewJumpTarget";
    }
}
