using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Box2D v2.4's time-of-impact solver (<c>b2TimeOfImpact</c>, what the engine's TOI phase runs for every contact of a
    /// continuous body) for a probe that translates, without turning, from a start to an end pose past one static convex
    /// piece, asked through the gap between the two, which the caller measures at the poses the solver names. It answers
    /// where the engine stops the sweep, which is not always where the true gap reaches the target.
    /// <para>
    /// The solver advances conservatively along separating axes. At the current time t₁ it measures the gap g and the
    /// direction n between the closest points; Box2D's separation function for that pair of features (a vertex pair, or a
    /// face of either shape) is then the gap between the two convex cores projected on n with n held fixed. For a static
    /// piece and a translating probe that projection is linear in the sweep fraction t:
    /// <code>
    ///     s(t) = g + (t − t₁) · (d · n)        d = end − start
    /// </code>
    /// and never above the true gap (a projection of the gap cannot exceed it). Each iteration compares s(1) with the target
    /// T: above T + tolerance the pair is separated for the whole sweep; within the tolerance of T the solver moves to the
    /// end of the sweep (a contact there is left to the next collide phase); below T − tolerance it roots s(t) = T by Box2D's
    /// alternation of bisection and secant steps, accepts the first t within the tolerance, moves there and measures the gap
    /// again. A gap below T + tolerance at the new time is the contact. Because s only approximates the gap, the solver can
    /// stop where the true gap never gets below T − tolerance: a probe passing a vertex of the piece, whose first axis is the
    /// face (or the vertex direction) it was closest to when the step began. Only there does its verdict (a stop in this
    /// sweep or none) differ from the rule "the gap gets below T − tolerance before the end of the sweep"; elsewhere it
    /// decides when in the step, which the fixed-step model takes from the tangent and chord of the gap instead
    /// (<c>Documentation~/how-it-works.md</c>, "When the engine registers the contact").
    /// </para>
    /// </summary>
    internal struct EngineTimeOfImpact
    {
        // b2TimeOfImpact's k_maxIterations (outer axis iterations) and its root finder's iteration limit.
        const int k_MaxIterations = 20;
        const int k_MaxRootIterations = 50;

        // b2World::SolveTOI takes no event when the earliest time of impact exceeds 1 − 10·FLT_EPSILON.
        const float k_LastEvent = 1f - 10f * 1.1920929e-7f;

        readonly Vector2 m_Start;
        readonly Vector2 m_End;
        readonly float m_Target;
        readonly float m_Tolerance;
        float m_T1;
        int m_Iteration;
        bool m_Done;

        /// <summary>
        /// Starts the solver for one piece over the sweep <paramref name="start"/> → <paramref name="end"/> (fractions 0 to 1)
        /// with target separation <paramref name="target"/> and <paramref name="tolerance"/> (Box2D: max(linearSlop, total
        /// radius − 3·linearSlop) and 0.25·linearSlop, expressed as gaps of the uninflated probe). The caller alternates
        /// <see cref="Next"/>, which names the pose to measure, and <see cref="Measure"/>, which gives the gap there.
        /// </summary>
        /// <param name="start">Probe centre at fraction 0 (world units).</param>
        /// <param name="end">Probe centre at fraction 1 (world units).</param>
        /// <param name="target">Target gap T (world units, greater than <paramref name="tolerance"/>).</param>
        /// <param name="tolerance">The solver's tolerance around T (world units, &gt; 0).</param>
        internal EngineTimeOfImpact(Vector2 start, Vector2 end, float target, float tolerance)
        {
            m_Start = start;
            m_End = end;
            m_Target = target;
            m_Tolerance = tolerance;
            m_T1 = 0f;
            m_Iteration = 0;
            m_Done = false;
            Stopped = false;
            Fraction = 0f;
            Normal = default;
        }

        /// <summary>
        /// True when the solver stops strictly inside the sweep (the engine's TOI event of this step, at
        /// <see cref="Fraction"/>); false when the pair stays separated, the solver runs to the end of the sweep, the gap is
        /// already below target + tolerance at the start (the collide phase's business) or the solver does not converge
        /// (Box2D then ignores the pair for the step).
        /// </summary>
        internal bool Stopped { get; private set; }

        /// <summary>Where the solver stops, in (0, 1); meaningful when <see cref="Stopped"/>.</summary>
        internal float Fraction { get; private set; }

        /// <summary>Unit normal from the piece toward the probe at the closest points where the solver stops.</summary>
        internal Vector2 Normal { get; private set; }

        /// <summary>The probe centre where the solver stops (world units): the pose of the last measurement.</summary>
        internal readonly Vector2 Pose => (1f - m_T1) * m_Start + m_T1 * m_End;

        /// <summary>The pose at which the solver needs the gap next; false once it has its answer.</summary>
        /// <param name="pose">Probe centre to measure at (world units).</param>
        /// <returns>False when the solver is done (see <see cref="Stopped"/>).</returns>
        internal readonly bool Next(out Vector2 pose)
        {
            pose = Pose; // b2Sweep::GetTransform's interpolation
            return !m_Done;
        }

        /// <summary>Gives the solver the gap at the pose <see cref="Next"/> named.</summary>
        /// <param name="gap">Gap between the uninflated probe and the piece (world units; 0 or less when overlapping).</param>
        /// <param name="normal">Unit direction from the piece's closest point toward the probe's.</param>
        internal void Measure(float gap, Vector2 normal)
        {
            if (m_Done)
                return;
            float t1 = m_T1;
            if (!(gap >= m_Target + m_Tolerance))
            {
                // Touching at t₁; at the start that is a contact the collide phase already sees, at the end one left to it.
                m_Done = true;
                if (gap > 0f && t1 > 0f && t1 <= k_LastEvent)
                {
                    Stopped = true;
                    Fraction = t1;
                    Normal = normal;
                }
                return;
            }

            // The axis separation from t₁ on: s(t) = gap + (t − t₁)·rate, linear for a translating probe.
            float rate = Vector2.Dot(m_End - m_Start, normal);
            float s2 = gap + (1f - t1) * rate;
            // Separated at the end along this axis, or within the tolerance of T only there: no event this step.
            if (!(s2 <= m_Target - m_Tolerance) || !Root(t1, gap, rate, out float t) || !(t > t1) || ++m_Iteration == k_MaxIterations)
            {
                m_Done = true;
                return;
            }

            m_T1 = t;
        }

        /// <summary>
        /// Box2D's root finder on the line s(t) = gap + (t − t₁)·rate over [t₁, 1] for s = T, with s(t₁) at least T + tolerance
        /// and s(1) at most T − tolerance: bisection and secant steps in turn, the first t with |s(t) − T| &lt; tolerance
        /// accepted. False when it does not converge in Box2D's 50 steps.
        /// </summary>
        readonly bool Root(float t1, float gap, float rate, out float t)
        {
            float a1 = t1, a2 = 1f;
            float s1 = gap, s2 = gap + (1f - t1) * rate;
            for (int i = 0; i < k_MaxRootIterations; i++)
            {
                t = (i & 1) != 0 ? a1 + (m_Target - s1) * (a2 - a1) / (s2 - s1) : 0.5f * (a1 + a2);
                float s = gap + (t - t1) * rate;
                if (Math.Abs(s - m_Target) < m_Tolerance)
                    return true;
                if (s > m_Target)
                {
                    a1 = t;
                    s1 = s;
                }
                else
                {
                    a2 = t;
                    s2 = s;
                }
            }

            t = 0f;
            return false;
        }
    }
}
