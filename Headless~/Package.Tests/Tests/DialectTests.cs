using NUnit.Framework;

namespace Touchdown.PackageTests
{
    /// <summary>The code Unity compiles keeps one dialect (<see cref="DialectRules"/>), and the check sees a breach.</summary>
    public class DialectTests
    {
        [Test]
        public void Check_ThisPackage_OneDialect()
        {
            Assert.That(DialectRules.Check(PackageRoot.Find()), Is.Empty);
        }

        [Test]
        public void Check_ExplicitPrivateAndMathF_AreReportedButAccessorsCommentsAndOtherFoldersAreNot()
        {
            using (var t = new FixtureTree())
            {
                t.Write("Runtime/A.cs", "class A\n{\n    private int m_X;\n    public int Y { get; private set; }\n    // private in a comment\n    float F() => MathF.Sqrt(2f);\n}\n");
                t.Write("Editor/B.cs", "class B\n{\n    string s = \"private\";\n    float G() => MathF.Abs(-1f);\n}\n");
                t.Write("Headless~/C.cs", "class C { private int m_Z; }\n");

                Assert.That(DialectRules.Check(t.Root), Is.EqualTo(new[]
                {
                    "Runtime/A.cs:3: explicit `private` (members are private by default here)",
                    "Runtime/A.cs:6: `MathF` (the runtime uses System.Math)",
                }));
            }
        }
    }
}
