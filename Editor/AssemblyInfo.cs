using System.Runtime.CompilerServices;

// The Editor's display helpers (Editor/Display: label cache, colours, palette, setup checks) are engine-free and internal; their
// EditMode tests (Tests/Editor, assembly Touchdown.Editor.Tests) reach them. Headless, the same files are compiled into the
// core test projects (Headless~/Core.Tests, Headless~/UnityCheck/EditMode) directly.
[assembly: InternalsVisibleTo("Touchdown.Editor.Tests")]
