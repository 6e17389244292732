using System;
using System.Numerics;

namespace Touchdown.Box2D
{
    /// <summary>Box2D's narrow-phase queries on convex proxies: <c>b2ShapeCast</c>, <c>b2Distance</c>, <c>b2TimeOfImpact</c>.</summary>
    public static class B2Geometry
    {
        /// <summary><c>b2TOIOutput::State</c>.</summary>
        public enum ToiState
        {
            /// <summary>Not computed.</summary>
            Unknown = 0,
            /// <summary>The root finder did not converge.</summary>
            Failed = 1,
            /// <summary>Overlapping at the start.</summary>
            Overlapped = 2,
            /// <summary>Touching at <c>t</c>.</summary>
            Touching = 3,
            /// <summary>Separated over the whole interval.</summary>
            Separated = 4,
        }

        /// <summary>A proxy of up to 8 points and a radius (a point with a radius is a circle, two points a capsule).</summary>
        public static unsafe Native.Proxy MakeProxy(ReadOnlySpan<Vector2> points, float radius)
        {
            if (points.Length < 1 || points.Length > 8) throw new ArgumentOutOfRangeException(nameof(points), "1 to 8 points");
            var p = new Native.Proxy { Count = points.Length, Radius = radius };
            for (int i = 0; i < points.Length; i++)
            {
                p.V[2 * i] = points[i].X;
                p.V[2 * i + 1] = points[i].Y;
            }
            return p;
        }

        /// <summary>A transform: translation and angle (radians).</summary>
        public static Native.Transform Transform(Vector2 position, float angle = 0f) => new Native.Transform { X = position.X, Y = position.Y, Angle = angle };

        /// <summary>
        /// Sweeps <paramref name="b"/> by <paramref name="translation"/> against the fixed <paramref name="a"/> (<c>b2ShapeCast</c>);
        /// true with the hit (point, normal, fraction <c>lambda</c> of the translation) when they touch.
        /// </summary>
        public static bool ShapeCast(in Native.Proxy a, in Native.Transform xfA, in Native.Proxy b, in Native.Transform xfB, Vector2 translation, out Native.CastOutput hit) =>
            Native.td_shape_cast(a, xfA, b, xfB, translation.X, translation.Y, out hit) != 0;

        /// <summary>Closest points and distance between two proxies, radii included (<c>b2Distance</c>, <c>useRadii</c> true).</summary>
        public static Native.DistanceOutput Distance(in Native.Proxy a, in Native.Transform xfA, in Native.Proxy b, in Native.Transform xfB)
        {
            Native.td_distance(a, xfA, b, xfB, out Native.DistanceOutput o);
            return o;
        }

        /// <summary>A sweep for a body whose centre of mass moves from <paramref name="c0"/> to <paramref name="c1"/> and angle from <paramref name="a0"/> to <paramref name="a1"/>.</summary>
        public static Native.Sweep Sweep(Vector2 localCenter, Vector2 c0, Vector2 c1, float a0 = 0f, float a1 = 0f) => new Native.Sweep
        {
            LocalCx = localCenter.X, LocalCy = localCenter.Y, C0x = c0.X, C0y = c0.Y, Cx = c1.X, Cy = c1.Y, A0 = a0, A = a1, Alpha0 = 0f,
        };

        /// <summary><c>b2TimeOfImpact</c> of two swept proxies over [0, <paramref name="tMax"/>] (fractions of the sweeps).</summary>
        public static ToiState TimeOfImpact(in Native.Proxy a, in Native.Sweep sweepA, in Native.Proxy b, in Native.Sweep sweepB, float tMax, out float t) =>
            (ToiState)Native.td_time_of_impact(a, sweepA, b, sweepB, tMax, out t);
    }
}
