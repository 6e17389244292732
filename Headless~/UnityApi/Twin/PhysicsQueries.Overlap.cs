using System;
using Touchdown.Box2D;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace UnityTwin
{
    internal static partial class PhysicsQueries
    {
        /// <summary>
        /// PhysicsScene2D.Overlap*: every collider the shape overlaps or touches (b2Distance of the visible shapes ≤ 1e-5), once
        /// each. Overlaps are not casts: Physics2D.queriesStartInColliders does not apply, and the filter's normal angle is not
        /// used (Scripting Reference, ContactFilter2D with overlap queries).
        /// </summary>
        internal static int Overlap(CastProxy shape, ContactFilter2D filter, Collider2D[] results)
        {
            if (results == null || results.Length == 0)
                return 0;
            BeforeQuery();
            filter.useNormalAngle = false;
            Bounds(shape.Proxy, out NVector2 lo, out NVector2 hi);
            NVector2 margin = new NVector2(1e-4f);
            int candidates = Math.Min(PhysicsBridge.World.QueryAabb(lo - margin, hi + margin, s_Fixtures), k_MaxCandidates);
            Native.Transform identity = B2Geometry.Transform(NVector2.Zero);
            int count = 0;
            for (int i = 0; i < candidates && count < results.Length; i++)
            {
                Collider2D collider = PhysicsBridge.ColliderOf(s_Fixtures[i]);
                if (collider == null || Array.IndexOf(results, collider, 0, count) >= 0 || !filter.Accepts(collider, Vector2.up))
                    continue;
                var fixture = new B2Fixture(s_Fixtures[i]);
                Native.BodyState body = fixture.Body.State;
                Native.Transform xfB = B2Geometry.Transform(new NVector2(body.X, body.Y), body.Angle);
                for (int child = 0; child < fixture.ChildCount; child++)
                {
                    Native.DistanceOutput d = B2Geometry.Distance(shape.Proxy, identity, Visible(fixture.Proxy(child)), xfB);
                    if (d.Distance > k_Tolerance)
                        continue;
                    results[count++] = collider;
                    break;
                }
            }
            return count;
        }
    }
}
