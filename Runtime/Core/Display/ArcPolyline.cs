using System;

namespace Touchdown.Display
{
    /// <summary>
    /// Turns a predicted path (the launch, one point per step, the contact) into what a line display draws: thinned to a vertex
    /// budget and cut into strips for fading. Generic over the point type, so the editor and the arc renderer pass Unity's
    /// <c>Vector3</c> directly; nothing allocates, nothing throws.
    /// </summary>
    internal static class ArcPolyline
    {
        /// <summary>
        /// Index of the source point shown at display slot <paramref name="displayIndex"/> when <paramref name="sourceCount"/>
        /// points are thinned to <paramref name="displayCount"/>: round(i·(n − 1)/(m − 1)). Slot 0 is the launch and slot m − 1 the
        /// contact, so both ends survive; the kept points are evenly spaced in steps (in time, for a fixed step), strictly increasing
        /// whenever m ≤ n. Out-of-range input is clamped; m &lt; 2 or n &lt; 2 gives 0.
        /// </summary>
        /// <param name="displayIndex">Display slot, [0, m − 1].</param>
        /// <param name="sourceCount">Points in the source path, n.</param>
        /// <param name="displayCount">Points displayed, m (at most n).</param>
        /// <returns>The source index, [0, n − 1].</returns>
        public static int SourceIndex(int displayIndex, int sourceCount, int displayCount)
        {
            if (sourceCount < 2 || displayCount < 2 || displayIndex <= 0)
                return 0;
            if (displayCount > sourceCount)
                displayCount = sourceCount;
            if (displayIndex >= displayCount - 1)
                return sourceCount - 1;
            long span = displayCount - 1;
            return (int)((displayIndex * (long)(sourceCount - 1) + span / 2) / span); // rounded integer division, no float error
        }

        /// <summary>
        /// Copies <paramref name="source"/> into <paramref name="destination"/>, thinned by <see cref="SourceIndex"/> when it does not
        /// fit. Writes min(source, destination) points; a one-point destination gets the contact (the last source point).
        /// The spans must not overlap.
        /// </summary>
        /// <typeparam name="T">The point type (any struct: a Unity Vector3, a core Vector2 ...).</typeparam>
        /// <param name="source">The full path, launch first.</param>
        /// <param name="destination">The display buffer.</param>
        /// <returns>Points written.</returns>
        public static int Resample<T>(ReadOnlySpan<T> source, Span<T> destination) where T : struct
        {
            int n = source.Length;
            int m = Math.Min(n, destination.Length);
            if (m == 0)
                return 0;
            if (m == 1)
            {
                destination[0] = source[n - 1];
                return 1;
            }
            for (int i = 0; i < m; i++)
                destination[i] = source[SourceIndex(i, n, m)];
            return m;
        }

        /// <summary>
        /// As <see cref="Resample{T}"/>, but the points at <paramref name="keep"/> (a path's contacts) survive the thinning: the path is
        /// cut at them and each piece gets a share of the remaining display slots in proportion to its points, thinned evenly within
        /// the piece. Indices that are negative, not increasing or not strictly inside the path are skipped; when the destination
        /// cannot hold every kept point and both ends, this is <see cref="Resample{T}"/>. The spans must not overlap.
        /// </summary>
        /// <typeparam name="T">The point type.</typeparam>
        /// <param name="source">The full path, launch first.</param>
        /// <param name="keep">Source indices to keep, increasing (for example each contact's path index).</param>
        /// <param name="destination">The display buffer.</param>
        /// <returns>Points written.</returns>
        public static int ResampleKeeping<T>(ReadOnlySpan<T> source, ReadOnlySpan<int> keep, Span<T> destination) where T : struct
        {
            int n = source.Length;
            int m = Math.Min(n, destination.Length);
            if (m == n)
            {
                source.CopyTo(destination);
                return n;
            }
            int anchors = 0;
            for (int i = 0, last = 0; i < keep.Length; i++)
            {
                if (keep[i] > last && keep[i] < n - 1)
                {
                    anchors++;
                    last = keep[i];
                }
            }
            if (m < anchors + 2)
                return Resample(source, destination);
            // Slots for points between anchors, shared out by cumulative rounding so the shares add up exactly: extra < interior
            // because m < n, hence every piece gets at most as many slots as it has inner points.
            int extra = m - anchors - 2;
            int interior = n - anchors - 2;
            int written = 0, from = 0, seen = 0, given = 0, next = 0;
            destination[written++] = source[0];
            while (from < n - 1)
            {
                int to = n - 1;
                for (; next < keep.Length; next++)
                {
                    if (keep[next] > from && keep[next] < n - 1)
                    {
                        to = keep[next++];
                        break;
                    }
                }
                int inside = to - from - 1;
                seen += inside;
                int upTo = (int)((long)extra * seen / interior);
                int slots = upTo - given;
                given = upTo;
                for (int i = 1; i <= slots; i++)
                    destination[written++] = source[from + SourceIndex(i, inside + 2, slots + 2)];
                destination[written++] = source[to];
                from = to;
            }
            return written;
        }

        /// <summary>
        /// The points of strip <paramref name="chunk"/> when a polyline of <paramref name="pointCount"/> points is cut into
        /// <paramref name="chunkCount"/> strips of (almost) equal segment counts. Neighbouring strips share their end point, so
        /// drawn one after another they form the whole line without gaps. A strip that gets no segment has length 0 (nothing to draw).
        /// </summary>
        /// <param name="chunk">0-based strip index; outside [0, <paramref name="chunkCount"/> − 1] gives length 0.</param>
        /// <param name="chunkCount">Number of strips (below 1 counts as 1).</param>
        /// <param name="pointCount">Points in the polyline.</param>
        /// <param name="start">Index of the strip's first point.</param>
        /// <param name="length">Points in the strip (0, or ≥ 2).</param>
        public static void Chunk(int chunk, int chunkCount, int pointCount, out int start, out int length)
        {
            if (chunkCount < 1)
                chunkCount = 1;
            start = 0;
            length = 0;
            int segments = pointCount - 1;
            if (segments < 1 || chunk < 0 || chunk >= chunkCount)
                return;
            int first = (int)((long)chunk * segments / chunkCount);
            int end = (int)((long)(chunk + 1) * segments / chunkCount);
            start = first;
            length = end > first ? end - first + 1 : 0;
        }
    }
}
