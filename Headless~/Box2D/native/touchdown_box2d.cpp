// C ABI over Box2D 2.4.1: worlds, bodies, fixtures, contact events and the distance, shape-cast and TOI queries.
// Nothing here changes Box2D's behaviour: each call forwards to the library and copies plain data in or out.
#include "touchdown_box2d.h"
#include "touchdown_box2d_world.h"

#include <box2d/box2d.h>
#include <box2d/b2_time_of_impact.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using td::AsWorld;
using td::Listener;
using td::World;
b2Body* AsBody(void* p) { return static_cast<b2Body*>(p); }
b2Fixture* AsFixture(void* p) { return static_cast<b2Fixture*>(p); }

void ToProxy(const td_proxy* p, b2DistanceProxy* out, b2Vec2* storage) {
    int32 n = std::max(0, std::min(p->count, static_cast<int32_t>(b2_maxPolygonVertices)));
    for (int32 i = 0; i < n; ++i) storage[i].Set(p->v[2 * i], p->v[2 * i + 1]);
    out->Set(storage, n, p->radius);
}

b2Transform ToTransform(const td_transform* t) { return b2Transform(b2Vec2(t->x, t->y), b2Rot(t->angle)); }

b2Sweep ToSweep(const td_sweep* s) {
    b2Sweep w;
    w.localCenter.Set(s->localCx, s->localCy);
    w.c0.Set(s->c0x, s->c0y);
    w.c.Set(s->cx, s->cy);
    w.a0 = s->a0; w.a = s->a; w.alpha0 = s->alpha0;
    return w;
}

// Twice the largest triangle area spanned by the vertices: 0 for welded or collinear input, which b2PolygonShape::Set
// would silently replace with a unit box.
float LargestDoubleArea(const float* v, int32_t n) {
    float best = 0.0f;
    for (int32_t i = 0; i < n; ++i)
        for (int32_t j = i + 1; j < n; ++j)
            for (int32_t k = j + 1; k < n; ++k) {
                float ux = v[2 * j] - v[2 * i], uy = v[2 * j + 1] - v[2 * i + 1];
                float wx = v[2 * k] - v[2 * i], wy = v[2 * k + 1] - v[2 * i + 1];
                best = std::max(best, std::abs(ux * wy - uy * wx));
            }
    return best;
}

struct RayCollector final : b2RayCastCallback {
    std::vector<td_ray_hit> hits;
    float ReportFixture(b2Fixture* f, const b2Vec2& p, const b2Vec2& n, float fraction) override {
        hits.push_back(td_ray_hit{f, static_cast<int64_t>(f->GetUserData().pointer), p.x, p.y, n.x, n.y, fraction});
        return 1.0f; // keep going, unclipped: every hit is reported
    }
};

} // namespace

TD_API int32_t td_version(void) { return b2_version.major * 100 + b2_version.minor * 10 + b2_version.revision; }

TD_API void* td_world_create(float gx, float gy) { return new World(b2Vec2(gx, gy)); }
TD_API void td_world_destroy(void* world) { delete AsWorld(world); }
TD_API void td_world_set_gravity(void* world, float gx, float gy) { AsWorld(world)->world.SetGravity(b2Vec2(gx, gy)); }
TD_API void td_world_set_continuous(void* world, int32_t on) { AsWorld(world)->world.SetContinuousPhysics(on != 0); }
TD_API void td_world_set_allow_sleeping(void* world, int32_t on) { AsWorld(world)->world.SetAllowSleeping(on != 0); }
TD_API void td_world_set_presolve(void* world, td_presolve_fn fn) { AsWorld(world)->listener.presolve = fn; }

TD_API void td_world_step(void* world, float dt, int32_t velocityIterations, int32_t positionIterations) {
    World* w = AsWorld(world);
    w->listener.events.clear();
    w->world.Step(dt, velocityIterations, positionIterations);
}

TD_API int32_t td_world_events(void* world, td_contact_event* out, int32_t capacity) {
    const auto& events = AsWorld(world)->listener.events;
    int32_t n = std::min(capacity, static_cast<int32_t>(events.size()));
    for (int32_t i = 0; i < n; ++i) out[i] = events[i];
    return static_cast<int32_t>(events.size());
}

