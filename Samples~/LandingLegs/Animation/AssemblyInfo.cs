using System.Runtime.CompilerServices;

// The sample's EditMode tests (and their headless run, built under the same assembly name) check the internal helpers too.
[assembly: InternalsVisibleTo("Touchdown.Samples.LandingLegs.Tests")]
