// World queries that walk Box2D's broad phase directly: td_world_query_aabb and td_world_sweep. Neither allocates per
// call once its thread's buffers have grown to the largest query seen.
#include "touchdown_box2d.h"
#include "touchdown_box2d_world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace {

// A set of fixtures for one query at a time: open addressing with a generation stamp, so starting a new query costs
// nothing and the table keeps its size between queries.
class FixtureSet {
public:
    void Clear() {
        m_used = 0;
        if (++m_stamp != 0) return;
        for (Slot& s : m_slots) s = Slot{}; // the stamp wrapped: forget every slot
        m_stamp = 1;
    }

    // True when `key` was not yet in the set (it is now).
    bool Insert(const void* key) {
        if (2 * (m_used + 1) > m_slots.size()) Grow();
        size_t mask = m_slots.size() - 1;
        for (size_t h = Hash(key) & mask;; h = (h + 1) & mask) {
            Slot& s = m_slots[h];
            if (s.stamp != m_stamp) { s = Slot{key, m_stamp}; ++m_used; return true; }
            if (s.key == key) return false;
        }
    }

private:
    struct Slot { const void* key = nullptr; uint32_t stamp = 0; };
    std::vector<Slot> m_slots;
    size_t m_used = 0;
    uint32_t m_stamp = 1;

    static size_t Hash(const void* key) {
        uint64_t x = reinterpret_cast<uintptr_t>(key);
        x ^= x >> 33; x *= 0xff51afd7ed558ccdULL; x ^= x >> 33; // a 64-bit finaliser: pointers differ in their low bits
        return static_cast<size_t>(x);
    }

    void Grow() {
        std::vector<Slot> old;
        old.swap(m_slots);
        m_slots.assign(std::max<size_t>(64, 2 * old.size()), Slot{});
        size_t mask = m_slots.size() - 1;
        for (const Slot& s : old) {
            if (s.stamp != m_stamp) continue;
            size_t h = Hash(s.key) & mask;
            while (m_slots[h].stamp == m_stamp) h = (h + 1) & mask;
            m_slots[h] = s;
        }
    }
};

// Each fixture once, in the order the tree first reports one of its proxies (as b2World::QueryAABB's callback would see
// them, less repeats). Only a fixture of several children (a chain) can repeat, so only those go through the set.
struct AabbGather {
    const b2BroadPhase* broadPhase;
    FixtureSet* seen;
    void** out;
    int32_t capacity;
    int32_t count = 0;

    bool QueryCallback(int32 proxyId) {
        auto* proxy = static_cast<const b2FixtureProxy*>(broadPhase->GetUserData(proxyId));
        b2Fixture* f = proxy->fixture;
        if (f->GetShape()->GetChildCount() > 1 && !seen->Insert(f)) return true;
        if (count < capacity) out[count] = f;
        ++count;
        return true;
    }
};

} // namespace

TD_API int32_t td_world_query_aabb(void* world, float lx, float ly, float ux, float uy, void** out, int32_t capacity) {
    thread_local FixtureSet seen;
    seen.Clear();
    b2AABB box;
    box.lowerBound.Set(lx, ly);
    box.upperBound.Set(ux, uy);
    const b2BroadPhase& broadPhase = td::AsWorld(world)->world.GetContactManager().m_broadPhase;
    AabbGather gather{&broadPhase, &seen, out, out != nullptr ? std::max(capacity, 0) : 0};
    broadPhase.Query(&gather, box);
    return gather.count;
}
