using System;
using System.Collections.Generic;
using Touchdown.Box2D;
using UnityEngine;

namespace UnityTwin
{
    // Contacts: the one-way rule in PreSolve, the touching pairs, and the messages sent after each step.
    internal static partial class PhysicsBridge
    {
        static readonly HashSet<(IntPtr, IntPtr)> s_Touching = new HashSet<(IntPtr, IntPtr)>();
        static readonly HashSet<(long, long)> s_DisabledPairs = new HashSet<(long, long)>();
        static readonly Dictionary<(long, long), int> s_PairCount = new Dictionary<(long, long), int>();
        static readonly List<(long, long)> s_Pairs = new List<(long, long)>();
        static readonly List<Native.ContactEvent> s_Begun = new List<Native.ContactEvent>();
        static readonly List<Native.ContactEvent> s_Ended = new List<Native.ContactEvent>();
        static readonly List<MonoBehaviour> s_Receivers = new List<MonoBehaviour>();
        static Native.ContactEvent[] s_ContactBuffer = new Native.ContactEvent[32];

        static (IntPtr, IntPtr) Key(IntPtr a, IntPtr b) => a.ToInt64() < b.ToInt64() ? (a, b) : (b, a);

        static (long, long) Key(long a, long b) => a < b ? (a, b) : (b, a);

        // A destroyed fixture's contacts end without EndContact events reaching the twin: forget them (no Exit is sent).
        static void ForgetFixture(IntPtr fixture, long colliderId)
        {
            s_Touching.RemoveWhere(p => p.Item1 == fixture || p.Item2 == fixture);
            var stale = new List<(long, long)>();
            foreach (var pair in s_PairCount.Keys)
            {
                if (pair.Item1 == colliderId || pair.Item2 == colliderId)
                    stale.Add(pair);
            }
            foreach (var pair in stale)
            {
                s_PairCount.Remove(pair);
                s_DisabledPairs.Remove(pair);
            }
        }

        // Box2D calls this for every touching, non-sensor contact before solving it (from native code, during Step).
        static int PreSolve(long userA, long userB, float normalX, float normalY, int pointCount)
        {
            if (!s_ById.TryGetValue(userA, out Collider2D a) || !s_ById.TryGetValue(userB, out Collider2D b))
                return 1;
            if (s_DisabledPairs.Contains(Key(userA, userB)))
                return 0;
            var normal = new Vector2(normalX, normalY); // from A to B
            if (PassesThrough(a, b, normal) || PassesThrough(b, a, -normal))
            {
                s_DisabledPairs.Add(Key(userA, userB));
                return 0;
            }
            return 1;
        }

        // True when platform is a one-way effector platform for other and the contact normal (platform → other) is outside its arc.
        static bool PassesThrough(Collider2D platform, Collider2D other, Vector2 normal)
        {
            if (!platform.usedByEffector)
                return false;
            PlatformEffector2D effector = platform.gameObject.GetComponent<PlatformEffector2D>();
            if (effector == null || !effector.isActiveAndEnabled || !effector.useOneWay)
                return false;
            if (effector.useColliderMask && (effector.colliderMask & (1 << other.gameObject.layer)) == 0)
                return false;
            double halfArc = 0.5 * effector.ClampedArc * (Math.PI / 180.0);
            Vector2 solid = effector.SolidDirection;
            return Vector2.Dot(normal.normalized, solid) < Math.Cos(halfArc) - 1e-5;
        }

        internal static bool IsTouching(Collider2D a, Collider2D b)
        {
            if (a == null || b == null)
                return false;
            foreach (B2Fixture fa in a.m_Fixtures)
            {
                foreach (B2Fixture fb in b.m_Fixtures)
                {
                    if (fa.IsTouching(fb) && !s_DisabledPairs.Contains(Key(a.m_InstanceId, b.m_InstanceId)))
                        return true;
                }
            }
            return false;
        }

        /// <summary>The collider's enabled touching contacts now, one ContactPoint2D per manifold point.</summary>
        internal static unsafe int GetContacts(Collider2D collider, ContactPoint2D[] contacts)
        {
            if (contacts == null)
                return 0;
            int written = 0;
            foreach (B2Fixture fixture in collider.m_Fixtures)
            {
                int n;
                fixed (Native.ContactEvent* p = s_ContactBuffer)
                    n = Native.td_fixture_contacts(fixture.Handle, p, s_ContactBuffer.Length);
                if (n > s_ContactBuffer.Length)
                {
                    s_ContactBuffer = new Native.ContactEvent[n * 2];
                    fixed (Native.ContactEvent* p = s_ContactBuffer)
                        n = Native.td_fixture_contacts(fixture.Handle, p, s_ContactBuffer.Length);
                }
                for (int i = 0; i < n; i++)
                {
                    Native.ContactEvent e = s_ContactBuffer[i];
                    if (e.Begin == 0 || e.PointCount == 0)
                        continue;
                    if (IsSensorPair(e))
                        continue;
                    written = AddPoints(e, collider, contacts, written);
                }
            }
            return written;
        }

        static bool IsSensorPair(in Native.ContactEvent e)
        {
            Collider2D a = ColliderOf(e.FixtureA), b = ColliderOf(e.FixtureB);
            return a == null || b == null || a.isTrigger || b.isTrigger;
        }

