using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// A rounded convex shape for <see cref="ConvexSweep"/>: a core of <see cref="Count"/> points (1, a 2-point segment, or a
    /// counter-clockwise convex polygon) grown by <see cref="Radius"/>, like Box2D's shape proxy (points, count, radius).
    /// </summary>
    internal readonly ref struct RoundedConvex
    {
        public readonly ReadOnlySpan<Vector2> Points;
        public readonly int Count;
        public readonly float Radius;

        public RoundedConvex(ReadOnlySpan<Vector2> points, int count, float radius)
        {
            Points = points;
            Count = count;
            Radius = radius;
        }
    }

    /// <summary>How <see cref="ConvexSweep.Sweep"/> moves the probe and which contacts it keeps.</summary>
    internal readonly struct ConvexSweepInput
    {
        /// <summary>The probe's motion; every coordinate is relative to the sweep start.</summary>
        public readonly Vector2 Translation;

        /// <summary>Contacts after this fraction of <see cref="Translation"/> are not reported.</summary>
        public readonly float MaxFraction;

        /// <summary>Any contact counts (a conservative sweep); false applies the exact-mode rules of <see cref="SweepQuery"/>.</summary>
        public readonly bool Conservative;

        /// <summary>The target is touched only from the side <see cref="Front"/> points to (exact mode).</summary>
        public readonly bool OneSided;

        /// <summary>The front direction of a one-sided target (need not be unit length).</summary>
        public readonly Vector2 Front;

        /// <summary>False when the caller proved the probe starts clear of the target: the start-distance test is skipped.</summary>
        public readonly bool MayTouchAtStart;

        public ConvexSweepInput(Vector2 translation, float maxFraction, bool conservative, bool oneSided, Vector2 front, bool mayTouchAtStart)
        {
            Translation = translation;
            MaxFraction = maxFraction;
            Conservative = conservative;
            OneSided = oneSided;
            Front = front;
            MayTouchAtStart = mayTouchAtStart;
        }
    }

    /// <summary>The contact <see cref="ConvexSweep.Sweep"/> found.</summary>
    internal struct ConvexSweepOutput
    {
        /// <summary>Fraction of the translation at the contact (0 when it started touching).</summary>
        public float Fraction;

        /// <summary>Unit normal of the target at the contact, pointing towards the probe.</summary>
        public Vector2 Normal;

        /// <summary>The contact point on the target, relative to the sweep start.</summary>
        public Vector2 Point;

        /// <summary>True when the probe started touching (a hit at fraction 0 by the start-distance test).</summary>
        public bool StartedInside;
    }
}
