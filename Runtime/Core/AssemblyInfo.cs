using System.Runtime.CompilerServices;

// The package's own assemblies see the core's internals: the Unity layer and its Editor, the Unity test assemblies, and the
// headless tools and suites under Headless~ (never shipped). Users see only the public API.
[assembly: InternalsVisibleTo("Touchdown")]
[assembly: InternalsVisibleTo("Touchdown.Editor")]
[assembly: InternalsVisibleTo("Touchdown.Tests")]
[assembly: InternalsVisibleTo("Touchdown.Core.Tests")]
[assembly: InternalsVisibleTo("Touchdown.Core.Tests.EditMode")]
[assembly: InternalsVisibleTo("Touchdown.Benchmarks")]
[assembly: InternalsVisibleTo("Touchdown.Cli")]
[assembly: InternalsVisibleTo("Touchdown.Cli.Tests")]
[assembly: InternalsVisibleTo("Touchdown.Cli.Fuzz")]
[assembly: InternalsVisibleTo("Touchdown.Conformance.Tests")]
[assembly: InternalsVisibleTo("Touchdown.Core.Properties")]
[assembly: InternalsVisibleTo("Touchdown.Motion.Conformance.Tests")]
[assembly: InternalsVisibleTo("Touchdown.Planning.Box2D.Tests")]
[assembly: InternalsVisibleTo("Touchdown.PlayMode.Tests")]
[assembly: InternalsVisibleTo("Touchdown.PlayMode.Render")]
[assembly: InternalsVisibleTo("Touchdown.Package.Tests")]
