using System;
using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class ArcPolylineTests
    {
        static int[] Sequence(int count)
        {
            var values = new int[count];
            for (int i = 0; i < count; i++)
                values[i] = i;
            return values;
        }

        static readonly TestCaseData[] s_ResampleCases =
        {
            new TestCaseData(11, 6, new[] { 0, 2, 4, 6, 8, 10 }).SetName("Resample_ElevenToSix_EveryOtherPoint"),
            new TestCaseData(10, 4, new[] { 0, 3, 6, 9 }).SetName("Resample_TenToFour_EveryThirdPoint"),
            new TestCaseData(6, 4, new[] { 0, 2, 3, 5 }).SetName("Resample_SixToFour_RoundsFractionalPositions"),
            new TestCaseData(5, 2, new[] { 0, 4 }).SetName("Resample_ToTwo_LaunchAndContact"),
            new TestCaseData(3, 8, new[] { 0, 1, 2 }).SetName("Resample_DestinationLarger_CopiesAll"),
            new TestCaseData(4, 1, new[] { 3 }).SetName("Resample_ToOne_Contact"),
            new TestCaseData(0, 5, new int[0]).SetName("Resample_EmptySource_Nothing"),
            new TestCaseData(5, 0, new int[0]).SetName("Resample_EmptyDestination_Nothing"),
        };

        [TestCaseSource(nameof(s_ResampleCases))]
        public void Resample_Sizes_KeepsExpectedPoints(int sourceCount, int destinationCount, int[] expected)
        {
            var destination = new int[destinationCount];
            int written = ArcPolyline.Resample<int>(Sequence(sourceCount), destination);
            Assert.That(written, Is.EqualTo(expected.Length));
            Assert.That(new ArraySegment<int>(destination, 0, written), Is.EqualTo(expected));
        }

        [Test]
        public void SourceIndex_ManySizes_IncreasingEndsKeptAndNearIdeal()
        {
            for (int n = 2; n <= 60; n++)
            {
                for (int m = 2; m <= n; m++)
                {
                    int previous = -1;
                    for (int i = 0; i < m; i++)
                    {
                        int index = ArcPolyline.SourceIndex(i, n, m);
                        double ideal = i * (n - 1.0) / (m - 1.0);
                        Assert.That(index, Is.GreaterThan(previous), $"n={n} m={m} i={i}");
                        Assert.That(Math.Abs(index - ideal), Is.LessThanOrEqualTo(0.5 + 1e-9), $"n={n} m={m} i={i}");
                        previous = index;
                    }
                    Assert.That(ArcPolyline.SourceIndex(0, n, m), Is.EqualTo(0));
                    Assert.That(ArcPolyline.SourceIndex(m - 1, n, m), Is.EqualTo(n - 1));
                }
            }
        }

        [Test]
        public void SourceIndex_HugeCounts_NoOverflow()
        {
            Assert.That(ArcPolyline.SourceIndex(50_000, 100_001, 100_001), Is.EqualTo(50_000));
            Assert.That(ArcPolyline.SourceIndex(1, int.MaxValue, 3), Is.EqualTo(int.MaxValue / 2));
        }

        static readonly TestCaseData[] s_ChunkCases =
        {
            new TestCaseData(0, 6, 13, 0, 3).SetName("Chunk_FirstOfSixOverTwelveSegments_TwoSegments"),
            new TestCaseData(5, 6, 13, 10, 3).SetName("Chunk_LastOfSixOverTwelveSegments_EndsAtLastPoint"),
            new TestCaseData(0, 1, 5, 0, 5).SetName("Chunk_SingleChunk_WholeLine"),
            new TestCaseData(0, 4, 3, 0, 0).SetName("Chunk_MoreChunksThanSegmentsFirst_Empty"),
            new TestCaseData(1, 4, 3, 0, 2).SetName("Chunk_MoreChunksThanSegmentsSecond_OneSegment"),
            new TestCaseData(0, 6, 1, 0, 0).SetName("Chunk_OnePoint_Empty"),
            new TestCaseData(6, 6, 13, 0, 0).SetName("Chunk_IndexPastEnd_Empty"),
            new TestCaseData(-1, 6, 13, 0, 0).SetName("Chunk_NegativeIndex_Empty"),
        };

        [TestCaseSource(nameof(s_ChunkCases))]
        public void Chunk_Sizes_StartAndLength(int chunk, int chunkCount, int pointCount, int expectedStart, int expectedLength)
        {
            ArcPolyline.Chunk(chunk, chunkCount, pointCount, out int start, out int length);
            Assert.That(length, Is.EqualTo(expectedLength));
            if (expectedLength > 0)
                Assert.That(start, Is.EqualTo(expectedStart));
        }

        [Test]
        public void Chunk_AllChunks_CoverEverySegmentOnceWithoutGaps()
        {
            for (int points = 2; points <= 40; points++)
            {
                for (int chunks = 1; chunks <= 9; chunks++)
                {
                    int expectedStart = 0, segments = 0;
                    for (int c = 0; c < chunks; c++)
                    {
                        ArcPolyline.Chunk(c, chunks, points, out int start, out int length);
                        if (length == 0)
                            continue;
                        Assert.That(start, Is.EqualTo(expectedStart), $"points={points} chunks={chunks} c={c}");
                        segments += length - 1;
                        expectedStart = start + length - 1;
                    }
                    Assert.That(segments, Is.EqualTo(points - 1), $"points={points} chunks={chunks}");
                    Assert.That(expectedStart, Is.EqualTo(points - 1));
                }
            }
        }

        [Test]
        public void ResampleKeeping_ManySizes_KeepsEndsAndEveryContactInOrder()
        {
            int[][] keeps = { new[] { 5 }, new[] { 3, 17 }, new[] { 1, 2, 30, 31 }, new[] { 10, 20, 30 } };
            for (int n = 2; n <= 40; n++)
            {
                var source = new int[n];
                for (int i = 0; i < n; i++)
                    source[i] = i;
                foreach (int[] keep in keeps)
                {
                    int inside = 0;
                    foreach (int k in keep)
                        inside += k > 0 && k < n - 1 ? 1 : 0;
                    for (int m = inside + 2; m <= n + 3; m++)
                    {
                        var destination = new int[m];
                        int written = ArcPolyline.ResampleKeeping<int>(source, keep, destination);
                        string at = $"n={n} m={m} keep=[{string.Join(",", keep)}]";
                        Assert.That(written, Is.EqualTo(Math.Min(n, m)), at);
                        Assert.That(destination[0], Is.EqualTo(0), at);
                        Assert.That(destination[written - 1], Is.EqualTo(n - 1), at);
                        for (int i = 1; i < written; i++)
                            Assert.That(destination[i], Is.GreaterThan(destination[i - 1]), $"{at}: increasing at {i}");
                        foreach (int k in keep)
                        {
                            if (k > 0 && k < n - 1)
                                Assert.That(Array.IndexOf(destination, k, 0, written), Is.GreaterThanOrEqualTo(0), $"{at}: contact {k} kept");
                        }
                    }
                }
            }
        }

        [Test]
        public void ResampleKeeping_InvalidOrTooManyKeeps_FallsBackToEvenThinning()
        {
            var source = new int[50];
            for (int i = 0; i < source.Length; i++)
                source[i] = i;
            var kept = new int[6];
            var even = new int[6];
            // -1 (no path index), a repeat and indices at the ends are skipped: what is left, 20 and 30, is kept.
            Assert.That(ArcPolyline.ResampleKeeping<int>(source, new[] { -1, 0, 20, 20, 30, 49 }, kept), Is.EqualTo(6));
            Assert.That(Array.IndexOf(kept, 20), Is.GreaterThan(0));
            Assert.That(Array.IndexOf(kept, 30), Is.GreaterThan(0));
            // Five inner contacts and both ends need seven slots; six get the even thinning.
            ArcPolyline.ResampleKeeping<int>(source, new[] { 5, 6, 7, 8, 9 }, kept);
            ArcPolyline.Resample<int>(source, even);
            Assert.That(kept, Is.EqualTo(even));
        }
    }
}
