using System;
using System.Collections.Generic;

namespace Touchdown.Benchmarks
{
    /// <summary>A list of measurements with the summaries the tables print (median, worst, mean).</summary>
    public sealed class Samples
    {
        readonly List<double> m_Values = new List<double>();

        /// <summary>How many values were added.</summary>
        public int Count => m_Values.Count;

        /// <summary>Adds a value.</summary>
        /// <param name="value">The measurement.</param>
        public void Add(double value) => m_Values.Add(value);

        /// <summary>The median (mean of the middle two for an even count); NaN when empty.</summary>
        public double Median
        {
            get
            {
                if (m_Values.Count == 0)
                    return double.NaN;
                var sorted = new List<double>(m_Values);
                sorted.Sort();
                int m = sorted.Count / 2;
                return sorted.Count % 2 == 1 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
            }
        }

        /// <summary>The <paramref name="fraction"/> quantile (0.1 = the 10th percentile), nearest rank; NaN when empty.</summary>
        /// <param name="fraction">In [0, 1].</param>
        /// <returns>The value at rank ⌈fraction·count⌉ (at least the first).</returns>
        public double Percentile(double fraction)
        {
            if (m_Values.Count == 0)
                return double.NaN;
            var sorted = new List<double>(m_Values);
            sorted.Sort();
            int rank = (int)Math.Ceiling(fraction * sorted.Count);
            return sorted[Math.Clamp(rank - 1, 0, sorted.Count - 1)];
        }

        /// <summary>The largest value; NaN when empty.</summary>
        public double Max
        {
            get
            {
                double max = double.NaN;
                foreach (double v in m_Values)
                    max = double.IsNaN(max) ? v : Math.Max(max, v);
                return max;
            }
        }

        /// <summary>The smallest value; NaN when empty.</summary>
        public double Min
        {
            get
            {
                double min = double.NaN;
                foreach (double v in m_Values)
                    min = double.IsNaN(min) ? v : Math.Min(min, v);
                return min;
            }
        }

        /// <summary>The mean; NaN when empty.</summary>
        public double Mean
        {
            get
            {
                if (m_Values.Count == 0)
                    return double.NaN;
                double sum = 0.0;
                foreach (double v in m_Values)
                    sum += v;
                return sum / m_Values.Count;
            }
        }

        /// <summary>How many values are at least <paramref name="threshold"/>.</summary>
        /// <param name="threshold">The bound.</param>
        /// <returns>The count.</returns>
        public int CountAtLeast(double threshold)
        {
            int n = 0;
            foreach (double v in m_Values)
                if (v >= threshold)
                    n++;
            return n;
        }
    }
}
