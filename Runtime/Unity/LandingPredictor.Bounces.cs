using System;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown
{
    // The contact sequence: the first contact and the bounces after it, from the body's and the surfaces' PhysicsMaterial2D.
    public sealed partial class LandingPredictor
    {
        /// <summary>
        /// Predicts the body's contacts from its physics state now, past the first (<see cref="LandingSolver.PredictBounces{TCaster, TMaterials}(in LaunchState, in PredictionSettings, ref TCaster, ref TMaterials, Span{BounceContact})"/>): each with the fields
        /// of a landing prediction (positions of the centre of mass), how the engine resolves it and the velocity the body leaves
        /// with. Moving platforms are followed as in <see cref="TryPredictLanding(out LandingPrediction)"/> and contacts on them are
        /// solved on the velocity relative to the platform. Materials are read from the colliders hit (their <c>sharedMaterial</c>, else their Rigidbody2D's) and from this
        /// body (its first enabled non-trigger collider's material, else <see cref="Rigidbody2D"/>'s <c>sharedMaterial</c>); the bounce
        /// threshold is <c>Physics2D.bounceThreshold</c>. Changes neither <see cref="LastPrediction"/> nor the events; allocates
        /// nothing and never throws. <see cref="GetContactCollider"/> maps a contact back to its collider until the next prediction.
        /// </summary>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <param name="maxContacts">Contacts to find, in [1, 1000] (the range of <see cref="PredictionSettings.MaxContacts"/>); out of range gives <see cref="BounceStatus.InvalidSettings"/>.</param>
        /// <returns>Why the sequence stopped and how many contacts were written; without a Rigidbody2D, <see cref="BounceStatus.InvalidLaunch"/>.</returns>
        public BounceResult PredictBounces(Span<BounceContact> contacts, int maxContacts) => PredictBounces(contacts, maxContacts, null, out _);

        /// <summary>
        /// As <see cref="PredictBounces(Span{BounceContact}, int)"/>, and writes the path of the body's position through every
        /// contact into <paramref name="arc"/> (z = this transform's z): each flight's start, its steps and its touch (at
        /// <see cref="BounceContact.PathIndex"/>), then the next flight. What the gizmo and arc renderers draw through bounces.
        /// </summary>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <param name="maxContacts">Contacts to find, in [1, 1000] (the range of <see cref="PredictionSettings.MaxContacts"/>).</param>
        /// <param name="arc">Caller-owned buffer for the path; may be null. When <paramref name="arcCount"/> equals its length the path may be cut short.</param>
        /// <param name="arcCount">Points written.</param>
        /// <returns>Why the sequence stopped and how many contacts were written.</returns>
        public BounceResult PredictBounces(Span<BounceContact> contacts, int maxContacts, Vector3[] arc, out int arcCount)
        {
            arcCount = 0;
            Rigidbody2D body = Body;
            PredictionSettings settings = BounceSettingsFor(maxContacts);
            var materials = new ColliderMaterials(m_Context);
            if (body == null)
            {
                LaunchState invalid = NoBodyLaunch(out PhysicsShapeCaster none);
                return LandingSolver.PredictBounces(invalid, settings, ref none, ref materials, contacts);
            }

            Span<NVector2> path = PathBuffer(arc);
            Vector2 centre = body.worldCenterOfMass;
            Vector2 velocity = body.bodyType == RigidbodyType2D.Static ? Vector2.zero : body.GetLinearVelocity();
            LaunchState launch = LaunchFor(body, centre, velocity, body.bodyType == RigidbodyType2D.Static);
            BounceResult result = PredictBodyBounces(body, launch, centre, settings, ref materials, contacts, path, out int count);
            arcCount = CopyArc(path, count, arc, centre - body.position);
            return result;
        }

        /// <summary>
        /// "Where would I bounce if I were launched from here with this velocity?": as <see cref="PredictBounces(Span{BounceContact}, int, Vector3[], out int)"/>
        /// from a hypothetical launch of the Rigidbody2D (its gravity scale, damping and materials). What <see cref="LandingArcRenderer.AimedLaunch"/>
        /// and the Edit-mode gizmo draw through bounces. Changes neither <see cref="LastPrediction"/> nor the events; allocates nothing and never throws.
        /// </summary>
        /// <param name="launchPosition">Where the body's position (<c>Rigidbody2D.position</c>) starts (world units).</param>
        /// <param name="launchVelocity">Launch velocity (world units per second); non-finite gives <see cref="BounceStatus.InvalidLaunch"/>.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <param name="maxContacts">Contacts to find, in [1, 1000] (the range of <see cref="PredictionSettings.MaxContacts"/>).</param>
        /// <param name="arc">Caller-owned buffer for the path; may be null.</param>
        /// <param name="arcCount">Points written.</param>
        /// <returns>Why the sequence stopped and how many contacts were written; without a Rigidbody2D, <see cref="BounceStatus.InvalidLaunch"/>.</returns>
        public BounceResult PredictBounces(Vector2 launchPosition, Vector2 launchVelocity, Span<BounceContact> contacts, int maxContacts,
            Vector3[] arc, out int arcCount)
        {
            Rigidbody2D body = Body;
            if (body == null)
                return PredictBounces(contacts, maxContacts, arc, out arcCount); // the invalid launch, as without a body
            arcCount = 0;
            PredictionSettings settings = BounceSettingsFor(maxContacts);
            var materials = new ColliderMaterials(m_Context);
            Vector2 centre = body.worldCenterOfMass;
            Vector2 offset = centre - body.position;
            LaunchState launch = LaunchFor(body, launchPosition + offset, launchVelocity, false);
            Span<NVector2> path = PathBuffer(arc);
            BounceResult result = PredictBodyBounces(body, launch, centre, settings, ref materials, contacts, path, out int count);
            arcCount = CopyArc(path, count, arc, offset);
            return result;
        }

        // centre: where the body's centre of mass is now (its attached colliders are gathered there). Every contact the sequence
        // can write gets a slot in the context's contact record, so each keeps its collider however many hits come after it.
        BounceResult PredictBodyBounces(Rigidbody2D body, in LaunchState launch, Vector2 centre, in PredictionSettings settings,
            ref ColliderMaterials materials, Span<BounceContact> contacts, Span<NVector2> path, out int count)
        {
            MovingPlatformCaster<BodyProbeCaster> caster = BeginProbe(centre - body.position, body.rotation, centre);
            m_Context.ReserveContacts(Math.Min(contacts.Length, settings.MaxContacts));
            var motion = caster;
            return LandingSolver.PredictBounces(launch, settings, ref caster, ref materials, ref motion, contacts, path, out count, out _);
        }

        /// <summary>The collider a contact of the latest <see cref="PredictBounces(Span{BounceContact}, int)"/> touched; null once later predictions have replaced it.</summary>
        /// <param name="contact">A contact written by the latest <see cref="PredictBounces(Span{BounceContact}, int)"/>.</param>
        /// <returns>The Collider2D, or null.</returns>
        public Collider2D GetContactCollider(in BounceContact contact) => m_Context.FindCollider(contact.Contact.SurfaceId);

        /// <summary>
        /// A contact of the latest <see cref="PredictBounces(Span{BounceContact}, int)"/> as a landing prediction: its point, normal,
        /// time and surface, the collider touched (<see cref="GetContactCollider"/>) and the Rigidbody2D's centre-of-mass offset now.
        /// What the gizmo and <see cref="LandingArcRenderer"/> mark each contact with.
        /// </summary>
        /// <param name="contact">A contact written by the latest <see cref="PredictBounces(Span{BounceContact}, int)"/>.</param>
        /// <returns>The prediction of that touch.</returns>
        public LandingPrediction GetContactPrediction(in BounceContact contact)
        {
            Rigidbody2D body = Body;
            Vector2 offset = body != null ? body.worldCenterOfMass - body.position : Vector2.zero;
            return new LandingPrediction(contact.Contact, GetContactCollider(contact), offset);
        }

        // The settings of a bounce sequence: the flight settings, the bounce fields and the contacts asked for.
        PredictionSettings BounceSettingsFor(int maxContacts)
        {
            PredictionSettings settings = WithBounceFields(FlightSettings(), Body);
            settings.MaxContacts = maxContacts;
            return settings;
        }

        // The fields only a bounce sequence reads: Physics2D.bounceThreshold and the body's own material.
        PredictionSettings WithBounceFields(PredictionSettings settings, Rigidbody2D body)
        {
            settings.BounceThreshold = Rigidbody2DCompat.BounceThreshold();
            settings.BodyMaterial = BodyMaterial(body);
            return settings;
        }

        // The body's own material as Unity's physics uses it: that of its first enabled non-trigger collider, which is the
        // collider's sharedMaterial, else the Rigidbody2D's (Collider2D.sharedMaterial), else the defaults (ColliderMaterials.Of).
        // Without such a collider, the Rigidbody2D's.
        SurfaceMaterial BodyMaterial(Rigidbody2D body)
        {
            if (body == null)
                return SurfaceMaterial.Default;
            if (body.attachedColliderCount > 0 && body.attachedColliderCount <= MaxAttachedColliders)
            {
                int total = body.GetAttachedColliders(m_Colliders);
                for (int i = 0; i < total && i < MaxAttachedColliders; i++)
                {
                    Collider2D collider = m_Colliders[i];
                    if (collider != null && collider.enabled && !collider.isTrigger)
                        return ColliderMaterials.Of(collider);
                }
            }
            PhysicsMaterial2D material = body.sharedMaterial;
            return material == null ? SurfaceMaterial.Default : new SurfaceMaterial(material.friction, material.bounciness);
        }
    }
}
