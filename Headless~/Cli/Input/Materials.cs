namespace Touchdown.Cli
{
    /// <summary>Reads the <c>friction</c> and <c>restitution</c> of a body or terrain element into a core <see cref="SurfaceMaterial"/>.</summary>
    internal static class Materials
    {
        /// <summary>Largest coefficient accepted (Unity's PhysicsMaterial2D takes any non-negative value; beyond this is a typo).</summary>
        const float k_Max = 1e6f;

        /// <summary>The material; an absent coefficient keeps Unity's default (friction 0.4, bounciness 0).</summary>
        public static SurfaceMaterial Of(float? friction, float? restitution, string path)
        {
            SurfaceMaterial m = SurfaceMaterial.Default;
            if (friction.HasValue) m.Friction = Range.Check(friction.Value, JsonPathText.Member(path, "friction"), 0f, k_Max, "a friction coefficient");
            if (restitution.HasValue) m.Bounciness = Range.Check(restitution.Value, JsonPathText.Member(path, "restitution"), 0f, k_Max, "a restitution");
            return m;
        }
    }
}
