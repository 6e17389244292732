namespace Touchdown
{
    /// <summary>
    /// Wraps a caster for one flight of a contact sequence: the solver times each query from the flight's start, moving
    /// terrain needs them from the sequence's start, so <see cref="Offset"/> is added to both times.
    /// </summary>
    internal struct TimeShiftedCaster<TCaster> : ISegmentCaster
        where TCaster : ISegmentCaster
    {
        public TCaster Inner;
        public float Offset;

        public TimeShiftedCaster(TCaster inner, float offset)
        {
            Inner = inner;
            Offset = offset;
        }

        public bool SupportsProbe => Inner.SupportsProbe;

        public bool Cast(in SweepQuery query, out CastHit hit) => Inner.Cast(query.ShiftedInTime(Offset), out hit);
    }
}
