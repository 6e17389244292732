using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>
    /// The optional fields a shape object carries, checked against those its <c>type</c> takes: a field of another type
    /// (a <c>size</c> on a circle) is an unknown field, a missing one of this type a missing required field.
    /// </summary>
    internal sealed class FieldSet
    {
        readonly string m_Path;
        readonly string m_What;
        readonly List<string> m_Present = new List<string>();

        public FieldSet(string path, string what)
        {
            m_Path = path;
            m_What = what;
        }

        /// <summary>Notes whether the field <paramref name="name"/> was written.</summary>
        public FieldSet Add(string name, bool present)
        {
            if (present) m_Present.Add(name);
            return this;
        }

        /// <summary>Rejects every written field other than <c>type</c> and <paramref name="allowed"/>.</summary>
        public void Allow(params string[] allowed)
        {
            foreach (string name in m_Present)
            {
                if (System.Array.IndexOf(allowed, name) < 0)
                    throw new InputException(JsonPathText.Member(m_Path, name),
                        "unknown field for " + m_What + " (expected one of: type" + (allowed.Length > 0 ? ", " + string.Join(", ", allowed) : "") + ")");
            }
        }

        /// <summary>The value of the field <paramref name="name"/>, which this type needs, or "missing required field" at its path.</summary>
        public T Require<T>(T? value, string name) where T : struct
        {
            if (!value.HasValue) throw new InputException(JsonPathText.Member(m_Path, name), "missing required field");
            return value.Value;
        }

        /// <summary>As <see cref="Require{T}(T?, string)"/> for a reference-typed field.</summary>
        public T RequireObject<T>(T value, string name) where T : class
        {
            if (value == null) throw new InputException(JsonPathText.Member(m_Path, name), "missing required field");
            return value;
        }
    }
}
