using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>A scenario's contact sequence (<c>predictor.bounces</c> &gt; 0): the core's contacts and, for drawing, each later flight's path.</summary>
    internal sealed class BounceRun
    {
        public BounceResult Result;

        /// <summary>The contacts written, <see cref="BounceResult.Count"/> of them.</summary>
        public BounceContact[] Contacts;

        /// <summary>
        /// For drawing: the core's path after each contact that bounced, from that touch to the next one (or the end of the
        /// sequence); empty unless the path was kept.
        /// </summary>
        public List<Vector2[]> Legs = new List<Vector2[]>();
    }
}
