namespace UnityEngine
{
    // Scripting Reference: Shader. Twin: finds Unity's built-in shader names (Sprites/Default, Hidden/Internal-Colored); null otherwise.
    public sealed partial class Shader : Object
    {
        public static Shader Find(string name) =>
            name == "Sprites/Default" || name == "Hidden/Internal-Colored" ? new Shader { name = name } : null;
    }
}
