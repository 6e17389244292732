using System;

namespace UnityEngine
{
    // Scripting Reference: ContactFilter2D. NoFilter() is obsolete from 6000.2 (the static noFilter replaces it, absent before 6000.2),
    // so the Unity 6 surface marks it obsolete and does not declare noFilter: build the filter from its fields.
    [Serializable]
    public partial struct ContactFilter2D
    {
        public const float NormalAngleUpperLimit = 359.9999f;
        public bool useTriggers;
        public bool useLayerMask;
        public bool useDepth;
        public bool useOutsideDepth;
        public bool useNormalAngle;
        public bool useOutsideNormalAngle;
        public LayerMask layerMask;
        public float minDepth;
        public float maxDepth;
        public float minNormalAngle;
        public float maxNormalAngle;
#if UNITYAPI_6000
        [Obsolete("(stub) ContactFilter2D.NoFilter() is obsolete from Unity 6000.2; use ContactFilter2D.noFilter there, or set the fields.", false)]
#endif
        public ContactFilter2D NoFilter()
        {
            useTriggers = true;
            useLayerMask = false;
            layerMask = -1;
            useDepth = false;
            useOutsideDepth = false;
            minDepth = float.NegativeInfinity;
            maxDepth = float.PositiveInfinity;
            useNormalAngle = false;
            useOutsideNormalAngle = false;
            minNormalAngle = 0f;
            maxNormalAngle = NormalAngleUpperLimit;
            return this;
        }

        // Unity's legacy layer-mask overloads: triggers as Physics2D.queriesHitTriggers says, the layers, the depth range.
        internal static ContactFilter2D CreateLegacyFilter(int layerMask, float minDepth, float maxDepth) => new ContactFilter2D
        {
            useTriggers = Physics2D.queriesHitTriggers,
            useLayerMask = true,
            layerMask = layerMask,
            useDepth = minDepth > float.NegativeInfinity || maxDepth < float.PositiveInfinity,
            minDepth = minDepth,
            maxDepth = maxDepth,
            maxNormalAngle = NormalAngleUpperLimit,
        };

        // Whether a hit on this collider with this normal passes the filter (the depth is the collider transform's z).
        internal bool Accepts(Collider2D collider, Vector2 normal)
        {
            if (!useTriggers && collider.isTrigger)
                return false;
            if (useLayerMask && (layerMask.value & (1 << collider.gameObject.layer)) == 0)
                return false;
            if (useDepth)
            {
                float z = collider.transform.position.z;
                bool inside = z >= minDepth && z <= maxDepth;
                if (inside == useOutsideDepth)
                    return false;
            }
            if (useNormalAngle)
            {
                double angle = Math.Atan2(normal.y, normal.x) * (180.0 / Math.PI);
                if (angle < 0.0)
                    angle += 360.0;
                bool inside = angle >= minNormalAngle && angle <= maxNormalAngle;
                if (inside == useOutsideNormalAngle)
                    return false;
            }
            return true;
        }
    }
}
