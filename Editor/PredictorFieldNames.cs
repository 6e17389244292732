namespace Touchdown.Editor
{
    // Serialized field names of LandingPredictor that the inspector anchors help boxes to or edits directly. They must match the
    // m_ fields in Runtime/Unity/LandingPredictor.cs exactly (serialized names are permanent; a rename there needs one here).
    // An anchor that no longer matches does not lose its help box: the inspector draws unplaced boxes after the last field.
    internal static class PredictorFieldNames
    {
        public const string Script = "m_Script";
        public const string TimeStep = "m_TimeStep";
        public const string GroundLayers = "m_GroundLayers";
        public const string CapsuleDirection = "m_CapsuleDirection";
        public const string PreviewLaunchVelocity = "m_PreviewLaunchVelocity";
        public const string PreviewJumpTarget = "m_PreviewJumpTarget";
    }
}
