using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The physics fixture of the engine comparisons, plus the one probe set-up they share: for each CastShape, the body's
    /// collider and the predictor's probe that describe the same shape (a ray at the foot of a circle body, a circle, a
    /// vertical capsule, a box, and the body's own capsule for AttachedColliders).
    /// </summary>
    public abstract class ProbeFixture : PhysicsWorldFixture
    {
        /// <summary>Gives <paramref name="predictor"/>'s body the collider for <paramref name="shape"/> and sets the probe to match it.</summary>
        protected static void AddProbe(LandingPredictor predictor, CastShape shape)
        {
            predictor.CastShape = shape;
            switch (shape)
            {
                case CastShape.Ray: // the foot of a circle body: meets flat ground when the circle does
                    AddCircle(predictor, 0.5f);
                    predictor.ProbeOffset = new Vector2(0f, -0.5f);
                    return;
                case CastShape.Circle:
                    AddCircle(predictor, 0.4f);
                    predictor.ProbeRadius = 0.4f;
                    return;
                case CastShape.Capsule:
                    AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                    predictor.ProbeSize = new Vector2(0.6f, 1.8f);
                    predictor.CapsuleDirection = CapsuleDirection2D.Vertical;
                    return;
                case CastShape.Box:
                    BoxCollider2D box = predictor.gameObject.AddComponent<BoxCollider2D>();
                    box.size = new Vector2(0.8f, 1f);
                    predictor.ProbeSize = box.size;
                    return;
                default: // AttachedColliders
                    AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                    return;
            }
        }
    }
}
