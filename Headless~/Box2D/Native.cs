using System;
using System.Runtime.InteropServices;

namespace Touchdown.Box2D
{
    /// <summary>The shim's C functions (native/touchdown_box2d.h), one to one. Prefer the wrappers <see cref="B2World"/>, <see cref="B2Body"/>, <see cref="B2Fixture"/>, <see cref="B2Geometry"/>.</summary>
    public static class Native
    {
        const string k_Library = "touchdown_box2d";

#pragma warning disable CS1591 // one-to-one with the documented C header
        [DllImport(k_Library)] public static extern int td_version();
        [DllImport(k_Library)] public static extern IntPtr td_world_create(float gx, float gy);
        [DllImport(k_Library)] public static extern void td_world_destroy(IntPtr world);
        [DllImport(k_Library)] public static extern void td_world_set_gravity(IntPtr world, float gx, float gy);
        [DllImport(k_Library)] public static extern void td_world_set_continuous(IntPtr world, int on);
        [DllImport(k_Library)] public static extern void td_world_set_allow_sleeping(IntPtr world, int on);
        [DllImport(k_Library)] public static extern void td_world_set_presolve(IntPtr world, PreSolveFilter fn);
        [DllImport(k_Library)] public static extern void td_world_step(IntPtr world, float dt, int velocityIterations, int positionIterations);
        [DllImport(k_Library)] public static extern unsafe int td_world_events(IntPtr world, ContactEvent* output, int capacity);
        [DllImport(k_Library)] public static extern unsafe int td_world_raycast(IntPtr world, float x1, float y1, float x2, float y2, RayHit* output, int capacity);
        [DllImport(k_Library)] public static extern unsafe int td_world_query_aabb(IntPtr world, float lx, float ly, float ux, float uy, IntPtr* output, int capacity);
        [DllImport(k_Library)] public static extern int td_world_sweep(IntPtr world, in Proxy probe, in SweepInput input, out SweepHit hit);

        [DllImport(k_Library)] public static extern IntPtr td_body_create(IntPtr world, int type, float x, float y, float angle, long userId);
        [DllImport(k_Library)] public static extern void td_body_destroy(IntPtr body);
        [DllImport(k_Library)] public static extern void td_body_get(IntPtr body, out BodyState state);
        [DllImport(k_Library)] public static extern void td_body_set_transform(IntPtr body, float x, float y, float angle);
        [DllImport(k_Library)] public static extern void td_body_set_velocity(IntPtr body, float vx, float vy, float w);
        [DllImport(k_Library)] public static extern void td_body_set_params(IntPtr body, float gravityScale, float linearDamping, float angularDamping, int fixedRotation, int bullet);
        [DllImport(k_Library)] public static extern void td_body_set_type(IntPtr body, int type);
        [DllImport(k_Library)] public static extern void td_body_set_awake(IntPtr body, int awake);
        [DllImport(k_Library)] public static extern void td_body_set_enabled(IntPtr body, int enabled);
        [DllImport(k_Library)] public static extern void td_body_set_sleeping_allowed(IntPtr body, int allowed);
        [DllImport(k_Library)] public static extern void td_body_set_mass(IntPtr body, float mass, float localCx, float localCy, float inertia);
        [DllImport(k_Library)] public static extern void td_body_reset_mass(IntPtr body);
        [DllImport(k_Library)] public static extern long td_body_user(IntPtr body);

        [DllImport(k_Library)] public static extern IntPtr td_fixture_create(IntPtr body, ref FixtureDef def);
        [DllImport(k_Library)] public static extern void td_fixture_destroy(IntPtr fixture);
        [DllImport(k_Library)] public static extern void td_fixture_set_sensor(IntPtr fixture, int sensor);
        [DllImport(k_Library)] public static extern void td_fixture_set_filter(IntPtr fixture, ushort categoryBits, ushort maskBits, short groupIndex);
        [DllImport(k_Library)] public static extern void td_fixture_set_material(IntPtr fixture, float friction, float restitution, float restitutionThreshold);
        [DllImport(k_Library)] public static extern long td_fixture_user(IntPtr fixture);
        [DllImport(k_Library)] public static extern IntPtr td_fixture_body(IntPtr fixture);
        [DllImport(k_Library)] public static extern int td_fixture_child_count(IntPtr fixture);
        [DllImport(k_Library)] public static extern int td_fixture_proxy(IntPtr fixture, int child, out Proxy proxy);
        [DllImport(k_Library)] public static extern int td_fixture_touching(IntPtr fixtureA, IntPtr fixtureB);
        [DllImport(k_Library)] public static extern int td_body_touching(IntPtr bodyA, IntPtr bodyB);
        /// <summary>The fixture's touching contacts now (Begin = 1 when enabled); returns how many there are (may exceed capacity).</summary>
        [DllImport(k_Library)] public static extern unsafe int td_fixture_contacts(IntPtr fixture, ContactEvent* output, int capacity);

