using System.Runtime.CompilerServices;

// The Unity layer's helpers (casters, probe shapes, the version shim, vector conversions, documentation links) are internal;
// these assemblies reach them without making them public:
//   Touchdown.Editor                   the gizmo and the inspector (Editor/)
//   Touchdown.Tests                    the PlayMode tests (Tests/Runtime), in Unity and in Headless~/UnityCheck
//   Touchdown.PlayMode.Tests[.2022.3]  the same tests and the end-to-end tests on the behavioural twin (Headless~/PlayMode.Tests)
//   Touchdown.PlayMode.Render          the tool that draws the documentation's pictures from the twin (Headless~/PlayMode.Render)
[assembly: InternalsVisibleTo("Touchdown.Editor")]
[assembly: InternalsVisibleTo("Touchdown.Tests")]
[assembly: InternalsVisibleTo("Touchdown.PlayMode.Tests")]
[assembly: InternalsVisibleTo("Touchdown.PlayMode.Tests.2022.3")]
[assembly: InternalsVisibleTo("Touchdown.PlayMode.Render")]
