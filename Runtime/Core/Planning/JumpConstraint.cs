namespace Touchdown
{
    /// <summary>
    /// What a jump plan holds fixed: nothing (the smallest launch speed), the launch speed (low or high arc), the flight time,
    /// or the apex height. Build it with the factory methods; <c>default(JumpConstraint)</c> is <see cref="MinimumSpeed"/>.
    /// An invalid value (NaN, infinite, not positive) makes the plan return <see cref="JumpPlanStatus.InvalidSettings"/>.
    /// </summary>
    public readonly struct JumpConstraint
    {
        /// <summary>The quantity a <see cref="JumpConstraint"/> fixes.</summary>
        internal enum Quantity
        {
            /// <summary>Nothing is fixed: the plan is the smallest launch speed that lands on the target.</summary>
            None = 0,

            /// <summary>The launch speed is fixed, the angle is free (<see cref="HighArc"/> picks the root).</summary>
            Speed = 1,

            /// <summary>The flight time from launch to touch is fixed.</summary>
            FlightTime = 2,

            /// <summary>The height of the apex above the launch, measured against gravity, is fixed; the target is reached on the way down.</summary>
            ApexHeight = 3,
        }

        JumpConstraint(Quantity quantity, float value, bool highArc)
        {
            Fixed = quantity;
            Value = value;
            HighArc = highArc;
        }

        /// <summary>What is fixed.</summary>
        internal Quantity Fixed { get; }

        /// <summary>True for <see cref="Speed"/>: the launch speed is fixed.</summary>
        public bool FixesSpeed => Fixed == Quantity.Speed;

        /// <summary>True for <see cref="FlightTime"/>: the flight time is fixed.</summary>
        public bool FixesFlightTime => Fixed == Quantity.FlightTime;

        /// <summary>True for <see cref="ApexHeight"/>: the apex height is fixed.</summary>
        public bool FixesApexHeight => Fixed == Quantity.ApexHeight;

        /// <summary>The fixed value: world units per second (speed), seconds (flight time) or world units (apex height); 0 for <see cref="MinimumSpeed"/>.</summary>
        public float Value { get; }

        /// <summary>For a fixed speed: true asks for the high arc (the later, steeper root), false for the low one. The planner tries the other arc when the one asked for is blocked or out of reach.</summary>
        public bool HighArc { get; }

        /// <summary>True when the value is usable: finite and positive (or nothing is fixed).</summary>
        public bool IsValid =>
            Fixed == Quantity.None
            || ((Fixed == Quantity.Speed || Fixed == Quantity.FlightTime || Fixed == Quantity.ApexHeight) && FiniteMath.IsFinite(Value) && Value > 0f);

        /// <summary>No constraint: the smallest launch speed that lands on the target.</summary>
        /// <returns>The constraint.</returns>
        public static JumpConstraint MinimumSpeed() => default;

        /// <summary>A fixed launch speed with a free angle.</summary>
        /// <param name="speed">Launch speed (world units per second), &gt; 0. With the fixed-step model at most <see cref="PredictionSettings.MaxTranslationSpeed"/>.</param>
        /// <param name="highArc">True for the high arc (steeper, longer flight), false (the default) for the low arc.</param>
        /// <returns>The constraint.</returns>
        public static JumpConstraint Speed(float speed, bool highArc = false) => new JumpConstraint(Quantity.Speed, speed, highArc);

        /// <summary>A fixed flight time from launch to touch.</summary>
        /// <param name="seconds">Seconds, &gt; 0 and within the prediction window (<see cref="PredictionSettings.MaxTime"/>, <see cref="PredictionSettings.MaxSteps"/>).</param>
        /// <returns>The constraint.</returns>
        public static JumpConstraint FlightTime(float seconds) => new JumpConstraint(Quantity.FlightTime, seconds, false);

        /// <summary>A fixed apex height above the launch; the arc peaks there and comes down onto the target.</summary>
        /// <param name="height">World units above the launch position, measured against gravity, &gt; 0 and at least the target's height.</param>
        /// <returns>The constraint.</returns>
        public static JumpConstraint ApexHeight(float height) => new JumpConstraint(Quantity.ApexHeight, height, false);
    }
}
