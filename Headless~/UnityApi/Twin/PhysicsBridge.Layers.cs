using Touchdown.Box2D;
using UnityEngine;

namespace UnityTwin
{
    // The layer collision matrix on the fixtures (LayerMatrix has the rule).
    internal static partial class PhysicsBridge
    {
        /// <summary>Gives the fixtures of <paramref name="gameObject"/>'s colliders (every collider when null) their layer's filter.</summary>
        internal static void RefreshFilters(GameObject gameObject)
        {
            foreach (Collider2D c in s_Colliders)
            {
                if (gameObject != null && c.gameObject != gameObject)
                    continue;
                LayerMatrix.Filter(c.gameObject.layer, out ushort category, out ushort mask);
                foreach (B2Fixture f in c.m_Fixtures)
                    f.SetFilter(category, mask);
            }
        }
    }
}
