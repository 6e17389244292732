namespace Touchdown.Benchmarks
{
    /// <summary>A scene and the launches predicted in it.</summary>
    public sealed class Workload
    {
        /// <summary>Creates a workload.</summary>
        /// <param name="name">Shown in tables.</param>
        /// <param name="scene">The geometry (already sealed).</param>
        /// <param name="launches">The launches, all starting clear of the geometry.</param>
        /// <param name="probe">The body swept along the path (a point unless given).</param>
        public Workload(string name, Scene scene, LaunchState[] launches, ProbeShape probe = default)
        {
            Name = name;
            Scene = scene;
            Launches = launches;
            Probe = probe;
        }

        /// <summary>The body swept along the path.</summary>
        public ProbeShape Probe { get; }

        /// <summary>A caster sweeping <see cref="Probe"/> through the scene.</summary>
        public ReferenceCaster Caster => new ReferenceCaster(Scene.World, Probe);

        /// <summary>Shown in tables.</summary>
        public string Name { get; }

        /// <summary>The geometry.</summary>
        public Scene Scene { get; }

        /// <summary>The launches.</summary>
        public LaunchState[] Launches { get; }
    }
}
