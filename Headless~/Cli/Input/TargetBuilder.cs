namespace Touchdown.Cli
{
    /// <summary>Checks a scenario's <c>target</c> and builds its <see cref="PlanTarget"/>.</summary>
    internal static class TargetBuilder
    {
        public static PlanTarget Build(TargetModel m, string path)
        {
            var target = new PlanTarget { Point = Range.Coordinate(m.Point, JsonPathText.Member(path, "point")) };
            int fixedCount = (m.Speed.HasValue ? 1 : 0) + (m.Time.HasValue ? 1 : 0) + (m.ApexHeight.HasValue ? 1 : 0);
            if (fixedCount > 1)
                throw new InputException(path, "expected at most one of speed, time and apexHeight, got " + fixedCount);
            bool high = false;
            if (m.Arc != null)
            {
                string arcPath = JsonPathText.Member(path, "arc");
                if (m.Arc != "low" && m.Arc != "high")
                    throw new InputException(arcPath, "expected \"low\" or \"high\", got \"" + m.Arc + "\"");
                if (!m.Speed.HasValue)
                    throw new InputException(arcPath, "only a fixed speed has two arcs (give speed, or leave arc out)");
                high = m.Arc == "high";
            }
            if (m.Speed.HasValue)
                target.Constraint = JumpConstraint.Speed(Range.Positive(m.Speed.Value, JsonPathText.Member(path, "speed")), high);
            else if (m.Time.HasValue)
                target.Constraint = JumpConstraint.FlightTime(Duration(m.Time.Value, JsonPathText.Member(path, "time")));
            else if (m.ApexHeight.HasValue)
                target.Constraint = JumpConstraint.ApexHeight(Range.Positive(m.ApexHeight.Value, JsonPathText.Member(path, "apexHeight")));
            else
                target.Constraint = JumpConstraint.MinimumSpeed();
            return target;
        }

        static float Duration(float seconds, string path)
        {
            Range.Check(seconds, path, 0f, PredictionLimits.MaxPredictionTime, "a duration (seconds)");
            if (seconds == 0f) throw new InputException(path, "expected a positive duration (seconds), got 0");
            return seconds;
        }
    }
}
