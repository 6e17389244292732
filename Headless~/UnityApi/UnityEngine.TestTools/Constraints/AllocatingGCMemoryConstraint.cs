using System;
using NUnit.Framework;
using NUnit.Framework.Constraints;

namespace UnityEngine.TestTools.Constraints
{
    // Unity Test Framework: passes when the delegate under test allocates GC memory (negate it to assert "no allocation").
    // Twin: runs the delegate once and compares GC.GetAllocatedBytesForCurrentThread before and after.
    public partial class AllocatingGCMemoryConstraint : Constraint
    {
        public override ConstraintResult ApplyTo<TActual>(TActual actual)
        {
            if (!(actual is TestDelegate code))
                throw new ArgumentException("AllocatingGCMemory needs a TestDelegate (a lambda).", nameof(actual));
            long before = GC.GetAllocatedBytesForCurrentThread();
            code();
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            return new ConstraintResult(this, allocated + " bytes allocated", allocated > 0);
        }

        public override string Description => "allocates GC memory";
    }
}
