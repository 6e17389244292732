using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Xml.Linq;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// The public surface of built assemblies, read by reflection: every exported type (nested ones included), public
    /// extension methods whose receiver is a UnityEngine type, and public or protected members that the assembly's XML
    /// documentation file does not describe.
    /// </summary>
    public static class PublicSurfaceRules
    {
        /// <summary>Every exported type of <paramref name="assemblies"/>, nested ones included, as "Assembly: Namespace.Type+Nested", sorted.</summary>
        public static List<string> ExportedTypes(IEnumerable<Assembly> assemblies)
        {
            var names = new List<string>();
            foreach (Assembly assembly in assemblies)
                foreach (Type type in assembly.GetExportedTypes())
                    names.Add(assembly.GetName().Name + ": " + type.FullName);
            names.Sort(StringComparer.Ordinal);
            return names;
        }

        /// <summary>
        /// Every public extension method (on an exported static class) whose first parameter is a type from a
        /// <c>UnityEngine</c> namespace, by reference or not, as "Type.Method(ReceiverType)".
        /// </summary>
        public static List<string> UnityExtensionMethods(IEnumerable<Assembly> assemblies)
        {
            var found = new List<string>();
            foreach (Assembly assembly in assemblies)
            {
                foreach (Type type in assembly.GetExportedTypes())
                {
                    foreach (MethodInfo method in type.GetMethods(BindingFlags.Public | BindingFlags.Static | BindingFlags.DeclaredOnly))
                    {
                        if (!method.IsDefined(typeof(ExtensionAttribute), false))
                            continue;
                        Type receiver = method.GetParameters()[0].ParameterType;
                        if (receiver.IsByRef)
                            receiver = receiver.GetElementType();
                        string ns = receiver.Namespace ?? "";
                        if (ns == "UnityEngine" || ns.StartsWith("UnityEngine.", StringComparison.Ordinal))
                            found.Add(type.FullName + "." + method.Name + "(" + receiver.FullName + ")");
                    }
                }
            }
            found.Sort(StringComparer.Ordinal);
            return found;
        }

        /// <summary>
        /// Exported types and their public or protected members with no entry in the XML documentation file beside the
        /// assembly (<c>Name.xml</c>), as the documentation id prefix looked for ("T:Touchdown.LandingSolver",
        /// "M:Touchdown.LandingSolver.Predict"). Members match by name, so each overload needs its own entry: a name with
        /// fewer entries than declared overloads is reported. Compiler-made members (accessors, enum's value__,
        /// parameterless constructors) and members of delegates are left out. A missing documentation file is one problem.
        /// </summary>
        /// <param name="assembly">The assembly whose exported surface is checked.</param>
        /// <param name="xml">Its documentation file; null for the one the compiler wrote beside it.</param>
        public static List<string> Undocumented(Assembly assembly, string xml = null)
        {
            var problems = new List<string>();
            xml = xml ?? Path.ChangeExtension(assembly.Location, ".xml");
            if (!File.Exists(xml))
            {
                problems.Add(assembly.GetName().Name + ": no XML documentation file at " + xml);
                return problems;
            }
            var ids = new List<string>(XDocument.Load(xml).Descendants("member").Select(m => (string)m.Attribute("name")));

            foreach (Type type in assembly.GetExportedTypes())
            {
                string typeId = DocName(type);
                if (!ids.Contains("T:" + typeId))
                    problems.Add("T:" + typeId);
                if (typeof(Delegate).IsAssignableFrom(type))
                    continue;

                const BindingFlags declared = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly;
                var counts = new Dictionary<string, int>(StringComparer.Ordinal);
                foreach (MemberInfo member in type.GetMembers(declared))
                {
                    string prefix = Prefix(member);
                    if (prefix == null)
                        continue;
                    string id = prefix + typeId + "." + DocMemberName(member);
                    counts[id] = counts.TryGetValue(id, out int n) ? n + 1 : 1;
                }
                foreach (KeyValuePair<string, int> entry in counts)
                {
                    string id = entry.Key;
                    int documented = ids.Count(d => d == id || d.StartsWith(id + "(", StringComparison.Ordinal) || d.StartsWith(id + "``", StringComparison.Ordinal));
                    if (documented < entry.Value)
                        problems.Add(id + (entry.Value > 1 ? " (" + documented + " of " + entry.Value + " overloads documented)" : ""));
                }
            }
            problems.Sort(StringComparer.Ordinal);
            return problems;
        }

        /// <summary>The documentation id kind of a member a user can reach ("M:", "P:", "F:", "E:"), or null to leave it out.</summary>
        static string Prefix(MemberInfo member)
        {
            switch (member)
            {
                case ConstructorInfo c:
                    return Visible(c) && c.GetParameters().Length > 0 && !c.IsStatic ? "M:" : null;
                case MethodInfo m:
                    return Visible(m) && !m.IsSpecialName || Visible(m) && m.Name.StartsWith("op_", StringComparison.Ordinal) ? "M:" : null;
                case PropertyInfo p:
                    return p.GetAccessors(true).Any(Visible) ? "P:" : null;
                case FieldInfo f:
                    return (f.IsPublic || f.IsFamily || f.IsFamilyOrAssembly) && !f.IsSpecialName ? "F:" : null;
                case EventInfo e:
                    return e.AddMethod != null && Visible(e.AddMethod) ? "E:" : null;
                default:
                    return null; // nested types are exported types of their own
            }
        }

        static bool Visible(MethodBase m) => m.IsPublic || m.IsFamily || m.IsFamilyOrAssembly;

        static string DocMemberName(MemberInfo member) => member is ConstructorInfo ? "#ctor" : member.Name;

        /// <summary>A type's name as documentation ids spell it: nested types joined by '.', generic arity kept ("`1").</summary>
        static string DocName(Type type) => type.FullName.Replace('+', '.');
    }
}
