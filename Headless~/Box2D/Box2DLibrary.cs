using System;

namespace Touchdown.Box2D
{
    /// <summary>Whether the native shim and Box2D could be loaded, and why not.</summary>
    public static class Box2DLibrary
    {
        static readonly Lazy<string> s_Problem = new Lazy<string>(Probe);

        /// <summary>True when the shim loads and reports Box2D 2.4 (2.4.1's own <c>b2_version</c> constant still reads 2.4.0).</summary>
        public static bool IsAvailable => s_Problem.Value == null;

        /// <summary>Why the shim is unavailable (one line), or null when it is available.</summary>
        public static string Problem => s_Problem.Value;

        /// <summary>The Box2D <c>b2_version</c> the shim was built against, as major·100 + minor·10 + revision, or 0. Debian's 2.4.1 reports 240: upstream did not bump the constant for 2.4.1.</summary>
        public static int Version => IsAvailable ? Native.td_version() : 0;

        /// <summary>
        /// For test fixtures: returns normally when Box2D is available; otherwise throws with the reason. With
        /// <c>TOUCHDOWN_BOX2D=off</c> the caller should mark its tests as not run instead (see <see cref="SkippedOnPurpose"/>).
        /// </summary>
        public static void Require()
        {
            if (!IsAvailable)
                throw new InvalidOperationException("Box2D 2.4.1 is required and could not be loaded: " + Problem);
        }

        /// <summary>True when the environment asks to build and test without Box2D (<c>TOUCHDOWN_BOX2D=off</c>).</summary>
        public static bool SkippedOnPurpose => Environment.GetEnvironmentVariable("TOUCHDOWN_BOX2D") == "off";

        static string Probe()
        {
            try
            {
                int version = Native.td_version();
                return version / 10 == 24 ? null : $"the shim reports Box2D {version}, expected 2.4 (Debian libbox2d-dev 2.4.1)";
            }
            catch (DllNotFoundException e)
            {
                return "libtouchdown_box2d.so was not found or could not load (" + e.Message.Split('\n')[0] + ")";
            }
            catch (EntryPointNotFoundException e)
            {
                return "libtouchdown_box2d.so is out of date (" + e.Message.Split('\n')[0] + ")";
            }
        }
    }
}