TD_API int32_t td_world_raycast(void* world, float x1, float y1, float x2, float y2, td_ray_hit* out, int32_t capacity) {
    RayCollector c;
    b2Vec2 a(x1, y1), b(x2, y2);
    if (b2DistanceSquared(a, b) > 0.0f) AsWorld(world)->world.RayCast(&c, a, b);
    std::stable_sort(c.hits.begin(), c.hits.end(),
                     [](const td_ray_hit& l, const td_ray_hit& r) { return l.fraction < r.fraction; });
    int32_t n = std::min(capacity, static_cast<int32_t>(c.hits.size()));
    for (int32_t i = 0; i < n; ++i) out[i] = c.hits[i];
    return static_cast<int32_t>(c.hits.size());
}

TD_API void* td_body_create(void* world, int32_t type, float x, float y, float angle, int64_t userId) {
    b2BodyDef def;
    def.type = static_cast<b2BodyType>(std::max(0, std::min(type, 2)));
    def.position.Set(x, y);
    def.angle = angle;
    def.userData.pointer = static_cast<uintptr_t>(userId);
    return AsWorld(world)->world.CreateBody(&def);
}

// A null handle (a body never created or already destroyed on the managed side) is ignored, never dereferenced.
TD_API void td_body_destroy(void* body) { if (body) AsBody(body)->GetWorld()->DestroyBody(AsBody(body)); }

TD_API void td_body_get(void* body, td_body_state* out) {
    b2Body* b = AsBody(body);
    if (!b) { *out = td_body_state{}; return; } // a null handle reads as a zero state
    b2Vec2 p = b->GetPosition(), v = b->GetLinearVelocity(), c = b->GetWorldCenter();
    *out = td_body_state{p.x, p.y, b->GetAngle(), v.x, v.y, b->GetAngularVelocity(), c.x, c.y,
                         b->GetMass(), b->GetInertia(), b->IsAwake() ? 1 : 0, static_cast<int32_t>(b->GetType())};
}

TD_API void td_body_set_transform(void* body, float x, float y, float angle) { AsBody(body)->SetTransform(b2Vec2(x, y), angle); }

TD_API void td_body_set_velocity(void* body, float vx, float vy, float w) {
    AsBody(body)->SetLinearVelocity(b2Vec2(vx, vy));
    AsBody(body)->SetAngularVelocity(w);
}

TD_API void td_body_set_params(void* body, float gravityScale, float linearDamping, float angularDamping,
                               int32_t fixedRotation, int32_t bullet) {
    b2Body* b = AsBody(body);
    b->SetGravityScale(gravityScale);
    b->SetLinearDamping(linearDamping);
    b->SetAngularDamping(angularDamping);
    b->SetFixedRotation(fixedRotation != 0);
    b->SetBullet(bullet != 0);
}

TD_API void td_body_set_type(void* body, int32_t type) { AsBody(body)->SetType(static_cast<b2BodyType>(std::max(0, std::min(type, 2)))); }
TD_API void td_body_set_awake(void* body, int32_t awake) { AsBody(body)->SetAwake(awake != 0); }
TD_API void td_body_set_enabled(void* body, int32_t enabled) { AsBody(body)->SetEnabled(enabled != 0); }
TD_API void td_body_set_sleeping_allowed(void* body, int32_t allowed) { AsBody(body)->SetSleepingAllowed(allowed != 0); }

TD_API void td_body_set_mass(void* body, float mass, float localCx, float localCy, float inertia) {
    b2MassData m;
    m.mass = mass;
    m.center.Set(localCx, localCy);
    m.I = inertia;
    AsBody(body)->SetMassData(&m);
}

TD_API void td_body_reset_mass(void* body) { AsBody(body)->ResetMassData(); }
TD_API int64_t td_body_user(void* body) { return static_cast<int64_t>(AsBody(body)->GetUserData().pointer); }

