namespace UnityEditor
{
    // Scripting Reference: EditorPrefs (per-user, per-machine editor preferences).
    public sealed partial class EditorPrefs
    {
        // Twin: kept in memory for the process.
        static readonly System.Collections.Generic.Dictionary<string, object> s_Values = new System.Collections.Generic.Dictionary<string, object>();

        public static void SetInt(string key, int value) { s_Values[key] = value; }
        public static int GetInt(string key, int defaultValue) { return s_Values.TryGetValue(key, out object v) && v is int i ? i : defaultValue; }
        public static int GetInt(string key) { return GetInt(key, 0); }
        public static void SetFloat(string key, float value) { s_Values[key] = value; }
        public static float GetFloat(string key, float defaultValue) { return s_Values.TryGetValue(key, out object v) && v is float f ? f : defaultValue; }
        public static float GetFloat(string key) { return GetFloat(key, 0f); }
        public static void SetString(string key, string value) { s_Values[key] = value; }
        public static string GetString(string key, string defaultValue) { return s_Values.TryGetValue(key, out object v) && v is string t ? t : defaultValue; }
        public static string GetString(string key) { return GetString(key, ""); }
        public static void SetBool(string key, bool value) { s_Values[key] = value; }
        public static bool GetBool(string key, bool defaultValue) { return s_Values.TryGetValue(key, out object v) && v is bool b ? b : defaultValue; }
        public static bool GetBool(string key) { return GetBool(key, false); }
        public static bool HasKey(string key) { return s_Values.ContainsKey(key); }
        public static void DeleteKey(string key) { s_Values.Remove(key); }
    }
}