        // Adds the event's manifold points as seen by `self` (normal from the other collider toward self).
        static int AddPoints(in Native.ContactEvent e, Collider2D self, ContactPoint2D[] into, int written)
        {
            Collider2D a = ColliderOf(e.FixtureA), b = ColliderOf(e.FixtureB);
            bool selfIsA = a == self;
            Collider2D other = selfIsA ? b : a;
            var normal = new Vector2(e.NormalX, e.NormalY);
            if (selfIsA)
                normal = -normal;
            for (int k = 0; k < e.PointCount && written < into.Length; k++)
            {
                into[written++] = new ContactPoint2D
                {
                    m_Point = k == 0 ? new Vector2(e.P0x, e.P0y) : new Vector2(e.P1x, e.P1y),
                    m_Normal = normal,
                    m_Collider = other,
                    m_OtherCollider = self,
                    m_Separation = k == 0 ? e.Sep0 : e.Sep1,
                };
            }
            return written;
        }

        // After a step, per collider pair (a capsule is several fixtures, Unity's colliders one each): Enter when the first of
        // their fixture contacts began, Stay while any touches, Exit when the last ended. Every callback after the step, as Unity.
        // Sensors send the Trigger messages instead. A pair a one-way platform let through stays silent until it separates.
        static void DispatchContacts(B2World world)
        {
            s_Begun.Clear();
            s_Ended.Clear();
            foreach (Native.ContactEvent e in world.Events)
            {
                var key = Key(e.FixtureA, e.FixtureB);
                var pair = Key(e.UserA, e.UserB);
                if (e.Begin != 0)
                {
                    if (!s_Touching.Add(key))
                        continue;
                    s_PairCount.TryGetValue(pair, out int count);
                    s_PairCount[pair] = count + 1;
                    if (count == 0)
                        s_Begun.Add(e);
                }
                else if (s_Touching.Remove(key) && s_PairCount.TryGetValue(pair, out int count))
                {
                    if (count > 1)
                    {
                        s_PairCount[pair] = count - 1;
                        continue;
                    }
                    s_PairCount.Remove(pair);
                    s_Ended.Add(e);
                }
            }
            foreach (Native.ContactEvent e in s_Begun)
                Send(e.UserA, e.UserB, e, true, "OnCollisionEnter2D", "OnTriggerEnter2D");
            s_Pairs.Clear();
            s_Pairs.AddRange(s_PairCount.Keys);
            foreach (var pair in s_Pairs)
            {
                if (!Began(pair))
                    Send(pair.Item1, pair.Item2, default, false, "OnCollisionStay2D", "OnTriggerStay2D");
            }
            foreach (Native.ContactEvent e in s_Ended)
            {
                Send(e.UserA, e.UserB, default, false, "OnCollisionExit2D", "OnTriggerExit2D");
                s_DisabledPairs.Remove(Key(e.UserA, e.UserB));
            }
        }

        static bool Began((long, long) pair)
        {
            foreach (Native.ContactEvent e in s_Begun)
            {
                if (Key(e.UserA, e.UserB) == pair)
                    return true;
            }
            return false;
        }

        static void Send(long idA, long idB, in Native.ContactEvent e, bool withPoints, string collisionMessage, string triggerMessage)
        {
            if (!s_ById.TryGetValue(idA, out Collider2D a) || !s_ById.TryGetValue(idB, out Collider2D b))
                return;
            bool trigger = a.isTrigger || b.isTrigger;
            if (!trigger && s_DisabledPairs.Contains(Key(idA, idB)))
                return; // a one-way platform let this pair through: no collision
            SendTo(a, b, e, trigger, withPoints, collisionMessage, triggerMessage);
            SendTo(b, a, e, trigger, withPoints, collisionMessage, triggerMessage);
        }

        static void SendTo(Collider2D self, Collider2D other, in Native.ContactEvent e, bool trigger, bool withPoints, string collisionMessage, string triggerMessage)
        {
            object argument;
            if (trigger)
                argument = other;
            else
            {
                ContactPoint2D[] points;
                if (withPoints)
                {
                    points = new ContactPoint2D[e.PointCount];
                    AddPoints(e, self, points, 0);
                }
                else
                    points = CurrentPoints(self, other);
                Rigidbody2D sb = self.attachedRigidbody, ob = other.attachedRigidbody;
                Vector2 vs = sb != null ? sb.LinearVelocity : Vector2.zero, vo = ob != null ? ob.LinearVelocity : Vector2.zero;
                argument = new Collision2D { m_Collider = other, m_OtherCollider = self, m_Contacts = points, m_RelativeVelocity = vo - vs };
            }
            string message = trigger ? triggerMessage : collisionMessage;
            s_Receivers.Clear();
            self.gameObject.CollectComponents(s_Receivers);
            Rigidbody2D body = self.attachedRigidbody;
            if (body != null && body.gameObject != self.gameObject)
                body.gameObject.CollectComponents(s_Receivers);
            foreach (MonoBehaviour receiver in s_Receivers.ToArray())
            {
                if (receiver.isActiveAndEnabled)
                    Messages.Send(receiver, message, argument);
            }
        }

        static ContactPoint2D[] CurrentPoints(Collider2D self, Collider2D other)
        {
            var all = new ContactPoint2D[16];
            int n = GetContacts(self, all);
            var mine = new List<ContactPoint2D>();
            for (int i = 0; i < n; i++)
            {
                if (all[i].m_Collider == other)
                    mine.Add(all[i]);
            }
            return mine.ToArray();
        }
    }
}
