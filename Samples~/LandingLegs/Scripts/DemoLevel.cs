using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Draws the authored level: below every EdgeCollider2D ground profile a filled mesh and along it an outline, and for every
    /// BoxCollider2D a filled box with an outline, each in its collider's local space. The geometry itself is the scene's (the
    /// Level object in LandingLegs.unity: a flat start, a 21.8° slope up, two steps down, a 2.2 × 1.3 m pit, a slope down and a
    /// bump, walled at both ends, and three stairs); nothing here decides where anything is.
    /// </summary>
    static class DemoLevel
    {
        const float k_FillBottom = -4f; // world units below the level's origin where the ground fill ends

        /// <summary>Adds the drawing objects under each collider below <paramref name="level"/>.</summary>
        public static void Decorate(Transform level, Material material)
        {
            foreach (EdgeCollider2D edge in level.GetComponentsInChildren<EdgeCollider2D>())
            {
                Vector2[] profile = edge.points;
                Transform ground = edge.transform;
                DemoArt.MeshObject("Ground Fill", ground, Vector2.zero, DemoArt.Ground(profile, k_FillBottom, DemoArt.Earth, DemoArt.EarthDeep), material, 0);
                LineRenderer outline = DemoArt.Line("Ground Outline", ground, material, DemoArt.Outline, 0.05f, 1);
                outline.useWorldSpace = false;
                outline.positionCount = profile.Length;
                for (int i = 0; i < profile.Length; i++)
                    outline.SetPosition(i, profile[i]);
            }
            foreach (BoxCollider2D box in level.GetComponentsInChildren<BoxCollider2D>())
            {
                Vector2 size = box.size, centre = box.offset;
                DemoArt.MeshObject("Fill", box.transform, centre, DemoArt.Box(size, DemoArt.Earth), material, 0);
                LineRenderer line = DemoArt.Line("Outline", box.transform, material, DemoArt.Outline, 0.04f, 1);
                line.useWorldSpace = false;
                line.loop = true;
                line.positionCount = 4;
                line.SetPosition(0, centre + new Vector2(-size.x / 2f, size.y / 2f));
                line.SetPosition(1, centre + new Vector2(size.x / 2f, size.y / 2f));
                line.SetPosition(2, centre + new Vector2(size.x / 2f, -size.y / 2f));
                line.SetPosition(3, centre + new Vector2(-size.x / 2f, -size.y / 2f));
            }
        }
    }
}
