using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// One sweep of the caster's probe along a straight segment. The solver issues two kinds:
    /// <list type="bullet">
    /// <item><description><b>exact</b> (<see cref="Conservative"/> false): report the first hit whose normal opposes the motion, back faces
    /// and one-way pass-through sides ignored; a surface the probe starts inside is reported with <see cref="CastHit.StartedInside"/>
    /// only when the motion goes into it (a surface the probe is leaving is ignored).</description></item>
    /// <item><description><b>conservative</b> (<see cref="Conservative"/> true): answer only "could anything be touched?": report any
    /// surface within reach of the inflated probe, whatever its normal or side, including one overlapping at the start.
    /// A conservative miss guarantees every exact sweep inside the inflated region misses too. A conservative hit's
    /// <see cref="CastHit.Fraction"/> must be at most the fraction at which the inflated probe first touches anything, or
    /// later than it by no more than 10⁻⁴ (an engine's time-of-impact tolerance; 0 is always allowed): the solver keeps
    /// that much back and skips the part of the path covered before it.</description></item>
    /// </list>
    /// An exact sweep with a positive <see cref="ImpactTolerance"/> is the continuous-collision question of one physics
    /// step; see that field.
    /// </summary>
    public readonly struct SweepQuery
    {
        /// <summary>Where the probe's centre starts (world units).</summary>
        public readonly Vector2 Start;

        /// <summary>Where the probe's centre ends (world units).</summary>
        public readonly Vector2 End;

        /// <summary>
        /// Extra radius (world units, ≥ 0) added around the probe shape: the contact skin, plus in conservative sweeps the
        /// largest distance of the true path from this chord. A caster may use any superset of the inflated shape.
        /// </summary>
        public readonly float Inflation;

        /// <summary>True for a conservative sweep (see the type's remarks).</summary>
        public readonly bool Conservative;

        /// <summary>
        /// Seconds from the prediction start at which the probe is at <see cref="Start"/> (time runs linearly along the
        /// segment to <see cref="EndTime"/>). Casters of static worlds ignore it; casters of moving terrain cast in each
        /// mover's frame with it. 0 when the query was built without times.
        /// </summary>
        public readonly float StartTime;

        /// <summary>Seconds from the prediction start at which the probe is at <see cref="End"/>; see <see cref="StartTime"/>.</summary>
        public readonly float EndTime;

        /// <summary>Creates a sweep.</summary>
        /// <param name="start">Probe centre at the start (world units).</param>
        /// <param name="end">Probe centre at the end (world units).</param>
        /// <param name="inflation">Extra radius around the probe (world units, ≥ 0).</param>
        /// <param name="conservative">True for a conservative "could anything be touched" sweep.</param>
        public SweepQuery(Vector2 start, Vector2 end, float inflation, bool conservative)
            : this(start, end, inflation, conservative, 0f, 0f, 0f)
        {
        }

        /// <summary>Creates a sweep that also says when the probe travels it (for casters of moving terrain).</summary>
        /// <param name="start">Probe centre at the start (world units).</param>
        /// <param name="end">Probe centre at the end (world units).</param>
        /// <param name="inflation">Extra radius around the probe (world units, ≥ 0).</param>
        /// <param name="conservative">True for a conservative "could anything be touched" sweep.</param>
        /// <param name="startTime">Seconds from the prediction start at <paramref name="start"/>.</param>
        /// <param name="endTime">Seconds from the prediction start at <paramref name="end"/>.</param>
        public SweepQuery(Vector2 start, Vector2 end, float inflation, bool conservative, float startTime, float endTime)
            : this(start, end, inflation, conservative, startTime, endTime, 0f)
        {
        }

        SweepQuery(Vector2 start, Vector2 end, float inflation, bool conservative, float startTime, float endTime, float impactTolerance)
        {
            Start = start;
            End = end;
            Inflation = inflation;
            Conservative = conservative;
            StartTime = startTime;
            EndTime = endTime;
            ImpactTolerance = impactTolerance;
        }

        /// <summary>Creates the continuous-collision question of one physics step (an exact sweep; see <see cref="ImpactTolerance"/>).</summary>
        /// <param name="start">Probe centre at the start of the step (world units).</param>
        /// <param name="end">Probe centre at the end of the step (world units).</param>
        /// <param name="inflation">The target separation less <paramref name="impactTolerance"/> (world units, ≥ 0).</param>
        /// <param name="impactTolerance">The time-of-impact solver's tolerance (world units, &gt; 0).</param>
        /// <param name="startTime">Seconds from the prediction start at <paramref name="start"/>.</param>
        /// <param name="endTime">Seconds from the prediction start at <paramref name="end"/>.</param>
        /// <returns>The exact sweep with <see cref="ImpactTolerance"/> set.</returns>
        public static SweepQuery TimeOfImpact(Vector2 start, Vector2 end, float inflation, float impactTolerance, float startTime, float endTime) =>
            new SweepQuery(start, end, inflation, false, startTime, endTime, impactTolerance);

        /// <summary>The same query with both times moved by <paramref name="seconds"/>.</summary>
        internal SweepQuery ShiftedInTime(float seconds) =>
            new SweepQuery(Start, End, Inflation, Conservative, StartTime + seconds, EndTime + seconds, ImpactTolerance);

        /// <summary>
        /// 0 for an ordinary sweep. Positive (world units) when the solver asks the continuous-collision question of one
        /// physics step: where does the engine's time-of-impact solver stop this sweep, whose target separation is
        /// <see cref="Inflation"/> + this tolerance? Every caster may answer it as the exact sweep it also is, with the probe
        /// inflated by <see cref="Inflation"/>; the landing solver then backs off to the target. A caster over static geometry
        /// that can follow Box2D's solver piece by piece (<see cref="ReferenceCaster"/>) also answers where that sweep misses
        /// or meets a surface only after the engine would have stopped the probe elsewhere: a probe passing a vertex can be
        /// stopped although its gap never gets below <see cref="Inflation"/>, and the engine takes the earliest stop of all its
        /// contacts. The hit is then reported at the stop itself (<see cref="CastHit.TimeOfImpactStop"/>). The reference caster
        /// answers tolerances up to 0.1 world units so (Box2D's is 1.25 mm); a larger or non-finite one gets the exact sweep.
        /// </summary>
        public readonly float ImpactTolerance;

        /// <summary>End − Start.</summary>
        public Vector2 Translation => End - Start;
    }
}