        [DllImport(k_Library)] public static extern int td_shape_cast(in Proxy a, in Transform xfA, in Proxy b, in Transform xfB, float translationX, float translationY, out CastOutput output);
        [DllImport(k_Library)] public static extern void td_distance(in Proxy a, in Transform xfA, in Proxy b, in Transform xfB, out DistanceOutput output);
        [DllImport(k_Library)] public static extern int td_time_of_impact(in Proxy a, in Sweep sweepA, in Proxy b, in Sweep sweepB, float tMax, out float t);
#pragma warning restore CS1591

        /// <summary>PreSolve filter: return 0 to disable the contact between the two fixtures (user ids) for this step.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate int PreSolveFilter(long userA, long userB, float normalX, float normalY, int pointCount);

#pragma warning disable CS1591 // field-for-field copies of the C structs
        [StructLayout(LayoutKind.Sequential)]
        public unsafe struct FixtureDef
        {
            public int Kind, Count;
            public float* Vertices;
            public float Radius, CenterX, CenterY;
            public int OneSided;
            public float Ghost0X, Ghost0Y, Ghost3X, Ghost3Y;
            public float Density, Friction, Restitution, RestitutionThreshold;
            public int IsSensor;
            public ushort CategoryBits, MaskBits;
            public short GroupIndex;
            public long UserId;
        }

        [StructLayout(LayoutKind.Sequential)]
        public struct BodyState
        {
            public float X, Y, Angle, Vx, Vy, W, Cx, Cy, Mass, Inertia;
            public int Awake, Type;
        }

        [StructLayout(LayoutKind.Sequential)]
        public struct ContactEvent
        {
            public int Begin, PointCount;
            public long UserA, UserB;
            public IntPtr FixtureA, FixtureB;
            public float NormalX, NormalY, P0x, P0y, P1x, P1y, Sep0, Sep1, Ax, Ay, Bx, By;
        }

        [StructLayout(LayoutKind.Sequential)]
        public struct RayHit
        {
            public IntPtr Fixture;
            public long UserId;
            public float Px, Py, Nx, Ny, Fraction;
        }

        [StructLayout(LayoutKind.Sequential)]
        public unsafe struct Proxy
        {
            public fixed float V[16];
            public int Count;
            public float Radius;
        }

        [StructLayout(LayoutKind.Sequential)]
        public struct Transform { public float X, Y, Angle; }

        [StructLayout(LayoutKind.Sequential)]
        public struct SweepInput
        {
            public float StartX, StartY, EndX, EndY, Inflation;
            public int Conservative;
            public ushort MaskBits, Reserved;
        }

        [StructLayout(LayoutKind.Sequential)]
        public struct SweepHit
        {
            public float Px, Py, Nx, Ny, Fraction;
            public int StartedInside;
            public long UserId;
            public IntPtr Fixture;
            public int Child, Reserved;
        }

        [StructLayout(LayoutKind.Sequential)]
        public struct CastOutput { public float Px, Py, Nx, Ny, Lambda; public int Iterations; }

        [StructLayout(LayoutKind.Sequential)]
        public struct DistanceOutput { public float Ax, Ay, Bx, By, Distance; public int Iterations; }

        [StructLayout(LayoutKind.Sequential)]
        public struct Sweep { public float LocalCx, LocalCy, C0x, C0y, Cx, Cy, A0, A, Alpha0; }
#pragma warning restore CS1591
    }
}
