namespace Touchdown.Cli
{
    /// <summary>One element of a file's <c>scenarios</c> array: either a valid scene with its built world, or the reason it was rejected.</summary>
    internal sealed class ScenarioEntry
    {
        public int Index;

        /// <summary>The scenario's name, or null when it has none that could be read.</summary>
        public string Name;

        /// <summary>The validated scene; null when rejected.</summary>
        public Scenario Scenario;

        /// <summary>The terrain as reference-caster geometry; null when rejected.</summary>
        public SceneGeometry World;

        /// <summary>The one-line message (JSON path first) when rejected; null when valid.</summary>
        public string Error;

        public bool IsValid => Error == null;
    }
}
