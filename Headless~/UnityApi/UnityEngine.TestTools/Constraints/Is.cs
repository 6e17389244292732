namespace UnityEngine.TestTools.Constraints
{
    // Unity Test Framework: Unity's overlay on NUnit's Is (use it as `using Is = UnityEngine.TestTools.Constraints.Is;`).
    public partial class Is : NUnit.Framework.Is
    {
        public static AllocatingGCMemoryConstraint AllocatingGCMemory() => new AllocatingGCMemoryConstraint();
    }
}
