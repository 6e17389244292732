using System;
using System.Collections.Generic;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown
{
    // The script API: predictions, the cached result, time to land and the events. Everything here is allocation-free per call
    // (the one exception: an arc buffer larger than any before grows the internal path buffer once).
    public sealed partial class LandingPredictor
    {
        readonly PhysicsCastContext m_Context = new PhysicsCastContext();
        readonly Collider2D[] m_Colliders = new Collider2D[MaxAttachedColliders];
        readonly List<Collider2D> m_OwnColliders = new List<Collider2D>(MaxAttachedColliders);
        readonly ProbeShape2D[] m_Shapes = new ProbeShape2D[MaxAttachedColliders];
        NVector2[] m_Path = new NVector2[0];
        Rigidbody2D m_Body;
        LandingPrediction m_LastPrediction;
        double m_LastStateTime;
        bool m_ImminentArmed = true;

        /// <summary>
        /// Raised after every body prediction (<see cref="TryPredictLanding(out LandingPrediction)"/>, also from FixedUpdate) whose
        /// status is <see cref="LandingStatus.Landed"/>. Hypothetical predictions (explicit launch) never raise it.
        /// </summary>
        public event Action<LandingPrediction> LandingPredicted;

        /// <summary>
        /// Raised once per flight, by the first body prediction whose time to land is at most <see cref="ImminentLeadTime"/>.
        /// Re-armed when the body is found in contact (<see cref="LandingStatus.StartedInside"/>) or a prediction sees the landing
        /// more than <see cref="ImminentLeadTime"/> + <see cref="ImminentRearmMargin"/> seconds away (a new flight after a wall hit).
        /// </summary>
        public event Action<LandingPrediction> LandingImminent;

        /// <summary>The latest body prediction (explicit-launch predictions do not replace it); <c>default</c>, status None, before the first.</summary>
        public LandingPrediction LastPrediction => m_LastPrediction;

        /// <summary>The Rigidbody2D on this GameObject, or null (then only the explicit-launch overloads can predict).</summary>
        public Rigidbody2D Body
        {
            get
            {
                if (m_Body == null)
                    TryGetComponent(out m_Body);
                return m_Body;
            }
        }

        /// <summary>
        /// Seconds from now until the <see cref="LastPrediction"/> touches down, on the physics clock: its <see cref="LandingPrediction.Time"/>
        /// minus the time elapsed since the state it read (a prediction in FixedUpdate reads the state before that step; one made
        /// later reads the state after the last step). Accurate to one physics step against what is rendered, and meant for
        /// <c>SimulationMode2D.FixedUpdate</c>. 0 when the body is in contact (or the landing is due), +∞ when no landing is predicted.
        /// </summary>
        public float TimeToLand
        {
            get
            {
                switch (m_LastPrediction.Status)
                {
                    case LandingStatus.Landed:
                        double now = Time.inFixedTimeStep ? Time.fixedTimeAsDouble : Time.timeAsDouble;
                        double remaining = m_LastPrediction.Time - (now - m_LastStateTime);
                        return remaining > 0.0 ? (float)remaining : 0f;
                    case LandingStatus.StartedInside:
                        return 0f;
                    default:
                        return float.PositiveInfinity;
                }
            }
        }

        /// <summary>
        /// The core settings this component predicts with, read now: the serialized fields plus <c>Time.fixedDeltaTime</c>,
        /// <c>Physics2D.defaultContactOffset</c>, <c>Physics2D.maxTranslationSpeed</c> and the Rigidbody2D's
        /// <c>collisionDetectionMode</c> (Discrete, Unity's default, without a Rigidbody2D); for bounces also
        /// <c>Physics2D.bounceThreshold</c> and the body's material (its first enabled non-trigger collider's
        /// <c>sharedMaterial</c>, else the Rigidbody2D's). <see cref="PredictionSettings.MaxContacts"/> keeps the core's default:
        /// <see cref="PredictBounces(Span{BounceContact}, int)"/> takes it as an argument. The one place fields map to the core.
        /// The contact skin is the pair's, as Box2D sums it: <c>defaultContactOffset</c> for the surface (polygon, box or edge),
        /// plus as much again for every probe but a ray: a box's polygon carries that skin, and circles and capsules are cast
        /// that much thinner (their radius is their whole size in Box2D; only the sum decides the contact, and so the
        /// time-of-impact target matches). A ray is a point with no skin of its own.
        /// </summary>
        public PredictionSettings Settings => WithBounceFields(FlightSettings(), Body);

        // Settings without the bounce fields (the core's defaults stay there): what a landing prediction and a jump plan use, so
        // a FixedUpdate prediction reads neither the body's colliders nor any material. The bounce path adds them (WithBounceFields).
        PredictionSettings FlightSettings()
        {
            PredictionSettings settings = PredictionSettings.Default;
            settings.Model = m_Settings.Model;
            Rigidbody2D body = Body;
            settings.CollisionDetection = body != null && body.collisionDetectionMode == CollisionDetectionMode2D.Continuous
                ? CollisionDetection.Continuous
                : CollisionDetection.Discrete;
            settings.FixedDeltaTime = Time.fixedDeltaTime;
            settings.TimeStep = m_Settings.TimeStep;
            settings.MaxSteps = m_Settings.MaxSteps;
            settings.MaxTime = m_Settings.MaxTime;
            settings.ContactOffset = (m_Settings.CastShape == CastShape.Ray ? 1f : 2f) * Physics2D.defaultContactOffset;
            settings.MaxTranslationSpeed = Physics2D.maxTranslationSpeed;
            settings.MaxGroundAngle = m_Settings.MaxGroundAngle;
            settings.TerminalSpeed = m_Settings.TerminalSpeed; // 0 = none, in the component and in the core
            settings.RiseGravityMultiplier = m_Settings.RiseGravityMultiplier;
            settings.FallGravityMultiplier = m_Settings.FallGravityMultiplier;
            return settings;
        }

        /// <summary>What is wrong with <see cref="Settings"/> now (for inspectors and setup checks); <see cref="SettingsProblem.None"/> when valid.</summary>
        /// <returns>The first problem found; predictions with invalid settings return <see cref="LandingStatus.InvalidSettings"/>.</returns>
        public SettingsProblem ValidateSettings() => Settings.Validate();

        /// <summary>
        /// Predicts the landing of the Rigidbody2D from its physics state now (its centre of mass, linear velocity, gravity scale and
        /// damping, <c>Physics2D.gravity</c>), updates <see cref="LastPrediction"/> and <see cref="LastPath"/> and raises the events.
        /// Never throws.
        /// </summary>
        /// <param name="prediction">The result; without a Rigidbody2D its status is <see cref="LandingStatus.InvalidLaunch"/> (or <see cref="LandingStatus.InvalidSettings"/> when the settings are invalid too).</param>
        /// <returns>True when a landing was found (<see cref="LandingStatus.Landed"/>).</returns>
        public bool TryPredictLanding(out LandingPrediction prediction)
        {
            var none = new NoExtraAcceleration();
            return TryPredictLanding(ref none, out prediction);
        }

        /// <summary>
        /// As <see cref="TryPredictLanding(out LandingPrediction)"/>, with your controller's own acceleration added to gravity at
        /// every fixed step (wind, a jet pack, a gravity zone; <see cref="IAccelerationHook"/>). The hook is a struct passed by
        /// <c>ref</c> and never boxed; it receives the seconds since the prediction started and the centre of mass's position and
        /// velocity at the start of each step (world units, the core's vector type). Fixed-step model only: with the analytic or
        /// paper model the status is <see cref="LandingStatus.InvalidSettings"/>. To predict with a hook every physics step, set
        /// <see cref="UpdateMode"/> to <see cref="PredictionUpdateMode.Manual"/> and call this from your FixedUpdate.
        /// </summary>
        /// <typeparam name="THook">Your acceleration hook, a struct.</typeparam>
        /// <param name="hook">The hook; the solver may call it once per step searched.</param>
        /// <param name="prediction">The result, as for the overload without a hook.</param>
        /// <returns>True when a landing was found.</returns>
        public bool TryPredictLanding<THook>(ref THook hook, out LandingPrediction prediction) where THook : struct, IAccelerationHook
        {
            Rigidbody2D body = Body;
            if (body == null)
            {
                prediction = Invalid();
                m_LastPathCount = 0;
            }
            else
            {
                Vector2 centre = body.worldCenterOfMass;
                Vector2 velocity = body.bodyType == RigidbodyType2D.Static ? Vector2.zero : body.GetLinearVelocity();
                LaunchState launch = LaunchFor(body, centre, velocity, body.bodyType == RigidbodyType2D.Static);
                PredictionSettings settings = FlightSettings();
                Vector3[] kept = KeptPathBuffer(settings);
                prediction = Run(launch, settings, ref hook, centre - body.position, body.rotation, centre, kept, out m_LastPathCount);
            }
            Record(prediction);
            return prediction.HasLanded;
        }

        /// <summary>
        /// "Where would I land if I were launched from here with this velocity?" Uses the body's gravity scale and damping (or plain
        /// gravity without a Rigidbody2D) and the current physics settings; changes neither <see cref="LastPrediction"/>,
        /// <see cref="LastPath"/> nor the events.
        /// </summary>
        /// <param name="launchPosition">Where the body's position (<c>Rigidbody2D.position</c>, or the transform's without a body) starts (world units).</param>
        /// <param name="launchVelocity">Launch velocity (world units per second).</param>
        /// <param name="prediction">The result; non-finite input gives <see cref="LandingStatus.InvalidLaunch"/>.</param>
        /// <returns>True when a landing was found.</returns>
        public bool TryPredictLanding(Vector2 launchPosition, Vector2 launchVelocity, out LandingPrediction prediction) =>
            TryPredictLanding(launchPosition, launchVelocity, out prediction, null, out _);

        /// <summary>As <see cref="TryPredictLanding(Vector2, Vector2, out LandingPrediction)"/>, and writes the path into <paramref name="arc"/>.</summary>
        /// <param name="launchPosition">Where the body's position starts (world units).</param>
        /// <param name="launchVelocity">Launch velocity (world units per second).</param>
        /// <param name="prediction">The result; <see cref="LandingPrediction.PathTruncated"/> tells whether <paramref name="arc"/> was too short for the whole path.</param>
        /// <param name="arc">
        /// Caller-owned buffer for the path of the body's position (z = this transform's z): the start, every step up to the contact,
        /// then the contact position. May be null.
        /// </param>
        /// <param name="arcCount">Points written.</param>
        /// <returns>True when a landing was found.</returns>
        public bool TryPredictLanding(Vector2 launchPosition, Vector2 launchVelocity, out LandingPrediction prediction, Vector3[] arc, out int arcCount)
        {
            var none = new NoExtraAcceleration();
            return TryPredictLanding(launchPosition, launchVelocity, ref none, out prediction, arc, out arcCount);
        }

        /// <summary>
        /// As <see cref="TryPredictLanding(Vector2, Vector2, out LandingPrediction, Vector3[], out int)"/>, with your controller's own
        /// acceleration (see <see cref="TryPredictLanding{THook}(ref THook, out LandingPrediction)"/>): an aimed jump through wind.
        /// </summary>
        /// <typeparam name="THook">Your acceleration hook, a struct.</typeparam>
        /// <param name="launchPosition">Where the body's position starts (world units).</param>
        /// <param name="launchVelocity">Launch velocity (world units per second).</param>
        /// <param name="hook">The hook; the solver may call it once per step searched.</param>
        /// <param name="prediction">The result.</param>
        /// <param name="arc">Caller-owned buffer for the path of the body's position; may be null.</param>
        /// <param name="arcCount">Points written.</param>
        /// <returns>True when a landing was found.</returns>
        public bool TryPredictLanding<THook>(Vector2 launchPosition, Vector2 launchVelocity, ref THook hook, out LandingPrediction prediction,
            Vector3[] arc, out int arcCount) where THook : struct, IAccelerationHook
        {
            Rigidbody2D body = Body;
            if (body != null)
            {
                Vector2 centre = body.worldCenterOfMass;
                Vector2 offset = centre - body.position;
                LaunchState launch = LaunchFor(body, launchPosition + offset, launchVelocity, false);
                prediction = Run(launch, FlightSettings(), ref hook, offset, body.rotation, centre, arc, out arcCount);
            }
            else
            {
                var launch = new LaunchState(launchPosition.ToNumerics(), launchVelocity.ToNumerics(), Physics2D.gravity.ToNumerics());
                prediction = Run(launch, FlightSettings(), ref hook, Vector2.zero, transform.eulerAngles.z, transform.position, arc, out arcCount);
            }
            return prediction.HasLanded;
        }

        // Box2D applies gravity and damping to dynamic bodies only. A kinematic body's controller is assumed to apply
        // Physics2D.gravity × gravityScale itself (and no damping); a static body does not move.
        static LaunchState LaunchFor(Rigidbody2D body, Vector2 centre, Vector2 velocity, bool frozen)
        {
            if (frozen)
                return new LaunchState(centre.ToNumerics(), NVector2.Zero, NVector2.Zero, 0f, 0f);
            float damping = body.bodyType == RigidbodyType2D.Dynamic ? body.GetLinearDamping() : 0f;
            return new LaunchState(centre.ToNumerics(), velocity.ToNumerics(), Physics2D.gravity.ToNumerics(), body.gravityScale, damping);
        }

        LandingPrediction Run<THook>(in LaunchState launch, in PredictionSettings settings, ref THook hook, Vector2 centerOfMassOffset,
            float rotation, Vector2 currentCentre, Vector3[] arc, out int arcCount) where THook : struct, IAccelerationHook
        {
            MovingPlatformCaster<BodyProbeCaster> caster = BeginProbe(centerOfMassOffset, rotation, currentCentre);
            Span<NVector2> path = PathBuffer(arc);
            LandingResult result = LandingSolver.Predict(launch, settings, ref caster, ref hook, path, out int count, out bool truncated);
            arcCount = CopyArc(path, count, arc, centerOfMassOffset);
            return m_Context.Predicted(result, centerOfMassOffset, truncated);
        }

        // The one place the probe setting picks what is cast, for predictions, bounce sequences and jump plans alike: the body's
        // attached colliders (gathered at the current centre of mass) or the serialized primitive, wrapped so moving platforms
        // are cast where they will be at each query's time. Opens the surface log (BeginCasts) first.
        MovingPlatformCaster<BodyProbeCaster> BeginProbe(Vector2 centerOfMassOffset, float rotation, Vector2 currentCentre)
        {
            BeginCasts();
            BodyProbeCaster probe = m_Settings.CastShape == CastShape.AttachedColliders
                ? BodyProbeCaster.OfColliders(new PhysicsColliderCaster(m_Context, m_Shapes, GatherShapes(currentCentre)))
                : BodyProbeCaster.OfPrimitive(new PhysicsShapeCaster(m_Context, PrimitiveShape(centerOfMassOffset, rotation)));
            return new MovingPlatformCaster<BodyProbeCaster>(probe, m_Context);
        }

        // Without a body there is no launch state: a NaN launch, which the core's own validation turns into InvalidLaunch, and a
        // caster over no physics scene, so nothing is cast. The landing and the bounce paths both start from it.
        static LaunchState NoBodyLaunch(out PhysicsShapeCaster caster)
        {
            caster = new PhysicsShapeCaster(null, ProbeShape2D.Ray(Vector2.zero));
            var nan = new NVector2(float.NaN, float.NaN);
            return new LaunchState(nan, nan, nan);
        }

        LandingPrediction Invalid()
        {
            LaunchState launch = NoBodyLaunch(out PhysicsShapeCaster caster);
            return new LandingPrediction(LandingSolver.Predict(launch, FlightSettings(), ref caster), null, Vector2.zero, false);
        }

        void Record(in LandingPrediction prediction)
        {
            m_LastPrediction = prediction;
            m_LastPathFixedTime = Time.fixedTimeAsDouble;
            // Inside FixedUpdate the body is still at the state before this step; afterwards it is one step past the last FixedUpdate.
            m_LastStateTime = Time.inFixedTimeStep ? Time.fixedTimeAsDouble : Time.fixedTimeAsDouble + Time.fixedDeltaTime;
            if (prediction.Status == LandingStatus.StartedInside)
            {
                m_ImminentArmed = true;
                return;
            }
            if (prediction.Status != LandingStatus.Landed)
                return;
            if (prediction.Time > m_Settings.ImminentLeadTime + ImminentRearmMargin)
                m_ImminentArmed = true;
            LandingPredicted?.Invoke(prediction);
            if (m_ImminentArmed && prediction.Time <= m_Settings.ImminentLeadTime)
            {
                m_ImminentArmed = false;
                LandingImminent?.Invoke(prediction);
            }
        }
    }
}
