using NUnit.Framework.Constraints;

namespace UnityEngine.TestTools.Constraints
{
    // Unity Test Framework: lets `Is.Not.AllocatingGCMemory()` chain after NUnit's Not.
    public static partial class ConstraintExtensions
    {
        public static AllocatingGCMemoryConstraint AllocatingGCMemory(this ConstraintExpression chain)
        {
            var constraint = new AllocatingGCMemoryConstraint();
            chain.Append(constraint);
            return constraint;
        }
    }
}
