using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// The foot probes' caster: one exact ray per <see cref="SweepQuery"/> through a physics scene (<see cref="PhysicsScene2D.Raycast(Vector2, Vector2, float, ContactFilter2D, RaycastHit2D[])"/>
    /// into a caller-owned buffer), written against the package's public <see cref="ISegmentCaster"/> as any custom caster would be.
    /// The body's own colliders (its Rigidbody2D's and those under the character) are skipped, triggers are ignored, and a face
    /// the ray leaves (its normal along the motion) is not a hit; a ray that starts inside a collider reports
    /// <see cref="CastHit.StartedInside"/>. Allocates nothing, never throws.
    /// </summary>
    readonly struct FootProbeCaster : ISegmentCaster
    {
        readonly PhysicsScene2D m_Scene;
        readonly ContactFilter2D m_Filter;
        readonly Rigidbody2D m_Body;
        readonly Transform m_Character;
        readonly RaycastHit2D[] m_Hits;

        /// <summary>A caster over <paramref name="scene"/>'s colliders on <paramref name="layers"/>.</summary>
        /// <param name="scene">The physics scene to cast in.</param>
        /// <param name="layers">The ground layers.</param>
        /// <param name="body">The character's body, whose colliders are skipped (may be null).</param>
        /// <param name="character">The character's root: colliders under it are skipped.</param>
        /// <param name="hits">The result buffer (its length caps the hits looked at per ray).</param>
        public FootProbeCaster(PhysicsScene2D scene, LayerMask layers, Rigidbody2D body, Transform character, RaycastHit2D[] hits)
        {
            m_Scene = scene;
            m_Filter = new ContactFilter2D { useTriggers = false, useLayerMask = true, layerMask = layers };
            m_Body = body;
            m_Character = character;
            m_Hits = hits;
        }

        /// <summary>Always true: a foot probe is a point (a ray).</summary>
        public bool SupportsProbe => true;

        /// <summary>The nearest qualifying hit along the query's segment.</summary>
        /// <param name="query">The segment (its inflation is ignored: a ray has none).</param>
        /// <param name="hit">The hit; <c>default</c> when the method returns false.</param>
        /// <returns>True when a ground collider faces the ray or holds its start.</returns>
        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            hit = default;
            Vector2 start = query.Start.ToUnity(), delta = query.Translation.ToUnity();
            float length = delta.magnitude;
            if (!(length > 0f) || m_Hits == null)
                return false;
            int count = m_Scene.Raycast(start, delta / length, length, m_Filter, m_Hits);
            float best = float.PositiveInfinity;
            for (int i = 0; i < count; i++)
            {
                RaycastHit2D h = m_Hits[i];
                Collider2D collider = h.collider;
                if (collider == null || collider.isTrigger || IsOwn(collider) || !(h.fraction < best))
                    continue;
                bool inside = h.fraction <= 0f;
                if (!inside && Vector2.Dot(h.normal, delta) >= 0f)
                    continue; // leaving the surface, not landing on it
                best = h.fraction;
                NVector2 point = h.point.ToNumerics();
                hit = new CastHit(point, h.normal.ToNumerics(), point, h.fraction, i, inside); // id: the buffer index (feet need no surface)
            }
            return best <= 1f;
        }

        bool IsOwn(Collider2D collider) =>
            (m_Body != null && collider.attachedRigidbody == m_Body) || (m_Character != null && collider.transform.IsChildOf(m_Character));
    }
}
