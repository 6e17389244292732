namespace Touchdown
{
    /// <summary>The outcome of a contact sequence: why it stopped, how many contacts were written and what it cost.</summary>
    public readonly struct BounceResult
    {
        /// <summary>Why the sequence stopped.</summary>
        public readonly BounceStatus Status;

        /// <summary>Contacts written to the caller's buffer.</summary>
        public readonly int Count;

        /// <summary>True when the buffer filled before the sequence ended (<see cref="BounceStatus.BufferFull"/>): it holds the first contacts.</summary>
        public readonly bool Truncated;

        /// <summary>Casts issued over all flights, and by the fixed-step model one per collide-phase contact to measure its depth.</summary>
        public readonly int CastCount;

        /// <summary>Seconds from the start to where the sequence stopped: the last contact's resolution, or the time limit.</summary>
        public readonly float EndTime;

        internal BounceResult(BounceStatus status, int count, bool truncated, int castCount, float endTime)
        {
            Status = status;
            Count = count;
            Truncated = truncated;
            CastCount = castCount;
            EndTime = endTime;
        }
    }
}
