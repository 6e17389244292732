using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// How a block of fixed-step samples bends, from its second differences Δ²x_j = x_{j+1} − 2·x_j + x_{j−1}: none is
    /// longer than <see cref="Size"/>, and each lies within <see cref="Spread"/> of λ_j·<see cref="Axis"/> for some
    /// λ_j in [0, 1]. Under gravity alone every second difference is h²·g, so the axis is h²·g and the spread only
    /// rounding: the polyline then bends one way only, and a span's conservative sweep can be half as wide
    /// (<see cref="SpanSweep"/>).
    /// </summary>
    internal readonly struct PathBend
    {
        /// <summary>Relative slack on the one-sided radius: more than its rounding to float (2⁻²⁴) and the double sums before it.</summary>
        const double k_RadiusSlack = 1.0 + 1.0 / (1 << 20);

        /// <summary>Allowance per unit of coordinate for rounding the shifted chord's ends to float: 2⁻²² against the 2·2⁻²⁴ of two roundings.</summary>
        const double k_ShiftRounding = 1.0 / (1 << 22);

        /// <summary>A bound on every |Δ²x_j| of the block (world units).</summary>
        public readonly double Size;

        /// <summary>The direction and largest extent of the second differences; zero when they have no common direction.</summary>
        public readonly Vector2 Axis;

        /// <summary>A bound on the distance of every Δ²x_j from the segment 0 → <see cref="Axis"/> (world units).</summary>
        public readonly double Spread;

        /// <summary>A bend of size <paramref name="size"/> along <paramref name="axis"/>, within <paramref name="spread"/> of it.</summary>
        public PathBend(double size, Vector2 axis, double spread)
        {
            Size = size;
            Axis = axis;
            Spread = spread;
        }

        /// <summary>A bend known only by its size: sweeps stay centred on the chord.</summary>
        public static PathBend OfSize(double size) => new PathBend(size, Vector2.Zero, double.PositiveInfinity);

        /// <summary>
        /// The conservative sweep for a span of <paramref name="n"/> segments from sample <paramref name="a"/> to sample
        /// <paramref name="b"/>: the chord to cast (<paramref name="from"/> → <paramref name="to"/>) and the radius, beyond the
        /// skin, within which every point of the span's polyline lies of the chord point at the same parameter.
        /// <para>
        /// The deviation e_k of sample k from the chord point at parameter k/n vanishes at both ends and has the block's
        /// second differences, so e_k = −Σ_j G(k, j)·Δ²x_j with the discrete Green's function G ≥ 0, Σ_j G(k, j) = w_k =
        /// k·(n − k)/2 ≤ W = ⌊n²/4⌋/2. Centred on the chord, |e_k| ≤ W·Size. One-sided: with Δ²x_j = λ_j·c + δ_j,
        /// e_k = −(Σ_j G(k, j)·λ_j)·c − Σ_j G(k, j)·δ_j, a point of the segment from 0 to −W·c widened by W·Spread, so every
        /// sample lies within W·(|c|/2 + Spread) of the chord shifted by −W·c/2. Under gravity the samples bulge against
        /// gravity (up) from the chord: the shifted chord runs along the middle of that lens and needs half the radius.
        /// Points between samples are convex combinations of two samples and of their chord points, so they lie within
        /// the same radius. Whichever radius is smaller is returned; the shifted one carries the rounding of the shifted
        /// ends to float (<see cref="k_ShiftRounding"/>).
        /// </para>
        /// </summary>
        public float SpanSweep(int n, Vector2 a, Vector2 b, out Vector2 from, out Vector2 to)
        {
            double weight = (n * n / 4) * 0.5;
            float centred = (float)(Size * weight);
            from = a;
            to = b;
            if (!(Spread < Size))
                return centred; // no common direction: nothing to gain from shifting
            double cx = Axis.X, cy = Axis.Y;
            var shift = new Vector2((float)(-0.5 * weight * cx), (float)(-0.5 * weight * cy));
            double ends = Math.Max(FiniteMath.LengthL1(a), FiniteMath.LengthL1(b)) + 2.0 * FiniteMath.LengthL1(shift);
            double oneSided = weight * (0.5 * Math.Sqrt(cx * cx + cy * cy) + Spread) * k_RadiusSlack + k_ShiftRounding * ends;
            if (!(oneSided < centred))
                return centred;
            from = a + shift;
            to = b + shift;
            return (float)oneSided;
        }
    }
}
