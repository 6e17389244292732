using System;
using NUnit.Framework;

namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>
    /// Collects every comparison <see cref="SequenceCheck"/> makes and prints one summary when the run ends: contacts
    /// compared, how many the prediction resolves in the engine's own step, the worst step difference and the worst
    /// distances of the body at the contact and at the end of its step, and the worst velocity error as a share of the
    /// impact speed. A report only: the per-scene tests make the claims.
    /// </summary>
    [SetUpFixture]
    public sealed class SequenceReport
    {
        static readonly object s_Lock = new object();
        static int s_Contacts, s_SameStep, s_WorstStep;
        static float s_WorstPlace, s_WorstAfter, s_WorstVelocityShare;

        /// <summary>Records contact k of a scene: the step difference, the body's distance at the contact, and, when the steps agree, the errors after it.</summary>
        public static void Record(int stepDifference, float place, float after, float velocityShare)
        {
            lock (s_Lock)
            {
                s_Contacts++;
                s_WorstStep = Math.Max(s_WorstStep, Math.Abs(stepDifference));
                s_WorstPlace = Math.Max(s_WorstPlace, place);
                if (stepDifference != 0)
                    return;
                s_SameStep++;
                s_WorstAfter = Math.Max(s_WorstAfter, after);
                s_WorstVelocityShare = Math.Max(s_WorstVelocityShare, velocityShare);
            }
        }

        /// <summary>Prints the summary line.</summary>
        [OneTimeTearDown]
        public void Print()
        {
            if (s_Contacts == 0)
                return;
            TestContext.Progress.WriteLine(
                $"motion-conformance: contacts {s_Contacts}, same step {s_SameStep}/{s_Contacts}, worst step difference {s_WorstStep}, " +
                $"worst body distance at contact {100f * s_WorstPlace:F2} cm, worst position after {100f * s_WorstAfter:F2} cm, " +
                $"worst velocity after {100f * s_WorstVelocityShare:F2} % of the impact speed");
        }
    }
}
