using System;

namespace Touchdown.Display
{
    /// <summary>
    /// Keeps every label string made so far (up to <see cref="Capacity"/>), so a repaint reuses the string of any text shown
    /// before: a string is made only the first time a text (status, surface, hundredth of a second, step) appears. A flight's
    /// countdown revisits the same texts jump after jump, so after the first few flights repaints allocate nothing.
    /// A hash table with short linear probing; when a probe run is full the entry at its start is replaced.
    /// Not thread-safe; one per drawing context.
    /// </summary>
    internal sealed class LabelCache
    {
        /// <summary>Entries of a cache made with the parameterless constructor: every countdown text of flights up to ~20 s.</summary>
        public const int DefaultCapacity = 4096;

        const int k_ProbeLength = 8;

        struct Entry
        {
            public LandingStatus Status;
            public SurfaceKind Surface;
            public long Centiseconds;
            public int Step;
            public string Text;
        }

        readonly Entry[] m_Entries;
        readonly char[] m_Buffer = new char[LandingLabel.MaxLength];

        /// <summary>Creates a cache of <see cref="DefaultCapacity"/> entries.</summary>
        public LabelCache() : this(DefaultCapacity)
        {
        }

        /// <summary>Creates a cache of <paramref name="capacity"/> entries (allocated here, once).</summary>
        /// <param name="capacity">Distinct labels kept, ≥ 1.</param>
        /// <exception cref="ArgumentException">When <paramref name="capacity"/> is below 1.</exception>
        public LabelCache(int capacity)
        {
            if (capacity < 1)
                throw new ArgumentException("A label cache needs at least one entry.", nameof(capacity));
            m_Entries = new Entry[capacity];
        }

        /// <summary>Distinct labels kept before the oldest is replaced.</summary>
        public int Capacity => m_Entries.Length;

        /// <summary>
        /// The text <see cref="LandingLabel.Format"/> writes for these values, as a string: a cached one when an entry shows the same
        /// text, else a new string that replaces the oldest entry. <see cref="LandingStatus.None"/> gives the empty string. Never throws.
        /// </summary>
        /// <param name="status">The prediction's status.</param>
        /// <param name="surface">The contact's surface.</param>
        /// <param name="seconds">Time to land, or the searched window for no landing (seconds).</param>
        /// <param name="step">The fixed step of the contact.</param>
        /// <returns>The label.</returns>
        public string Get(LandingStatus status, SurfaceKind surface, float seconds, int step)
        {
            long centiseconds = LandingLabel.Centiseconds(seconds);
            LandingLabel.Normalize(status, ref surface, ref centiseconds, ref step);
            int home = Home(status, surface, centiseconds, step);
            int free = -1;
            int probes = Math.Min(k_ProbeLength, m_Entries.Length);
            for (int i = 0; i < probes; i++)
            {
                int index = (home + i) % m_Entries.Length;
                ref Entry entry = ref m_Entries[index];
                if (entry.Text == null)
                {
                    free = index;
                    break; // entries are only ever filled from the start of a run, so nothing is stored past a gap
                }
                if (entry.Status == status && entry.Surface == surface && entry.Centiseconds == centiseconds && entry.Step == step)
                    return entry.Text;
            }
            int length = LandingLabel.Write(m_Buffer, status, surface, centiseconds, step);
            string text = length == 0 ? string.Empty : new string(m_Buffer, 0, length);
            m_Entries[free >= 0 ? free : home] = new Entry { Status = status, Surface = surface, Centiseconds = centiseconds, Step = step, Text = text };
            return text;
        }

        int Home(LandingStatus status, SurfaceKind surface, long centiseconds, int step)
        {
            unchecked
            {
                long hash = centiseconds * 0x9E3779B1L + step * 0x85EBCA77L + (int)status * 31 + (int)surface;
                hash ^= hash >> 29;
                return (int)((ulong)hash % (ulong)m_Entries.Length);
            }
        }
    }
}