TD_API void* td_fixture_create(void* body, const td_fixture_def* def) {
    if (def == nullptr) return nullptr;
    const float* v = def->vertices;
    b2CircleShape circle;
    b2PolygonShape polygon;
    b2EdgeShape edge;
    b2ChainShape chain;
    b2Shape* shape = nullptr;
    switch (def->kind) {
    case TD_CIRCLE:
        if (!(def->radius > 0.0f)) return nullptr;
        circle.m_p.Set(def->centerX, def->centerY);
        circle.m_radius = def->radius;
        shape = &circle;
        break;
    case TD_POLYGON: {
        if (v == nullptr || def->count < 3 || def->count > b2_maxPolygonVertices) return nullptr;
        if (LargestDoubleArea(v, def->count) <= 0.25f * b2_linearSlop * b2_linearSlop) return nullptr;
        b2Vec2 points[b2_maxPolygonVertices];
        for (int32_t i = 0; i < def->count; ++i) points[i].Set(v[2 * i], v[2 * i + 1]);
        polygon.Set(points, def->count);
        if (def->radius >= 0.0f) polygon.m_radius = def->radius;
        shape = &polygon;
        break;
    }
    case TD_EDGE:
        if (v == nullptr || def->count != 2) return nullptr;
        if (def->oneSided)
            edge.SetOneSided(b2Vec2(def->ghost0X, def->ghost0Y), b2Vec2(v[0], v[1]), b2Vec2(v[2], v[3]),
                             b2Vec2(def->ghost3X, def->ghost3Y));
        else
            edge.SetTwoSided(b2Vec2(v[0], v[1]), b2Vec2(v[2], v[3]));
        shape = &edge;
        break;
    case TD_CHAIN:
    case TD_CHAIN_LOOP: {
        int32_t n = def->count;
        if (v == nullptr || n < (def->kind == TD_CHAIN ? 2 : 3)) return nullptr;
        std::vector<b2Vec2> points(static_cast<size_t>(n));
        for (int32_t i = 0; i < n; ++i) points[static_cast<size_t>(i)].Set(v[2 * i], v[2 * i + 1]);
        for (int32_t i = 1; i < n; ++i)
            if (b2DistanceSquared(points[static_cast<size_t>(i - 1)], points[static_cast<size_t>(i)]) <= b2_linearSlop * b2_linearSlop)
                return nullptr; // Box2D asserts on welded chain vertices
        if (def->kind == TD_CHAIN_LOOP) {
            chain.CreateLoop(points.data(), n);
        } else {
            b2Vec2 first = points.front(), last = points.back();
            b2Vec2 prev = def->oneSided ? b2Vec2(def->ghost0X, def->ghost0Y) : first + (first - points[1]);
            b2Vec2 next = def->oneSided ? b2Vec2(def->ghost3X, def->ghost3Y) : last + (last - points[static_cast<size_t>(n - 2)]);
            chain.CreateChain(points.data(), n, prev, next);
        }
        shape = &chain;
        break;
    }
    default:
        return nullptr;
    }
    b2FixtureDef fd;
    fd.shape = shape;
    fd.density = def->density;
    fd.friction = def->friction;
    fd.restitution = def->restitution;
    fd.restitutionThreshold = def->restitutionThreshold;
    fd.isSensor = def->isSensor != 0;
    fd.filter.categoryBits = def->categoryBits;
    fd.filter.maskBits = def->maskBits;
    fd.filter.groupIndex = def->groupIndex;
    fd.userData.pointer = static_cast<uintptr_t>(def->userId);
    return AsBody(body)->CreateFixture(&fd);
}

TD_API void td_fixture_destroy(void* fixture) { if (fixture) AsFixture(fixture)->GetBody()->DestroyFixture(AsFixture(fixture)); }
TD_API void td_fixture_set_sensor(void* fixture, int32_t sensor) { AsFixture(fixture)->SetSensor(sensor != 0); }

TD_API void td_fixture_set_filter(void* fixture, uint16_t categoryBits, uint16_t maskBits, int16_t groupIndex) {
    b2Filter f;
    f.categoryBits = categoryBits;
    f.maskBits = maskBits;
    f.groupIndex = groupIndex;
    AsFixture(fixture)->SetFilterData(f);
}

TD_API void td_fixture_set_material(void* fixture, float friction, float restitution, float restitutionThreshold) {
    b2Fixture* f = AsFixture(fixture);
    f->SetFriction(friction);
    f->SetRestitution(restitution);
    f->SetRestitutionThreshold(restitutionThreshold);
}

TD_API int64_t td_fixture_user(void* fixture) { return static_cast<int64_t>(AsFixture(fixture)->GetUserData().pointer); }
TD_API void* td_fixture_body(void* fixture) { return AsFixture(fixture)->GetBody(); }
TD_API int32_t td_fixture_child_count(void* fixture) { return AsFixture(fixture)->GetShape()->GetChildCount(); }

