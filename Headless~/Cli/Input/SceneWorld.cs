using System;

namespace Touchdown.Cli
{
    /// <summary>
    /// Turns a scenario's terrain into reference-caster geometry; shape ids are 1-based terrain indices. The core judges the
    /// geometry (a polygon's convexity, for one): what it accepts is accepted, what it rejects is reported at the shape's path.
    /// </summary>
    internal static class SceneWorld
    {
        /// <summary>Builds the world; a polygon's <see cref="TerrainSpec.Points"/> become the core's counter-clockwise copy.</summary>
        public static ReferenceWorld Build(Scenario scenario)
        {
            var world = new ReferenceWorld();
            foreach (TerrainSpec shape in scenario.Terrain)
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
            return world;
        }
    }
}
