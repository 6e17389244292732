using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Xml.Linq;
using NUnit.Framework;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// The package's runtime assemblies as built: Touchdown.Core (Headless~/Core) and the Unity layer Touchdown as the
    /// compile check builds it for Unity 2022.3 (Headless~/UnityCheck/2022.3/Touchdown). At most 32 public types in
    /// total, no public extension methods on UnityEngine types, and XML docs on every public type and member.
    /// </summary>
    public class PublicSurfaceTests
    {
        /// <summary>Most public types the runtime assemblies may export together, nested types included.</summary>
        const int k_MaxPublicTypes = 32;

        static readonly string[] s_RuntimeAssemblies = { "Touchdown.Core", "Touchdown" };

        static IEnumerable<Assembly> Runtime() => s_RuntimeAssemblies.Select(name => Assembly.Load(new AssemblyName(name)));

        [Test]
        public void RuntimeAssemblies_ExportAtMost32PublicTypes()
        {
            List<string> types = PublicSurfaceRules.ExportedTypes(Runtime());
            TestContext.Progress.WriteLine("Public types in the runtime assemblies: " + types.Count);
            Assert.That(types.Count, Is.LessThanOrEqualTo(k_MaxPublicTypes),
                types.Count + " public types (at most " + k_MaxPublicTypes + "):\n  " + string.Join("\n  ", types));
        }

        [Test]
        public void RuntimeAssemblies_NoPublicExtensionMethodsOnUnityTypes()
        {
            List<string> extensions = PublicSurfaceRules.UnityExtensionMethods(Runtime());
            Assert.That(extensions, Is.Empty, "public extensions appear on every Unity value in a file with `using Touchdown;`:\n  " + string.Join("\n  ", extensions));
        }

        [TestCase("Touchdown.Core")]
        [TestCase("Touchdown")]
        public void RuntimeAssembly_EveryPublicTypeAndMemberHasXmlDocs(string name)
        {
            List<string> missing = PublicSurfaceRules.Undocumented(Assembly.Load(new AssemblyName(name)));
            Assert.That(missing, Is.Empty, name + ": undocumented:\n  " + string.Join("\n  ", missing));
        }

        [Test]
        public void ExportedTypes_CountNestedTypes()
        {
            // Guards the count: a public nested type is public surface too.
            List<string> types = PublicSurfaceRules.ExportedTypes(new[] { typeof(SurfaceFixtures.Outer).Assembly });
            Assert.That(types, Does.Contain("Touchdown.Package.Tests: " + typeof(SurfaceFixtures.Outer.Nested).FullName));
        }

        [Test]
        public void UnityExtensionMethods_FindsExtensionsOnUnityTypesOnly()
        {
            List<string> found = PublicSurfaceRules.UnityExtensionMethods(new[] { typeof(SurfaceFixtures.VectorExtensions).Assembly });
            string type = typeof(SurfaceFixtures.VectorExtensions).FullName;
            Assert.That(found, Is.EquivalentTo(new[]
            {
                type + ".Flip(UnityEngine.Vector2)",
                type + ".Stop(UnityEngine.Rigidbody2D)",
                type + ".Nudge(UnityEngine.Vector2)",
            }), "by value, by reference, never the extension on a System type");
        }

        [Test]
        public void Undocumented_ReportsATypeAndAnOverloadMissingFromTheDocFile()
        {
            Assembly core = Assembly.Load(new AssemblyName("Touchdown.Core"));
            XDocument doc = XDocument.Load(Path.ChangeExtension(core.Location, ".xml"));
            doc.Descendants("member").First(m => (string)m.Attribute("name") == "T:Touchdown.LandingSolver").Remove();
            doc.Descendants("member").First(m => ((string)m.Attribute("name")).StartsWith("M:Touchdown.LandingSolver.Predict``", StringComparison.Ordinal)).Remove();
            string xml = Path.Combine(Path.GetTempPath(), "touchdown-surface-" + Guid.NewGuid().ToString("N") + ".xml");
            doc.Save(xml);
            try
            {
                List<string> missing = PublicSurfaceRules.Undocumented(core, xml);
                Assert.That(missing, Does.Contain("T:Touchdown.LandingSolver"));
                Assert.That(missing.Any(m => m.StartsWith("M:Touchdown.LandingSolver.Predict (", StringComparison.Ordinal)), Is.True, string.Join("\n", missing));
            }
            finally
            {
                File.Delete(xml);
            }
        }
    }
}
