using System;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>
    /// One scene built twice: in Box2D 2.4.1 (through the shim) and as a <see cref="ReferenceWorld"/> with the same geometry.
    /// Terrain is a static box (its polygon core is the reference shape; Box2D adds its 0.01 skin, the prediction its
    /// contact offset). The body has frozen rotation, no damping, no sleeping.
    /// </summary>
    public sealed class ConformanceScene
    {
        /// <summary>Unity's default fixed step (s).</summary>
        public const float Step = 0.02f;

        /// <summary>Gravity (m/s²).</summary>
        public static readonly Vector2 Gravity = new Vector2(0f, -9.81f);

        const long k_TerrainUser = 1;
        const long k_BodyUser = 100;

        /// <summary>The body shape.</summary>
        public BodyKind Body;

        /// <summary>Launch position and velocity.</summary>
        public Vector2 Position, Velocity;

        /// <summary>Body friction and bounciness.</summary>
        public float BodyFriction = 0.4f, BodyBounciness;

        /// <summary>Terrain friction and bounciness.</summary>
        public float TerrainFriction = 0.4f, TerrainBounciness;

        /// <summary>Terrain slope (degrees, counter-clockwise); the terrain box's top passes through the origin.</summary>
        public float SlopeDegrees;

        /// <summary>Terrain velocity (m/s): non-zero makes the terrain a Box2D kinematic body and a <see cref="TerrainMover"/>.</summary>
        public Vector2 TerrainVelocity;

        /// <summary>Terrain angular velocity (degrees per second) about the terrain box's centre; needs a circle body (see <see cref="MovingTerrainCaster{TStatic}"/>).</summary>
        public float TerrainAngularVelocity;

        /// <summary>Half extents of the terrain box (m); its top face passes through the origin.</summary>
        public Vector2 TerrainHalfSize = new Vector2(200f, 5f);

        /// <summary>False runs Box2D with continuous physics off (Unity's Discrete mode).</summary>
        public bool Continuous = true;

        /// <summary>
        /// Skin of the prediction: Box2D's 0.01 polygon radius of the terrain plus 0.01 of the body. Box2D's contact and TOI
        /// distances depend only on the sum of the two radii, so a round body of radius r is described as radius r − 0.01
        /// with its 0.01 share of the skin (how-it-works.md, "When the engine registers the contact"); a box carries its
        /// own 0.01 polygon radius.
        /// </summary>
        public float ContactOffset => 2f * B2ShapeDef.PolygonRadius;

        /// <summary>The probe matching the engine body, round bodies 0.01 smaller all round (see <see cref="ContactOffset"/>).</summary>
        public ProbeShape Probe => Body switch
        {
            BodyKind.Circle => ProbeShape.Circle(0.25f - B2ShapeDef.PolygonRadius),
            BodyKind.Capsule => ProbeShape.Capsule(new Vector2(0.5f, 1f) - new Vector2(2f * B2ShapeDef.PolygonRadius)),
            _ => ProbeShape.Box(new Vector2(0.5f, 0.5f)),
        };

        /// <summary>A readable one-liner for failure messages.</summary>
        public override string ToString() =>
            $"{Body} {(Continuous ? "continuous" : "discrete")} slope {SlopeDegrees}° terrain moving ({TerrainVelocity.X:F3}, {TerrainVelocity.Y:F3}) turning {TerrainAngularVelocity}°/s, half size ({TerrainHalfSize.X}, {TerrainHalfSize.Y}), from ({Position.X:F3}, {Position.Y:F3}) at ({Velocity.X:F3}, {Velocity.Y:F3}), " +
            $"body μ {BodyFriction:F3} e {BodyBounciness:F3}, terrain μ {TerrainFriction:F3} e {TerrainBounciness:F3}";

        void TerrainBox(out Vector2 center, out Vector2 half, out float radians)
        {
            radians = SlopeDegrees * (float)(Math.PI / 180.0);
            half = TerrainHalfSize;
            center = new Vector2(MathF.Sin(radians), -MathF.Cos(radians)) * half.Y; // top face through the origin
        }

        /// <summary>The reference world with the terrain.</summary>
        public ReferenceWorld BuildReference(out int terrainId)
        {
            TerrainBox(out Vector2 center, out Vector2 half, out float radians);
            var world = new ReferenceWorld();
            terrainId = world.AddBox(center, 2f * half, SlopeDegrees);
            return world;
        }

        /// <summary>Runs Box2D for <paramref name="steps"/> steps.</summary>
        public EngineRecord RunEngine(int steps)
        {
            using var world = new B2World(Gravity);
            world.SetContinuous(Continuous);
            world.SetAllowSleeping(false);
            TerrainBox(out Vector2 center, out Vector2 half, out float radians);
            bool moving = TerrainVelocity != Vector2.Zero || TerrainAngularVelocity != 0f;
            B2Body ground = world.CreateBody(moving ? B2BodyType.Kinematic : B2BodyType.Static, center, radians);
            if (moving)
                ground.SetVelocity(TerrainVelocity, TerrainAngularVelocity * (float)(Math.PI / 180.0));
            var box = B2ShapeDef.Box(half);
            box.Friction = TerrainFriction;
            box.Restitution = TerrainBounciness;
            box.UserId = k_TerrainUser;
            ground.CreateFixture(box);

            B2Body body = world.CreateBody(B2BodyType.Dynamic, Position);
            body.SetParameters(1f, 0f, 0f, fixedRotation: true);
            B2ShapeDef shape = Body switch
            {
                BodyKind.Circle => B2ShapeDef.Circle(Vector2.Zero, 0.25f),
                // Box2D 2.4 has no capsule: a rounded thin rhombus (skin = the capsule radius, core 0.5 tall and 0.003 wide)
                // has the capsule's outline to 1.5 mm and, like a capsule, one manifold point on a face below it.
                BodyKind.Capsule => B2ShapeDef.Polygon(new[]
                {
                    new Vector2(0f, -0.25f), new Vector2(0.0015f, 0f), new Vector2(0f, 0.25f), new Vector2(-0.0015f, 0f),
                }, 0.25f),
                _ => B2ShapeDef.Box(new Vector2(0.25f, 0.25f)),
            };
            shape.Friction = BodyFriction;
            shape.Restitution = BodyBounciness;
            shape.UserId = k_BodyUser;
            if (body.CreateFixture(shape).IsNull)
                throw new InvalidOperationException("Box2D rejected the body shape.");
            body.SetVelocity(Velocity);

            var record = new EngineRecord();
            record.Positions.Add(body.Position);
            record.Velocities.Add(body.LinearVelocity);
            for (int i = 1; i <= steps; i++)
            {
                world.Step(Step);
                foreach (Native.ContactEvent e in world.Events)
                {
                    if (e.Begin == 0 || (e.UserA != k_TerrainUser && e.UserB != k_TerrainUser))
                        continue;
                    var normal = new Vector2(e.NormalX, e.NormalY);
                    if (e.UserA != k_TerrainUser)
                        normal = -normal; // Box2D's normal points from A to B
                    Vector2 point = new Vector2(e.P0x, e.P0y);
                    if (e.PointCount == 2)
                        point = 0.5f * (point + new Vector2(e.P1x, e.P1y));
                    Vector2 origin = e.UserA == k_BodyUser ? new Vector2(e.Ax, e.Ay) : new Vector2(e.Bx, e.By);
                    record.Contacts.Add(new EngineContact(i, origin, point, normal));
                }
                record.Positions.Add(body.Position);
                record.Velocities.Add(body.LinearVelocity);
            }
            return record;
        }

        /// <summary>Predicts the contact sequence with the core.</summary>
        public BounceResult Predict(Span<BounceContact> contacts, int maxContacts, float maxTime)
        {
            ReferenceWorld world = BuildReference(out int terrainId);
            var byId = new SurfaceMaterial[terrainId + 1];
            byId[terrainId] = new SurfaceMaterial(TerrainFriction, TerrainBounciness);
            var materials = new SurfaceMaterialTable(byId, SurfaceMaterial.Default);
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = Step;
            settings.ContactOffset = ContactOffset;
            settings.CollisionDetection = Continuous ? CollisionDetection.Continuous : CollisionDetection.Discrete;
            settings.MaxTime = maxTime;
            settings.MaxSteps = 100_000;
            var bounce = BounceSettings.Default;
            bounce.MaxContacts = maxContacts;
            bounce.BodyMaterial = new SurfaceMaterial(BodyFriction, BodyBounciness);
            var launch = new LaunchState(Position, Velocity, Gravity);
            if (TerrainVelocity == Vector2.Zero && TerrainAngularVelocity == 0f)
            {
                var still = new ReferenceCaster(world, Probe);
                return BounceSolver.Predict(launch, settings, bounce, ref still, ref materials, contacts);
            }
            TerrainBox(out Vector2 pivot, out _, out _); // a Box2D kinematic body turns about its origin
            var mover = new TerrainMover(world, TerrainVelocity, TerrainAngularVelocity, pivot);
            var caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(new ReferenceWorld(), Probe), Probe, new[] { mover });
            var motion = caster;
            return BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, ref motion, contacts);
        }
    }
}
