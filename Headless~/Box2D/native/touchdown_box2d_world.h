// Internal to the shim (not part of the C ABI): the world handle behind every `void* world`, shared by the source files.
#pragma once
#include "touchdown_box2d.h"

#include <box2d/box2d.h>

#include <vector>

namespace td {

// Records BeginContact/EndContact in call order and forwards PreSolve to the caller's filter.
struct Listener final : b2ContactListener {
    std::vector<td_contact_event> events;
    td_presolve_fn presolve = nullptr;

    void Record(b2Contact* contact, int32_t begin) { events.push_back(Describe(contact, begin)); }

    static td_contact_event Describe(b2Contact* contact, int32_t begin) {
        td_contact_event e{};
        e.begin = begin;
        b2Fixture* a = contact->GetFixtureA();
        b2Fixture* b = contact->GetFixtureB();
        e.fixtureA = a;
        e.fixtureB = b;
        e.userA = static_cast<int64_t>(a->GetUserData().pointer);
        e.userB = static_cast<int64_t>(b->GetUserData().pointer);
        e.pointCount = contact->GetManifold()->pointCount;
        if (e.pointCount > 0) {
            b2WorldManifold m;
            contact->GetWorldManifold(&m);
            e.normalX = m.normal.x; e.normalY = m.normal.y;
            e.p0x = m.points[0].x; e.p0y = m.points[0].y; e.sep0 = m.separations[0];
            if (e.pointCount > 1) { e.p1x = m.points[1].x; e.p1y = m.points[1].y; e.sep1 = m.separations[1]; }
        }
        b2Vec2 pa = a->GetBody()->GetPosition(), pb = b->GetBody()->GetPosition();
        e.ax = pa.x; e.ay = pa.y; e.bx = pb.x; e.by = pb.y;
        return e;
    }

    void BeginContact(b2Contact* contact) override { Record(contact, 1); }
    void EndContact(b2Contact* contact) override { Record(contact, 0); }

    void PreSolve(b2Contact* contact, const b2Manifold*) override {
        if (presolve == nullptr) return;
        b2WorldManifold m;
        contact->GetWorldManifold(&m);
        int64_t ua = static_cast<int64_t>(contact->GetFixtureA()->GetUserData().pointer);
        int64_t ub = static_cast<int64_t>(contact->GetFixtureB()->GetUserData().pointer);
        if (presolve(ua, ub, m.normal.x, m.normal.y, contact->GetManifold()->pointCount) == 0) contact->SetEnabled(false);
    }
};

struct World {
    b2World world;
    Listener listener;
    explicit World(b2Vec2 g) : world(g) { world.SetContactListener(&listener); }
};

inline World* AsWorld(void* p) { return static_cast<World*>(p); }

} // namespace td
