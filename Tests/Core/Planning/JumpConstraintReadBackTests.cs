using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>What a <see cref="JumpConstraint"/> holds fixed can be read back from the public API.</summary>
    public class JumpConstraintReadBackTests
    {
        [Test]
        public void EachFactory_ReportsWhatItFixes()
        {
            JumpConstraint none = JumpConstraint.MinimumSpeed(), speed = JumpConstraint.Speed(9f, true);
            JumpConstraint time = JumpConstraint.FlightTime(0.8f), apex = JumpConstraint.ApexHeight(2f);

            Assert.That(new[] { none.FixesSpeed, none.FixesFlightTime, none.FixesApexHeight }, Is.All.False);
            Assert.That(new[] { speed.FixesSpeed, speed.FixesFlightTime, speed.FixesApexHeight }, Is.EqualTo(new[] { true, false, false }));
            Assert.That(new[] { time.FixesSpeed, time.FixesFlightTime, time.FixesApexHeight }, Is.EqualTo(new[] { false, true, false }));
            Assert.That(new[] { apex.FixesSpeed, apex.FixesFlightTime, apex.FixesApexHeight }, Is.EqualTo(new[] { false, false, true }));
            Assert.That(speed.Value, Is.EqualTo(9f));
            Assert.That(speed.HighArc, Is.True);
            Assert.That(default(JumpConstraint).FixesSpeed, Is.False, "default is the minimum speed");
        }
    }
}
