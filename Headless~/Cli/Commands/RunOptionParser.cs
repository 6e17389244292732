using System.Globalization;

namespace Touchdown.Cli
{
    /// <summary>Validates the <c>--step</c> and <c>--max-steps</c> values against the core's limits.</summary>
    internal static class RunOptionParser
    {
        public static RunOptions Parse(string step, string maxSteps)
        {
            var options = new RunOptions();
            if (step != null)
            {
                if (!float.TryParse(step, NumberStyles.Float, CultureInfo.InvariantCulture, out float s)
                    || !FiniteMath.IsFinite(s) || s < PredictionLimits.MinTimeStep || s > PredictionLimits.MaxTimeStep)
                    throw new InputException("--step", "expected a time step in [" + Range.Format(PredictionLimits.MinTimeStep) + ", "
                        + Range.Format(PredictionLimits.MaxTimeStep) + "] seconds, got \"" + step + "\"");
                options.Step = s;
            }
            if (maxSteps != null)
            {
                if (!int.TryParse(maxSteps, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n)
                    || n < PredictionLimits.MinSteps || n > PredictionLimits.MaxSteps)
                    throw new InputException("--max-steps", "expected an integer in [" + Range.Format(PredictionLimits.MinSteps) + ", "
                        + Range.Format(PredictionLimits.MaxSteps) + "], got \"" + maxSteps + "\"");
                options.MaxSteps = n;
            }
            return options;
        }
    }
}
