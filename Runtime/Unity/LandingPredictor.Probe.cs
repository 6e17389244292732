using System;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown
{
    // Building the probe, the physics scene and the arc for one prediction.
    public sealed partial class LandingPredictor
    {
        // The body's physics scene, so bodies in local physics scenes query their own world. Scene.GetPhysicsScene2D never returns
        // an invalid scene: it throws (ArgumentException for an invalid Unity scene, Exception when the scene's physics scene is
        // gone), so both cases fall back to the default physics scene here instead of escaping a per-frame call.
        PhysicsScene2D PhysicsScene()
        {
            var scene = gameObject.scene;
            if (!scene.IsValid())
                return Physics2D.defaultPhysicsScene;
            try
            {
                return scene.GetPhysicsScene2D();
            }
            catch (Exception)
            {
                return Physics2D.defaultPhysicsScene;
            }
        }

        // Opens the surface log of one prediction: the body's physics scene, layers, trigger and one-way rules, own colliders.
        void BeginCasts() =>
            m_Context.Begin(PhysicsScene(), m_Settings.GroundLayers, m_Settings.IncludeTriggers, m_Settings.OneWayPlatforms, Body, transform, gameObject.layer);

        // The serialized primitive, its offset turned with the body and measured from the centre of mass; round shapes without
        // the skin that Settings adds to the contact skin instead (ProbeShape2D.WithoutSkin).
        ProbeShape2D PrimitiveShape(Vector2 centerOfMassOffset, float rotation)
        {
            double radians = rotation * (Math.PI / 180.0);
            double cos = Math.Cos(radians), sin = Math.Sin(radians);
            Vector2 turned = new Vector2((float)(m_Settings.ProbeOffset.x * cos - m_Settings.ProbeOffset.y * sin), (float)(m_Settings.ProbeOffset.x * sin + m_Settings.ProbeOffset.y * cos));
            Vector2 offset = turned - centerOfMassOffset;
            float skin = Physics2D.defaultContactOffset;
            switch (m_Settings.CastShape)
            {
                case CastShape.Ray: return ProbeShape2D.Ray(offset);
                case CastShape.Circle: return ProbeShape2D.Circle(offset, m_Settings.ProbeRadius).WithoutSkin(skin);
                case CastShape.Capsule: return ProbeShape2D.Capsule(offset, m_Settings.ProbeSize, m_Settings.CapsuleDirection, rotation).WithoutSkin(skin);
                case CastShape.Box: return ProbeShape2D.Box(offset, m_Settings.ProbeSize, rotation);
                default: return ProbeShape2D.Circle(offset, 0f); // an undefined value: invalid on purpose, so the probe is unsupported
            }
        }

        // The enabled, non-trigger colliders of the body (or of this GameObject without one) as primitives offset from the
        // current centre of mass. 0, which makes the probe unsupported, when there are none, too many, or any unsupported type.
        int GatherShapes(Vector2 currentCentre)
        {
            Rigidbody2D body = Body;
            int total;
            if (body != null)
            {
                if (body.attachedColliderCount > MaxAttachedColliders)
                    return 0;
                total = body.GetAttachedColliders(m_Colliders);
            }
            else
            {
                GetComponents(m_OwnColliders);
                total = m_OwnColliders.Count;
                if (total > MaxAttachedColliders)
                    return 0;
                for (int i = 0; i < total; i++)
                    m_Colliders[i] = m_OwnColliders[i];
            }
            float skin = Physics2D.defaultContactOffset;
            int count = 0;
            for (int i = 0; i < total && i < MaxAttachedColliders; i++)
            {
                Collider2D collider = m_Colliders[i];
                if (collider == null || !collider.enabled || collider.isTrigger)
                    continue;
                if (!ProbeShape2D.TryFromCollider(collider, currentCentre, out ProbeShape2D shape))
                    return 0;
                m_Shapes[count++] = shape.WithoutSkin(skin);
            }
            return count;
        }

        Span<NVector2> PathBuffer(Vector3[] arc)
        {
            if (arc == null || arc.Length == 0)
                return Span<NVector2>.Empty;
            if (m_Path.Length < arc.Length)
                m_Path = new NVector2[arc.Length]; // only when a caller passes a larger buffer than ever before
            return new Span<NVector2>(m_Path, 0, arc.Length);
        }

        // The core's path follows the centre of mass; the arc follows the body's position, at this transform's depth.
        int CopyArc(Span<NVector2> path, int count, Vector3[] arc, Vector2 centerOfMassOffset)
        {
            if (arc == null)
                return 0;
            int written = Math.Min(Math.Max(count, 0), Math.Min(path.Length, arc.Length));
            float z = transform.position.z;
            for (int i = 0; i < written; i++)
                arc[i] = new Vector3(path[i].X - centerOfMassOffset.x, path[i].Y - centerOfMassOffset.y, z);
            return written;
        }
    }
}
