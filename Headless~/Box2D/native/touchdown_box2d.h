// C ABI over Box2D 2.4.1 for the headless test suites (never shipped to Unity).
// Handles are opaque pointers; every struct is plain data with the layout mirrored in Native.cs.
#pragma once
#include <stdint.h>

#if defined(_WIN32)
#define TD_API extern "C" __declspec(dllexport)
#else
#define TD_API extern "C" __attribute__((visibility("default")))
#endif

enum td_shape_kind { TD_CIRCLE = 0, TD_POLYGON = 1, TD_EDGE = 2, TD_CHAIN = 3, TD_CHAIN_LOOP = 4 };

struct td_fixture_def {
    int32_t kind;          // td_shape_kind
    int32_t count;         // vertices in `vertices` (polygon 3..8, edge 2, chain >= 2, loop >= 3); circle: 0
    const float* vertices; // x0, y0, x1, y1, ... in body space
    float radius;          // circle radius, or polygon skin (Box2D's b2_polygonRadius is 0.01); edges and chains keep Box2D's
    float centerX, centerY;// circle centre in body space
    int32_t oneSided;      // edge only: one-sided with ghost vertices (ghost0, ghost3)
    float ghost0X, ghost0Y, ghost3X, ghost3Y;
    float density, friction, restitution, restitutionThreshold;
    int32_t isSensor;
    uint16_t categoryBits, maskBits;
    int16_t groupIndex;
    int64_t userId;
};

struct td_body_state {
    float x, y, angle;           // body origin and angle (radians)
    float vx, vy, w;             // linear velocity of the centre of mass, angular velocity
    float cx, cy;                // world centre of mass
    float mass, inertia;
    int32_t awake, type;
};

// A contact that began or ended during the last td_world_step, in the order Box2D reported them.
struct td_contact_event {
    int32_t begin;               // 1 BeginContact, 0 EndContact
    int32_t pointCount;          // manifold points at the callback
    int64_t userA, userB;        // fixture user ids
    void* fixtureA; void* fixtureB;
    float normalX, normalY;      // world manifold normal, from A to B
    float p0x, p0y, p1x, p1y;    // world manifold points
    float sep0, sep1;            // separations of those points
    float ax, ay, bx, by;        // body origins of A and B at the callback
};

struct td_ray_hit {
    void* fixture; int64_t userId;
    float px, py, nx, ny, fraction;
};

// A convex proxy as b2DistanceProxy: up to 8 vertices and a radius.
struct td_proxy {
    float v[16];
    int32_t count;
    float radius;
};

struct td_transform { float x, y, angle; };

// One sweep of a convex probe through the world (td_world_sweep): its origin moves from start to end, unrotated.
struct td_sweep_input {
    float startX, startY, endX, endY; // world units
    float inflation;                  // added to the probe's radius (world units; a negative value counts as 0)
    int32_t conservative;             // 1: the contact no later than the first touch; 0: exact, advanced to core distance σ
    uint16_t maskBits;                // fixtures whose filter categoryBits share no bit with it are skipped
    uint16_t reserved;
};

// The first contact of a sweep: fixtures in order of fraction, then user id (lower first).
struct td_sweep_hit {
    float px, py;            // closest point on the fixture's core at the contact
    float nx, ny;            // unit normal from the fixture towards the probe
    float fraction;          // of the translation, in [0, 1]; 0 when startedInside
    int32_t startedInside;   // 1: within σ of the fixture's core at the start (see td_world_sweep)
    int64_t userId;          // the fixture's user id
    void* fixture;           // the fixture
    int32_t child;           // its child index (a chain's edge)
    int32_t reserved;
};

struct td_cast_output { float px, py, nx, ny, lambda; int32_t iterations; };

struct td_distance_output { float ax, ay, bx, by, distance; int32_t iterations; };

struct td_sweep { float localCx, localCy, c0x, c0y, cx, cy, a0, a, alpha0; };

// Called from PreSolve for every non-sensor contact; return 0 to disable the contact for this step.
typedef int32_t (*td_presolve_fn)(int64_t userA, int64_t userB, float normalX, float normalY, int32_t pointCount);

