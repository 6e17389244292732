using System;
using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// What every Physics2D caster shares: the physics scene, one <see cref="ContactFilter2D"/>, one preallocated
    /// <see cref="RaycastHit2D"/> buffer, the body whose own colliders are skipped, and the log that maps a
    /// <see cref="CastHit.SurfaceId"/> back to its Collider2D. Build one per predictor and reuse it; <see cref="Begin"/>
    /// before each prediction. Queries never change global physics settings.
    /// </summary>
    /// <remarks>
    /// Hit rules (see <see cref="SweepQuery"/>): own colliders and (unless enabled) triggers are always skipped. An exact sweep also
    /// skips hits whose normal does not oppose the motion, hits on the pass-through side of a one-way PlatformEffector2D, and
    /// surfaces the probe starts inside but is leaving; a conservative sweep reports any other hit. The fraction is
    /// <c>hit.distance / segment length</c>; the body position at contact comes from <c>hit.centroid</c>.
    /// </remarks>
    internal sealed partial class PhysicsCastContext
    {
        /// <summary>Default size of the hit buffer: the most colliders one query can report.</summary>
        public const int DefaultHitCapacity = 16;

        /// <summary>
        /// How many of the latest hits <see cref="FindCollider"/> can map back. The reported hit comes from the prediction's last
        /// exact cast, after which at most the other shapes of the same collider-caster sweep are logged (≤ 7), so a log far
        /// larger than that always still holds it.
        /// </summary>
        public const int SurfaceLogCapacity = 2 * PredictionLimits.MaxRefinementCasts + 2;

        const float k_MinSweepLength = 1e-6f;       // world units; shorter sweeps cannot move into anything
        const float k_MinSeparation = 1e-5f;        // world units; closer than this the centre counts as inside
        const float k_FaceProbeReach = 0.25f;       // world units; first distance a point inside is pushed out to find a face
        const float k_MaxFaceProbeReach = 4096f;    // world units; colliders larger than this are not probed further

        readonly RaycastHit2D[] m_Hits;
        readonly Collider2D[] m_Overlaps;
        readonly Collider2D[] m_SurfaceLog = new Collider2D[SurfaceLogCapacity];
        int m_LoggedHits;
        // The contact record: the surface id and collider of every contact of a bounce sequence, in order (ids increase), so a
        // contact keeps its collider after the ring above has moved on. Sized for what the gizmo and the renderer draw; grows
        // only when a caller asks for more contacts than ever before (ReserveContacts).
        int[] m_ContactIds = new int[LandingPredictor.MaxDrawnBounces + 1];
        Collider2D[] m_ContactColliders = new Collider2D[LandingPredictor.MaxDrawnBounces + 1];
        int m_ContactCount;
        PhysicsScene2D m_Scene;
        ContactFilter2D m_Filter;
        Rigidbody2D m_IgnoredBody;
        Transform m_IgnoredHierarchy;
        bool m_HasIgnoredBody;
        bool m_HasIgnoredHierarchy;
        int m_BodyLayer;
        bool m_OneWayPlatforms;
        bool m_SeesStartOverlaps;

        /// <summary>Creates a context with a hit buffer of <paramref name="hitCapacity"/> entries (allocated here, once).</summary>
        /// <param name="hitCapacity">Most hits one query can report; values below 1 give 1. Unity sorts hits by distance, so a full buffer drops the farthest.</param>
        public PhysicsCastContext(int hitCapacity = DefaultHitCapacity)
        {
            int capacity = Math.Max(1, hitCapacity); // like its neighbours, never throws on bad input
            m_Hits = new RaycastHit2D[capacity];
            m_Overlaps = new Collider2D[capacity];
        }

        /// <summary>Entries in the preallocated hit buffer.</summary>
        public int HitCapacity => m_Hits.Length;

        /// <summary>The filter the casts use (built by <see cref="CreateFilter"/> in <see cref="Begin"/>).</summary>
        public ContactFilter2D Filter => m_Filter;

        /// <summary>
        /// A filter built field by field (never <c>NoFilter()</c>, obsolete from Unity 6000.2): the given layers, triggers only when
        /// asked, no depth or normal-angle filtering (the casters judge normals against the motion themselves).
        /// </summary>
        /// <param name="layers">Layers that can be hit.</param>
        /// <param name="includeTriggers">True to report trigger colliders too.</param>
        /// <returns>The filter.</returns>
        public static ContactFilter2D CreateFilter(LayerMask layers, bool includeTriggers) => new ContactFilter2D
        {
            useTriggers = includeTriggers,
            useLayerMask = true,
            layerMask = layers,
            useDepth = false,
            useOutsideDepth = false,
            minDepth = float.NegativeInfinity,
            maxDepth = float.PositiveInfinity,
            useNormalAngle = false,
            useOutsideNormalAngle = false,
            minNormalAngle = 0f,
            maxNormalAngle = ContactFilter2D.NormalAngleUpperLimit,
        };

        /// <summary>Prepares the context for one prediction and clears the surface log. Never throws.</summary>
        /// <param name="scene">The physics scene to query (the body's, so local physics scenes work).</param>
        /// <param name="layers">Layers that can be hit.</param>
        /// <param name="includeTriggers">True to report trigger colliders.</param>
        /// <param name="oneWayPlatforms">True to let one-way PlatformEffector2D surfaces be passed from their open side.</param>
        /// <param name="ignoredBody">Colliders attached to this body are skipped; may be null.</param>
        /// <param name="ignoredHierarchy">Colliders on this transform or its children are skipped; may be null.</param>
        /// <param name="bodyLayer">The moving body's layer, checked against an effector's collider mask.</param>
        public void Begin(PhysicsScene2D scene, LayerMask layers, bool includeTriggers, bool oneWayPlatforms,
            Rigidbody2D ignoredBody, Transform ignoredHierarchy, int bodyLayer)
        {
            m_Scene = scene;
            m_Filter = CreateFilter(layers, includeTriggers);
            m_OneWayPlatforms = oneWayPlatforms;
            m_IgnoredBody = ignoredBody;
            m_IgnoredHierarchy = ignoredHierarchy;
            m_HasIgnoredBody = ignoredBody != null;
            m_HasIgnoredHierarchy = ignoredHierarchy != null;
            m_BodyLayer = bodyLayer;
            m_LoggedHits = 0;
            Array.Clear(m_ContactColliders, 0, m_ContactCount); // hold no references from an earlier prediction
            m_ContactCount = 0;
            m_SeesStartOverlaps = Physics2D.queriesStartInColliders; // read, never written
            ResetMotion();

        }

        /// <summary>The collider behind a <see cref="CastHit.SurfaceId"/> reported since the last <see cref="Begin"/>.</summary>
        /// <param name="surfaceId">An id from a hit or a <see cref="LandingResult"/>.</param>
        /// <returns>
        /// The collider, or null for 0, an unknown id or one older than the last <see cref="SurfaceLogCapacity"/> hits that is
        /// not a contact recorded by <see cref="RecordContact"/>.
        /// </returns>
        public Collider2D FindCollider(int surfaceId)
        {
            if (surfaceId <= 0 || surfaceId > m_LoggedHits)
                return null;
            if (m_LoggedHits - surfaceId < SurfaceLogCapacity)
                return m_SurfaceLog[(surfaceId - 1) % SurfaceLogCapacity];
            int index = Array.BinarySearch(m_ContactIds, 0, m_ContactCount, surfaceId);
            return index >= 0 ? m_ContactColliders[index] : null;
        }

        /// <summary>
        /// Makes room for <paramref name="contacts"/> contacts in the contact record (at most <see cref="BounceSettings.MaxContactsLimit"/>);
        /// allocates only when more are asked for than ever before.
        /// </summary>
        /// <param name="contacts">Contacts the next bounce sequence can write.</param>
        internal void ReserveContacts(int contacts)
        {
            int needed = Math.Min(contacts, BounceSettings.MaxContactsLimit);
            if (needed <= m_ContactIds.Length)
                return;
            Array.Resize(ref m_ContactIds, needed);
            Array.Resize(ref m_ContactColliders, needed);
        }

        /// <summary>
        /// The collider of a contact's surface (as <see cref="FindCollider"/>), kept in the contact record until the next
        /// <see cref="Begin"/>: what a bounce sequence calls once per contact, when it looks up the contact's material.
        /// </summary>
        /// <param name="surfaceId">The contact's surface id, later than any recorded before.</param>
        /// <returns>The collider, or null.</returns>
        internal Collider2D RecordContact(int surfaceId)
        {
            Collider2D collider = FindCollider(surfaceId);
            bool later = m_ContactCount == 0 || surfaceId > m_ContactIds[m_ContactCount - 1];
            if (collider != null && later && m_ContactCount < m_ContactIds.Length)
            {
                m_ContactIds[m_ContactCount] = surfaceId;
                m_ContactColliders[m_ContactCount] = collider;
                m_ContactCount++;
            }
            return collider;
        }

        /// <summary>Sweeps <paramref name="shape"/> along <paramref name="query"/> and keeps the earliest qualifying hit.</summary>
        internal bool Sweep(in ProbeShape2D shape, in SweepQuery query, out CastHit hit)
        {
            hit = default;
            Vector2 centreStart = query.Start.ToUnity();
            Vector2 origin = centreStart + shape.Offset;
            Vector2 translation = query.Translation.ToUnity();
            float length = translation.magnitude;
            float inflation = query.Inflation;
            // Never hand Unity an infinite or NaN distance, nor a direction it cannot normalise.
            if (float.IsNaN(length) || float.IsInfinity(length) || !IsFinite(origin) || !(inflation >= 0f) || float.IsInfinity(inflation))
                return false;
            if (query.Conservative && !m_SeesStartOverlaps)
            {
                // With Physics2D.queriesStartInColliders off, Unity ignores every collider a cast starts in, so a miss cannot
                // prove a span clear: answer "maybe" and let the solver cast each step exactly (slower, never wrong).
                hit = new CastHit(query.Start, Vector2.up.ToNumerics(), query.Start, 0f, 0, false);
                return true;
            }
            // A (near) zero chord is swept a minimal distance instead: conservative sweeps may still carry a large inflation
            // (a block that returns to its start), and an exact one still reports a surface the resting probe is touching.
            bool stationary = length < k_MinSweepLength;
            Vector2 direction = length > 0f ? translation / length : Vector2.down;
            if (stationary)
                length = k_MinSweepLength;
            int count = shape.Cast(m_Scene, origin, direction, length, inflation, m_Filter, m_Hits);

            var best = new Candidate { Distance = float.PositiveInfinity };
            for (int i = 0; i < count; i++)
            {
                RaycastHit2D candidate = m_Hits[i];
                Consider(candidate.collider, candidate.distance, candidate.normal, candidate.point, candidate.centroid, query.Conservative,
                    origin, direction, stationary, ref best);
            }
            if (!query.Conservative && !m_SeesStartOverlaps)
            {
                // With Physics2D.queriesStartInColliders off a cast may hide what it starts in (Unity only says so for rays): an
                // overlap query, which that setting never affects, finds the surfaces the probe already touches.
                int overlaps = shape.Overlap(m_Scene, origin, inflation, m_Filter, m_Overlaps);
                for (int i = 0; i < overlaps; i++)
                {
                    Collider2D collider = m_Overlaps[i];
                    if (collider != null)
                        Consider(collider, 0f, -direction, collider.ClosestPoint(origin), origin, false, origin, direction, stationary, ref best);
                    m_Overlaps[i] = null; // hold no references between predictions
                }
            }
            if (best.Collider == null)
                return false;

            bool startedInside = best.Distance <= 0f;
            float fraction = startedInside ? 0f : Math.Min(1f, best.Distance / length);
            // centroid is the cast shape's centre at contact (the point itself for a plain ray): remove the offset to get the probe centre.
            Vector2 centre = startedInside ? centreStart : best.Centroid - shape.Offset;
            hit = new CastHit(best.Point.ToNumerics(), best.Normal.ToNumerics(), centre.ToNumerics(), fraction,
                Log(best.Collider), startedInside);
            return true;
        }

        // The nearest qualifying hit of one sweep so far.
        struct Candidate
        {
            public Collider2D Collider;
            public float Distance;
            public Vector2 Normal, Point, Centroid;
        }

        // Applies the hit rules to one reported collider (distance 0: the probe starts touching it) and keeps it when nearest.
        void Consider(Collider2D collider, float distance, Vector2 normal, Vector2 point, Vector2 centroid, bool conservative,
            Vector2 origin, Vector2 direction, bool stationary, ref Candidate best)
        {
            if (collider == null || IsOwn(collider) || (!m_Filter.useTriggers && collider.isTrigger) || RejectedByMotion(collider))
                return;
            if (!conservative)
            {
                if (distance <= 0f)
                {
                    if (!AcceptStartedInside(collider, origin, direction, stationary, ref normal, ref point))
                        return;
                }
                else if (stationary)
                    return; // a probe that does not move cannot reach what it does not already touch
                else if (Vector2.Dot(normal, direction) >= 0f || (m_OneWayPlatforms && PassesThrough(collider, normal)))
                    return;
            }
            if (distance < best.Distance)
                best = new Candidate { Collider = collider, Distance = distance, Normal = normal, Point = point, Centroid = centroid };
        }

        bool IsOwn(Collider2D collider)
        {
            if (m_HasIgnoredBody && collider.attachedRigidbody == m_IgnoredBody)
                return true;
            return m_HasIgnoredHierarchy && collider.transform.IsChildOf(m_IgnoredHierarchy);
        }

        // Unity reports a probe that starts overlapping with distance 0 and the normal = −direction, which cannot tell entering from
        // leaving. The direction from the collider's closest point to the shape centre can: moving along it means leaving. A centre
        // inside the collider (a ray's is the reported point) is put on the collider's nearest face.
        bool AcceptStartedInside(Collider2D collider, Vector2 centre, Vector2 direction, bool stationary, ref Vector2 normal, ref Vector2 point)
        {
            Vector2 closest = collider.ClosestPoint(centre);
            Vector2 away = centre - closest;
            float separation = away.magnitude;
            bool oneWay = m_OneWayPlatforms && IsOneWay(collider);
            if (!(separation > k_MinSeparation))
            {
                // Centre inside: Box2D separates a point from a polygon along the face it penetrates least. A one-way platform
                // swept from inside is being passed through (the engine keeps a contact it began disabled so); at a pose (a
                // stationary check: where a step left the body) that face's normal decides whether the body has landed in it.
                NearestFace(collider, centre, out Vector2 face, out Vector2 onFace);
                if (oneWay && (!stationary || PassesThrough(collider, face)))
                    return false;
                normal = face;
                point = onFace;
                return true;
            }
            Vector2 outward = away / separation;
            if ((!stationary && Vector2.Dot(outward, direction) >= 0f) || (oneWay && PassesThrough(collider, outward)))
                return false;
            normal = outward;
            return true;
        }

        // The face of the collider nearest to a point inside it, among the four faces square to the collider's transform (a
        // BoxCollider2D's, exactly): ClosestPoint from a point pushed out through each face gives its depth along that axis.
        static void NearestFace(Collider2D collider, Vector2 inside, out Vector2 normal, out Vector2 point)
        {
            Vector2 up = ((Vector2)collider.transform.up).normalized;
            if (!(up.sqrMagnitude > 0.5f))
                up = Vector2.up;
            normal = up;
            point = inside;
            float least = float.PositiveInfinity;
            for (int side = 0; side < 4; side++)
            {
                Vector2 axis = side == 0 ? up : side == 1 ? -up : side == 2 ? new Vector2(up.y, -up.x) : new Vector2(-up.y, up.x);
                float depth = DepthAlong(collider, inside, axis);
                if (depth < least)
                {
                    least = depth;
                    normal = axis;
                    point = inside + depth * axis;
                }
            }
        }

        // How far the collider's surface lies from an inside point along a unit axis (+∞ when it could not be left within the reach).
        static float DepthAlong(Collider2D collider, Vector2 inside, Vector2 axis)
        {
            for (float reach = k_FaceProbeReach; reach <= k_MaxFaceProbeReach; reach *= 2f)
            {
                Vector2 outside = inside + reach * axis;
                Vector2 surface = collider.ClosestPoint(outside);
                if ((outside - surface).sqrMagnitude > k_MinSeparation * k_MinSeparation)
                    return Math.Max(0f, Vector2.Dot(surface - inside, axis));
            }
            return float.PositiveInfinity;
        }

        bool PassesThrough(Collider2D collider, Vector2 normal) =>
            OneWayPlatformRule.Applies(collider, m_BodyLayer, out PlatformEffector2D effector) && OneWayPlatformRule.PassesThrough(effector, normal);

        bool IsOneWay(Collider2D collider) => OneWayPlatformRule.Applies(collider, m_BodyLayer, out _);

        int Log(Collider2D collider)
        {
            m_SurfaceLog[m_LoggedHits % SurfaceLogCapacity] = collider;
            m_LoggedHits++;
            return m_LoggedHits;
        }

        static bool IsFinite(Vector2 v) =>
            !float.IsNaN(v.x) && !float.IsInfinity(v.x) && !float.IsNaN(v.y) && !float.IsInfinity(v.y);
    }
}