TD_API int32_t td_fixture_proxy(void* fixture, int32_t child, td_proxy* out) {
    const b2Shape* shape = AsFixture(fixture)->GetShape();
    if (child < 0 || child >= shape->GetChildCount()) return 0;
    b2DistanceProxy p;
    p.Set(shape, child);
    out->count = p.m_count;
    out->radius = p.m_radius;
    for (int32 i = 0; i < p.m_count; ++i) { out->v[2 * i] = p.m_vertices[i].x; out->v[2 * i + 1] = p.m_vertices[i].y; }
    return 1;
}

TD_API int32_t td_fixture_touching(void* fixtureA, void* fixtureB) {
    b2Fixture* a = AsFixture(fixtureA);
    b2Fixture* b = AsFixture(fixtureB);
    for (b2ContactEdge* e = a->GetBody()->GetContactList(); e != nullptr; e = e->next) {
        b2Contact* c = e->contact;
        bool pair = (c->GetFixtureA() == a && c->GetFixtureB() == b) || (c->GetFixtureA() == b && c->GetFixtureB() == a);
        if (pair && c->IsTouching()) return 1;
    }
    return 0;
}

TD_API int32_t td_body_touching(void* bodyA, void* bodyB) {
    for (b2ContactEdge* e = AsBody(bodyA)->GetContactList(); e != nullptr; e = e->next)
        if (e->other == AsBody(bodyB) && e->contact->IsTouching()) return 1;
    return 0;
}

TD_API int32_t td_shape_cast(const td_proxy* a, const td_transform* xfA, const td_proxy* b, const td_transform* xfB,
                             float translationX, float translationY, td_cast_output* out) {
    b2Vec2 va[b2_maxPolygonVertices], vb[b2_maxPolygonVertices];
    b2ShapeCastInput in;
    ToProxy(a, &in.proxyA, va);
    ToProxy(b, &in.proxyB, vb);
    in.transformA = ToTransform(xfA);
    in.transformB = ToTransform(xfB);
    in.translationB.Set(translationX, translationY);
    b2ShapeCastOutput o;
    bool hit = b2ShapeCast(&o, &in);
    *out = td_cast_output{o.point.x, o.point.y, o.normal.x, o.normal.y, o.lambda, o.iterations};
    return hit ? 1 : 0;
}

TD_API void td_distance(const td_proxy* a, const td_transform* xfA, const td_proxy* b, const td_transform* xfB,
                        td_distance_output* out) {
    b2Vec2 va[b2_maxPolygonVertices], vb[b2_maxPolygonVertices];
    b2DistanceInput in;
    ToProxy(a, &in.proxyA, va);
    ToProxy(b, &in.proxyB, vb);
    in.transformA = ToTransform(xfA);
    in.transformB = ToTransform(xfB);
    in.useRadii = true;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput o;
    b2Distance(&o, &cache, &in);
    *out = td_distance_output{o.pointA.x, o.pointA.y, o.pointB.x, o.pointB.y, o.distance, o.iterations};
}

TD_API int32_t td_time_of_impact(const td_proxy* a, const td_sweep* sweepA, const td_proxy* b, const td_sweep* sweepB,
                                 float tMax, float* t) {
    b2Vec2 va[b2_maxPolygonVertices], vb[b2_maxPolygonVertices];
    b2TOIInput in;
    ToProxy(a, &in.proxyA, va);
    ToProxy(b, &in.proxyB, vb);
    in.sweepA = ToSweep(sweepA);
    in.sweepB = ToSweep(sweepB);
    in.tMax = tMax;
    b2TOIOutput o;
    b2TimeOfImpact(&o, &in);
    *t = o.t;
    return static_cast<int32_t>(o.state);
}

// The touching contacts of one fixture now, described like contact events (begin = 1 if enabled, 0 if a PreSolve disabled it
// this step). Added for the Unity twin's Collider2D.GetContacts.
TD_API int32_t td_fixture_contacts(void* fixture, td_contact_event* out, int32_t capacity) {
    b2Fixture* f = AsFixture(fixture);
    int32_t n = 0;
    for (b2ContactEdge* e = f->GetBody()->GetContactList(); e != nullptr; e = e->next) {
        b2Contact* c = e->contact;
        if (!c->IsTouching() || (c->GetFixtureA() != f && c->GetFixtureB() != f)) continue;
        if (n < capacity) out[n] = Listener::Describe(c, c->IsEnabled() ? 1 : 0);
        ++n;
    }
    return n;
}
