using System;
using Touchdown.Box2D;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace UnityTwin
{
    /// <summary>
    /// Physics2D's queries over the Box2D world, allocation-free. Casts hit what the user sees: a circle's radius, a polygon or
    /// edge without Box2D's internal 0.01 skin (a box's edgeRadius counts). A shape cast finds, per fixture, the first translation
    /// fraction at which the cast shape touches it, by conservative advancement on b2Distance (exact for convex shapes under
    /// translation, to 1e-5 world units); rays use b2World::RayCast. One hit per collider (its nearest), sorted by distance.
    /// A query starting inside a collider reports it at distance 0 with the normal opposite to the direction when
    /// Physics2D.queriesStartInColliders is true (for shape casts see PhysicsSwitches.ShapeCastsHonourStartInColliders).
    /// </summary>
    internal static partial class PhysicsQueries
    {
        const int k_MaxCandidates = 1024;
        const float k_MaxDistance = 1e5f;   // world units; Unity's Mathf.Infinity is cut here
        const float k_Tolerance = 1e-5f;    // world units of separation at which a cast counts as touching
        const float k_Target = 0.5e-5f;     // the advancement aims this far short of touching, so rounding never crosses into overlap
        const int k_MaxIterations = 40;

        static readonly IntPtr[] s_Fixtures = new IntPtr[k_MaxCandidates];
        static readonly Native.RayHit[] s_RayHits = new Native.RayHit[256];
        static readonly RaycastHit2D[] s_Found = new RaycastHit2D[k_MaxCandidates];

        internal static int Raycast(Vector2 origin, Vector2 direction, float distance, ContactFilter2D filter, RaycastHit2D[] results)
        {
            if (results == null || results.Length == 0)
                return 0;
            BeforeQuery();
            PhysicsCallCounter.Casts++;
            Vector2 dir = direction.normalized;
            float length = Clamp(distance);
            int found = 0;
            if (Physics2D.queriesStartInColliders)
                found = StartInside(CastProxy.Circle(origin, 0f), dir, filter, found);
            if (dir.sqrMagnitude > 0f && length > 0f)
            {
                Vector2 end = origin + dir * length;
                int n = PhysicsBridge.World.RayCast(new NVector2(origin.x, origin.y), new NVector2(end.x, end.y), s_RayHits);
                n = Math.Min(n, s_RayHits.Length);
                for (int i = 0; i < n; i++)
                {
                    Native.RayHit r = s_RayHits[i];
                    Collider2D collider = PhysicsBridge.ColliderOf(r.Fixture);
                    var normal = new Vector2(r.Nx, r.Ny);
                    if (collider == null || !filter.Accepts(collider, normal))
                        continue;
                    var point = new Vector2(r.Px, r.Py);
                    found = Keep(found, collider, point, normal, r.Fraction * length, length, point);
                }
            }
            return Emit(found, results);
        }

        internal static int Cast(CastProxy shape, Vector2 direction, float distance, ContactFilter2D filter, RaycastHit2D[] results)
        {
            if (results == null || results.Length == 0)
                return 0;
            BeforeQuery();
            PhysicsCallCounter.Casts++;
            Vector2 dir = direction.normalized;
            float length = Clamp(distance);
            Vector2 translation = dir * length;
            Bounds(shape.Proxy, out NVector2 lower, out NVector2 upper);
            NVector2 t = new NVector2(translation.x, translation.y);
            NVector2 lo = NVector2.Min(lower, lower + t) - new NVector2(0.05f), hi = NVector2.Max(upper, upper + t) + new NVector2(0.05f);
            int candidates = Math.Min(PhysicsBridge.World.QueryAabb(lo, hi, s_Fixtures), k_MaxCandidates);
            bool startInside = Physics2D.queriesStartInColliders || !PhysicsSwitches.ShapeCastsHonourStartInColliders;
            int found = 0;
            for (int i = 0; i < candidates; i++)
            {
                IntPtr handle = s_Fixtures[i];
                Collider2D collider = PhysicsBridge.ColliderOf(handle);
                if (collider == null)
                    continue;
                var fixture = new B2Fixture(handle);
                Native.BodyState body = fixture.Body.State;
                Native.Transform xfB = B2Geometry.Transform(new NVector2(body.X, body.Y), body.Angle);
                int children = fixture.ChildCount;
                for (int child = 0; child < children; child++)
                {
                    Native.Proxy target = Visible(fixture.Proxy(child));
                    if (!Sweep(shape.Proxy, target, xfB, translation, out float lambda, out Vector2 point, out Vector2 normal))
                        continue;
                    if (lambda <= 0f)
                    {
                        if (!startInside)
                            continue;
                        normal = -dir;
                    }
                    if (!filter.Accepts(collider, normal))
                        continue;
                    found = Keep(found, collider, point, normal, lambda * length, length, shape.Centre + translation * lambda);
                }
            }
            return Emit(found, results);
        }

        /// <summary>The point on the collider's surface nearest to <paramref name="position"/>; the position itself when inside.</summary>
        internal static Vector2 ClosestPoint(Collider2D collider, Vector2 position)
        {
            BeforeQuery();
            CastProxy point = CastProxy.Circle(position, 0f);
            Native.Transform identity = B2Geometry.Transform(NVector2.Zero);
            float best = float.PositiveInfinity;
            Vector2 closest = position;
            foreach (B2Fixture fixture in collider.m_Fixtures)
            {
                Native.BodyState body = fixture.Body.State;
                Native.Transform xfB = B2Geometry.Transform(new NVector2(body.X, body.Y), body.Angle);
                for (int child = 0; child < fixture.ChildCount; child++)
                {
                    Native.DistanceOutput d = B2Geometry.Distance(point.Proxy, identity, Visible(fixture.Proxy(child)), xfB);
                    if (d.Distance <= 0f)
                        return position;
                    if (d.Distance < best)
                    {
                        best = d.Distance;
                        closest = new Vector2(d.Bx, d.By);
                    }
                }
            }
            return closest;
        }

        /// <summary>World AABB of the collider's fixtures (skins included), at the transform's depth.</summary>
        internal static UnityEngine.Bounds BoundsOf(Collider2D collider)
        {
            var lo = new NVector2(float.PositiveInfinity);
            var hi = new NVector2(float.NegativeInfinity);
            foreach (B2Fixture fixture in collider.m_Fixtures)
            {
                Native.BodyState body = fixture.Body.State;
                float c = (float)Math.Cos(body.Angle), s = (float)Math.Sin(body.Angle);
                for (int child = 0; child < fixture.ChildCount; child++)
                {
                    Native.Proxy p = fixture.Proxy(child);
                    Bounds(p, out NVector2 l, out NVector2 u, c, s, new NVector2(body.X, body.Y));
                    lo = NVector2.Min(lo, l);
                    hi = NVector2.Max(hi, u);
                }
            }
            float z = collider.transform.position.z;
            if (float.IsInfinity(lo.X))
                return new UnityEngine.Bounds(new Vector3(collider.transform.position.x, collider.transform.position.y, z), Vector3.zero);
            NVector2 centre = (lo + hi) * 0.5f, size = hi - lo;
            return new UnityEngine.Bounds(new Vector3(centre.X, centre.Y, z), new Vector3(size.X, size.Y, 0f));
        }

        static void BeforeQuery()
        {
            PhysicsCallCounter.Queries++;
            if (Physics2D.s_AutoSyncTransforms)
                PhysicsBridge.SyncTransforms();
        }

        static float Clamp(float distance) => float.IsNaN(distance) || distance < 0f ? 0f : Math.Min(distance, k_MaxDistance);

        // What a query hits: circles keep their radius, polygons and edges lose Box2D's internal skin (a box's edgeRadius remains).
        static Native.Proxy Visible(Native.Proxy p)
        {
            if (p.Count > 1)
                p.Radius = Math.Max(0f, p.Radius - B2ShapeDef.PolygonRadius);
            return p;
        }

        // Conservative advancement of A (world space, moving by translation) toward B (at xfB), both with their radii.
        static unsafe bool Sweep(in Native.Proxy a, in Native.Proxy b, in Native.Transform xfB, Vector2 translation,
            out float lambda, out Vector2 point, out Vector2 normal)
        {
            lambda = 0f;
            point = default;
            normal = default;
            Native.Proxy coreA = a, coreB = b;
            coreA.Radius = 0f;
            coreB.Radius = 0f;
            float radius = a.Radius + b.Radius;
            var t = new NVector2(translation.x, translation.y);
            for (int iteration = 0; iteration < k_MaxIterations; iteration++)
            {
                Native.Transform xfA = B2Geometry.Transform(t * lambda);
                Native.DistanceOutput d = B2Geometry.Distance(coreA, xfA, coreB, xfB);
                float gap = d.Distance - radius;
                if (d.Distance <= 0f)
                {
                    // Cores overlap: at the start a start-inside hit; later only through rounding (the advancement aims short),
                    // which is then the contact.
                    point = new Vector2(d.Bx, d.By);
                    normal = new Vector2(-translation.x, -translation.y).normalized;
                    return true;
                }
                var n = new NVector2(d.Bx - d.Ax, d.By - d.Ay) / d.Distance; // from A toward B
                if (gap <= k_Tolerance)
                {
                    NVector2 surface = new NVector2(d.Bx, d.By) - n * b.Radius;
                    point = new Vector2(surface.X, surface.Y);
                    normal = new Vector2(-n.X, -n.Y);
                    return true;
                }
                float approach = NVector2.Dot(t, n);
                if (!(approach > 0f))
                    return false;
                lambda += (gap - k_Target) / approach;
                if (lambda > 1f)
                    return false;
            }
            return false;
        }

        static int StartInside(CastProxy shape, Vector2 dir, ContactFilter2D filter, int found)
        {
            Bounds(shape.Proxy, out NVector2 lo, out NVector2 hi);
            int candidates = Math.Min(PhysicsBridge.World.QueryAabb(lo - new NVector2(1e-4f), hi + new NVector2(1e-4f), s_Fixtures), k_MaxCandidates);
            Native.Transform identity = B2Geometry.Transform(NVector2.Zero);
            for (int i = 0; i < candidates; i++)
            {
                Collider2D collider = PhysicsBridge.ColliderOf(s_Fixtures[i]);
                if (collider == null)
                    continue;
                var fixture = new B2Fixture(s_Fixtures[i]);
                Native.BodyState body = fixture.Body.State;
                Native.Transform xfB = B2Geometry.Transform(new NVector2(body.X, body.Y), body.Angle);
                for (int child = 0; child < fixture.ChildCount; child++)
                {
                    Native.DistanceOutput d = B2Geometry.Distance(shape.Proxy, identity, Visible(fixture.Proxy(child)), xfB);
                    if (d.Distance > 0f || !filter.Accepts(collider, -dir))
                        continue;
                    found = Keep(found, collider, shape.Centre, -dir, 0f, 0f, shape.Centre);
                }
            }
            return found;
        }

        // Records a hit, keeping only each collider's nearest.
        static int Keep(int found, Collider2D collider, Vector2 point, Vector2 normal, float distance, float length, Vector2 centroid)
        {
            for (int i = 0; i < found; i++)
            {
                if (s_Found[i].m_Collider != collider)
                    continue;
                if (distance < s_Found[i].distance)
                    s_Found[i] = Hit(collider, point, normal, distance, length, centroid);
                return found;
            }
            if (found >= s_Found.Length)
                return found;
            s_Found[found] = Hit(collider, point, normal, distance, length, centroid);
            return found + 1;
        }

        static RaycastHit2D Hit(Collider2D collider, Vector2 point, Vector2 normal, float distance, float length, Vector2 centroid) => new RaycastHit2D
        {
            m_Collider = collider,
            point = point,
            normal = normal,
            distance = distance,
            fraction = length > 0f ? distance / length : 0f,
            centroid = centroid,
        };

        // Sorts by distance (insertion sort: small counts, no allocation) and copies the nearest into results.
        static int Emit(int found, RaycastHit2D[] results)
        {
            for (int i = 1; i < found; i++)
            {
                RaycastHit2D h = s_Found[i];
                int j = i - 1;
                while (j >= 0 && s_Found[j].distance > h.distance)
                {
                    s_Found[j + 1] = s_Found[j];
                    j--;
                }
                s_Found[j + 1] = h;
            }
            int n = Math.Min(found, results.Length);
            Array.Copy(s_Found, results, n);
            for (int i = 0; i < found; i++)
                s_Found[i] = default;
            return n;
        }

        static void Bounds(in Native.Proxy p, out NVector2 lower, out NVector2 upper) => Bounds(p, out lower, out upper, 1f, 0f, NVector2.Zero);

        static unsafe void Bounds(Native.Proxy p, out NVector2 lower, out NVector2 upper, float c, float s, NVector2 origin)
        {
            lower = new NVector2(float.PositiveInfinity);
            upper = new NVector2(float.NegativeInfinity);
            for (int i = 0; i < p.Count; i++)
            {
                float x = p.V[2 * i], y = p.V[2 * i + 1];
                var w = origin + new NVector2(c * x - s * y, s * x + c * y);
                lower = NVector2.Min(lower, w);
                upper = NVector2.Max(upper, w);
            }
            lower -= new NVector2(p.Radius);
            upper += new NVector2(p.Radius);
        }
    }
}
