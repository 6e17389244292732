namespace Touchdown.Cli
{
    /// <summary>
    /// A caster for a flight that starts <see cref="Offset"/> seconds into the scene (a flight after a bounce): the solver
    /// times its queries from the flight's start, moving terrain needs them from the scene's start.
    /// </summary>
    internal struct LaterCaster : ISegmentCaster
    {
        public MovingTerrainCaster<ReferenceCaster> Inner;
        public float Offset;

        public bool SupportsProbe => Inner.SupportsProbe;

        public bool Cast(in SweepQuery query, out CastHit hit) =>
            Inner.Cast(new SweepQuery(query.Start, query.End, query.Inflation, query.Conservative,
                query.StartTime + Offset, query.EndTime + Offset), out hit);
    }
}
