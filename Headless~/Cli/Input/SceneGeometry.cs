using System;
using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>
    /// A scenario's terrain as the core's casters take it: the static shapes in one <see cref="ReferenceWorld"/>, each moving
    /// shape in a <see cref="TerrainMover"/> of its own, and per surface id the terrain index and the material.
    /// </summary>
    internal sealed class SceneGeometry
    {
        /// <summary>The shapes that do not move (ids 1 to their count, in file order).</summary>
        public ReferenceWorld Static;

        /// <summary>One mover per moving shape, in file order; its one shape reports the id after the static ones and the earlier movers'.</summary>
        public TerrainMover[] Movers;

        /// <summary>The <c>terrain</c> index of each surface id (index 0 unused).</summary>
        public int[] TerrainIndexById;

        /// <summary>The material of each surface id (index 0 unused), for <see cref="SurfaceMaterialTable"/>.</summary>
        public SurfaceMaterial[] MaterialById;

        /// <summary>The caster the commands use: the static world and the movers, each cast in its own frame.</summary>
        public MovingTerrainCaster<ReferenceCaster> Caster(ProbeShape probe) =>
            new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(Static, probe), probe, Movers);

        /// <summary>The <c>terrain</c> index of a reported surface id, or −1 for none.</summary>
        public int TerrainIndexOf(int surfaceId) => surfaceId > 0 && surfaceId < TerrainIndexById.Length ? TerrainIndexById[surfaceId] : -1;

        /// <summary>Builds the geometry; a polygon's <see cref="TerrainSpec.Points"/> become the core's counter-clockwise copy.</summary>
        public static SceneGeometry Build(Scenario scenario)
        {
            var world = new ReferenceWorld();
            var movers = new List<TerrainMover>();
            var moving = new List<int>();
            var staticIndex = new List<int>();
            for (int i = 0; i < scenario.Terrain.Count; i++)
            {
                TerrainSpec shape = scenario.Terrain[i];
                if (shape.Moves)
                {
                    moving.Add(i);
                    continue;
                }
                Add(world, shape);
                staticIndex.Add(i);
            }
            var ids = new List<int> { -1 };
            ids.AddRange(staticIndex);
            foreach (int i in moving)
            {
                TerrainSpec shape = scenario.Terrain[i];
                var own = new ReferenceWorld();
                Add(own, shape);
                movers.Add(new TerrainMover(own, shape.Velocity, shape.AngularVelocity, shape.Pivot, ids.Count - 1));
                ids.Add(i);
            }
            var materials = new SurfaceMaterial[ids.Count];
            for (int id = 1; id < ids.Count; id++) materials[id] = scenario.Terrain[ids[id]].Material;
            return new SceneGeometry { Static = world, Movers = movers.ToArray(), TerrainIndexById = ids.ToArray(), MaterialById = materials };
        }

        static void Add(ReferenceWorld world, TerrainSpec shape)
        {
            try
            {
                switch (shape.Kind)
                {
                    case TerrainKind.EdgeChain: world.AddEdgeChain(shape.Points, shape.TwoSided); break;
                    case TerrainKind.Box: world.AddBox(shape.Center, shape.Size, shape.Angle); break;
                    case TerrainKind.Circle: world.AddCircle(shape.Center, shape.Radius); break;
                    default: shape.Points = world.GetShapePoints(world.AddPolygon(shape.Points)).ToArray(); break;
                }
            }
            catch (ArgumentException e)
            {
                string at = shape.Kind == TerrainKind.EdgeChain || shape.Kind == TerrainKind.Polygon ? JsonPathText.Member(shape.Path, "points") : shape.Path;
                throw new InputException(at, CoreMessage.Of(e));
            }
        }
    }
}