TD_API int32_t td_version(void);
TD_API void* td_world_create(float gx, float gy);
TD_API void td_world_destroy(void* world);
TD_API void td_world_set_gravity(void* world, float gx, float gy);
TD_API void td_world_set_continuous(void* world, int32_t on);
TD_API void td_world_set_allow_sleeping(void* world, int32_t on);
TD_API void td_world_set_presolve(void* world, td_presolve_fn fn);
TD_API void td_world_step(void* world, float dt, int32_t velocityIterations, int32_t positionIterations);
TD_API int32_t td_world_events(void* world, td_contact_event* out, int32_t capacity);
TD_API int32_t td_world_raycast(void* world, float x1, float y1, float x2, float y2, td_ray_hit* out, int32_t capacity);
// Every fixture whose broad-phase (fat) box overlaps the box, each once, in the order the tree first reports it; writes up
// to `capacity` and returns how many there are. Linear in the proxies found; no allocation once warm.
TD_API int32_t td_world_query_aabb(void* world, float lx, float ly, float ux, float uy, void** out, int32_t capacity);
// Sweeps `probe` (core points in probe space, at most 8, and its radius without inflation) through the world in one call:
// the broad phase over the swept box, then b2ShapeCast (probe radius + inflation) against each fixture child whose core
// box grown by the probe's reach the sweep enters, in order of entry, stopping once the next entry lies beyond the best
// contact. σ = max(0.01, probe radius + inflation) is the core distance at which the probe touches a skinned fixture. A
// probe that starts within σ of a core is reported at fraction 0 as started inside (an exact sweep only when it moves
// into it). Returns 1 with `out` filled on a hit, 0 otherwise (also for null or non-finite input). Not for a bare point
// probe (radius + inflation 0): use td_world_raycast. No allocation once warm; one thread_local buffer per thread.
TD_API int32_t td_world_sweep(void* world, const td_proxy* probe, const td_sweep_input* in, td_sweep_hit* out);

TD_API void* td_body_create(void* world, int32_t type, float x, float y, float angle, int64_t userId);
TD_API void td_body_destroy(void* body);
TD_API void td_body_get(void* body, td_body_state* out);
TD_API void td_body_set_transform(void* body, float x, float y, float angle);
TD_API void td_body_set_velocity(void* body, float vx, float vy, float w);
TD_API void td_body_set_params(void* body, float gravityScale, float linearDamping, float angularDamping,
                               int32_t fixedRotation, int32_t bullet);
TD_API void td_body_set_type(void* body, int32_t type);
TD_API void td_body_set_awake(void* body, int32_t awake);
TD_API void td_body_set_enabled(void* body, int32_t enabled);
TD_API void td_body_set_sleeping_allowed(void* body, int32_t allowed);
TD_API void td_body_set_mass(void* body, float mass, float localCx, float localCy, float inertia);
TD_API void td_body_reset_mass(void* body);
TD_API int64_t td_body_user(void* body);

TD_API void* td_fixture_create(void* body, const td_fixture_def* def);
TD_API void td_fixture_destroy(void* fixture);
TD_API void td_fixture_set_sensor(void* fixture, int32_t sensor);
TD_API void td_fixture_set_filter(void* fixture, uint16_t categoryBits, uint16_t maskBits, int16_t groupIndex);
TD_API void td_fixture_set_material(void* fixture, float friction, float restitution, float restitutionThreshold);
TD_API int64_t td_fixture_user(void* fixture);
TD_API void* td_fixture_body(void* fixture);
TD_API int32_t td_fixture_child_count(void* fixture);
TD_API int32_t td_fixture_proxy(void* fixture, int32_t child, td_proxy* out);
TD_API int32_t td_fixture_touching(void* fixtureA, void* fixtureB);
TD_API int32_t td_body_touching(void* bodyA, void* bodyB);
TD_API int32_t td_fixture_contacts(void* fixture, td_contact_event* out, int32_t capacity);

TD_API int32_t td_shape_cast(const td_proxy* a, const td_transform* xfA, const td_proxy* b, const td_transform* xfB,
                             float translationX, float translationY, td_cast_output* out);
TD_API void td_distance(const td_proxy* a, const td_transform* xfA, const td_proxy* b, const td_transform* xfB,
                        td_distance_output* out);
TD_API int32_t td_time_of_impact(const td_proxy* a, const td_sweep* sweepA, const td_proxy* b, const td_sweep* sweepB,
                                 float tMax, float* t);
