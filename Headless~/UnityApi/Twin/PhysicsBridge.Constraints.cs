using System.Collections.Generic;
using Touchdown.Box2D;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace UnityTwin
{
    // Rigidbody2D.constraints' position freezes (Box2D 2.4.1 has none) and Rigidbody2D.IsTouching.
    internal static partial class PhysicsBridge
    {
        static readonly List<(Rigidbody2D Body, NVector2 Center)> s_Frozen = new List<(Rigidbody2D, NVector2)>();

        // Before a step: remember each frozen body's centre of mass and zero the frozen components of its velocity.
        static void FreezeBeforeStep()
        {
            s_Frozen.Clear();
            foreach (Rigidbody2D body in s_Bodies)
            {
                if (body.FrozenPosition == RigidbodyConstraints2D.None || body.bodyType != RigidbodyType2D.Dynamic)
                    continue;
                Native.BodyState s = body.m_Body.State;
                s_Frozen.Add((body, new NVector2(s.Cx, s.Cy)));
                body.m_Body.SetVelocity(Frozen(body, new NVector2(s.Vx, s.Vy), NVector2.Zero), s.W);
            }
        }

        // After a step: move each frozen body back along its frozen axes to its centre of mass before the step; zero those velocities.
        static void FreezeAfterStep()
        {
            foreach ((Rigidbody2D body, NVector2 before) in s_Frozen)
            {
                Native.BodyState s = body.m_Body.State;
                var center = new NVector2(s.Cx, s.Cy);
                NVector2 shift = Frozen(body, center, before) - center;
                if (shift != NVector2.Zero)
                    body.m_Body.SetTransform(new NVector2(s.X + shift.X, s.Y + shift.Y), s.Angle);
                body.m_Body.SetVelocity(Frozen(body, new NVector2(s.Vx, s.Vy), NVector2.Zero), s.W);
            }
            s_Frozen.Clear();
        }

        // `free` with its frozen components replaced by those of `frozen`.
        static NVector2 Frozen(Rigidbody2D body, NVector2 free, NVector2 frozen)
        {
            RigidbodyConstraints2D c = body.FrozenPosition;
            return new NVector2((c & RigidbodyConstraints2D.FreezePositionX) != 0 ? frozen.X : free.X,
                (c & RigidbodyConstraints2D.FreezePositionY) != 0 ? frozen.Y : free.Y);
        }

        internal static bool IsTouching(Rigidbody2D body, Collider2D collider)
        {
            if (body == null || collider == null)
                return false;
            foreach (Collider2D own in s_Colliders)
            {
                if (own.m_Attached == body && own != collider && IsTouching(own, collider))
                    return true;
            }
            return false;
        }
    }
}
