// td_world_sweep: a convex probe swept through the world in one call, broad phase and narrow phase, as a Unity caster's
// Physics2D.CircleCast is one call into the engine. The arithmetic follows the managed caster it replaced operation for
// operation (single precision, no fused multiply-add: see CMakeLists.txt), so both give the same bits.
//
// Geometry. A fixture is its core (Box2D's edge or polygon without its skin r_A = b2_polygonRadius = 0.01); the probe is
// its core points with radius r = probe radius + inflation. b2ShapeCast of the probe against the skinned fixture stops at
// core distance σ = max(0.01, r_A + r − 0.01) = max(0.01, r), reached by conservative advancement from outside and stopped
// anywhere within its tolerance 0.5·b2_linearSlop (2.5 mm) of σ: never later than the true first touch. An exact sweep then
// advances the fraction to σ with b2Distance (Advance), so a contact just past the sweep's end is not reported inside it.
// b2ShapeCast reports nothing (or λ = 0) for shapes that start within its tolerance of σ: those are measured with
// b2Distance on the cores; within σ they are reported at fraction 0 as started inside (an exact sweep keeps them only when
// the motion goes into them), just outside σ they are advanced to σ as above.
#include "touchdown_box2d.h"
#include "touchdown_box2d_world.h"

#include <box2d/box2d.h>
#include <box2d/b2_distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

constexpr float k_Sigma = 0.01f;       // b2_polygonRadius: the smallest target distance b2ShapeCast uses
constexpr float k_Tolerance = 0.0025f; // b2ShapeCast's tolerance, 0.5·b2_linearSlop
constexpr int k_AdvanceIterations = 32; // conservative advancement to σ: a flat face takes one step, a corner a few
constexpr float k_Never = std::numeric_limits<float>::infinity();

// A broad-phase proxy whose own box, grown by the probe's reach, the sweep enters, and at which fraction.
struct Candidate {
    float entry;
    int32_t order; // position in the tree's report order: equal entries keep it
    const b2FixtureProxy* proxy;
    b2Vec2 min, max; // the child's core bounds in world space grown by the reach
};

// Slab test of one axis: narrows [t0, t1] to where p + t·u lies in [min, max]. A component too small to divide by keeps
// its coordinate.
bool Slab(float min, float max, float p, float u, float& t0, float& t1) {
    if (std::fabs(u) < 1e-20f) return p >= min && p <= max;
    float ta = (min - p) / u, tb = (max - p) / u;
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
    return t0 <= t1;
}

// Does start + t·d, t in [0, 1], meet the box, and at which t does it enter?
bool SegmentMeetsBox(b2Vec2 min, b2Vec2 max, b2Vec2 start, b2Vec2 d, float* entry) {
    float t0 = 0.0f, t1 = 1.0f;
    bool meets = Slab(min.x, max.x, start.x, d.x, t0, t1) && Slab(min.y, max.y, start.y, d.y, t0, t1);
    *entry = t0;
    return meets;
}

b2Transform At(b2Vec2 p) {
    b2Transform xf;
    xf.p = p;
    xf.q.SetIdentity();
    return xf;
}

// b2Distance of the fixture's core (at its body's transform) and the probe's core at `p`, from a cold cache.
b2DistanceOutput Gap(const b2DistanceProxy& core, const b2Transform& xf, const b2DistanceProxy& probeCore, b2Vec2 p) {
    b2DistanceInput in;
    in.proxyA = core;
    in.proxyB = probeCore;
    in.transformA = xf;
    in.transformB = At(p);
    in.useRadii = true;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput o;
    b2Distance(&o, &cache, &in);
    return o;
}

// Conservative advancement with b2Distance from fraction t to where the cores are σ apart. Each step moves t by
// (gap − σ) / v_n, v_n the approach speed along the current normal; the gap to a convex shape is convex along the sweep,
// so the steps never pass the contact, and a flat face is reached in one. Returns +∞ when the probe turns away first, the
// contact lies beyond the sweep's end, or the gap never comes within 1e-5 of σ (a graze within b2ShapeCast's tolerance
// that does not touch, where the gap creeps towards σ past a corner without reaching it).
float Advance(const b2DistanceProxy& core, const b2Transform& xf, const b2DistanceProxy& probeCore, b2Vec2 start, b2Vec2 d,
              float t, float sigma, b2Vec2* normal, b2Vec2* point) {
    for (int iteration = 0; iteration < k_AdvanceIterations; ++iteration) {
        b2DistanceOutput gap = Gap(core, xf, probeCore, b2Vec2(start.x + t * d.x, start.y + t * d.y));
        b2Vec2 onSurface = gap.pointA;
        if (gap.distance > 1e-6f) {
            *normal = b2Vec2((gap.pointB.x - onSurface.x) / gap.distance, (gap.pointB.y - onSurface.y) / gap.distance);
            *point = onSurface;
        }
        float excess = gap.distance - sigma;
        if (excess <= 1e-5f) return t;
        float approach = -(normal->x * d.x + normal->y * d.y);
        if (!(approach > 0.0f)) return k_Never;
        t += excess / approach;
        if (t > 1.0f) return k_Never;
    }
    return k_Never;
}

// The best contact so far: the lowest fraction, then the lowest user id, then the first visited.
struct Best {
    float t = k_Never;
    bool found = false;
    int64_t id = 0;
    const b2FixtureProxy* proxy = nullptr;
    b2Vec2 normal{0.0f, 0.0f}, point{0.0f, 0.0f};
    bool inside = false;

    bool Beaten(float u, int64_t by) const { return u < t || (u == t && found && by < id); }

    void Take(float u, int64_t by, const b2FixtureProxy* p, b2Vec2 n, b2Vec2 at, bool startedInside) {
        t = u; found = true; id = by; proxy = p; normal = n; point = at; inside = startedInside;
    }
};

// Every proxy in the swept box whose own core box, grown by the reach, the sweep enters.
struct SweepGather {
    const b2BroadPhase* broadPhase;
    std::vector<Candidate>* out;
    b2Vec2 start, d, reach;
    uint16_t maskBits;

    bool QueryCallback(int32 proxyId) {
        auto* proxy = static_cast<const b2FixtureProxy*>(broadPhase->GetUserData(proxyId));
        b2Fixture* f = proxy->fixture;
        if ((f->GetFilterData().categoryBits & maskBits) == 0) return true;
        b2DistanceProxy core;
        core.Set(f->GetShape(), proxy->childIndex);
        const b2Transform& xf = f->GetBody()->GetTransform();
        b2Vec2 lo(k_Never, k_Never), hi(-k_Never, -k_Never);
        for (int32 k = 0; k < core.m_count; ++k) {
            b2Vec2 v = b2Mul(xf, core.m_vertices[k]);
            lo.Set(std::min(lo.x, v.x), std::min(lo.y, v.y));
            hi.Set(std::max(hi.x, v.x), std::max(hi.y, v.y));
        }
        Candidate c{0.0f, static_cast<int32_t>(out->size()), proxy, b2Vec2(lo.x - reach.x, lo.y - reach.y),
                    b2Vec2(hi.x + reach.x, hi.y + reach.y)};
        if (SegmentMeetsBox(c.min, c.max, start, d, &c.entry)) out->push_back(c);
        return true; // the broad phase's fat box was met; the child's own (grown by the reach) may not be
    }
};

bool Finite(float v) { return std::isfinite(v); }

} // namespace

TD_API int32_t td_world_sweep(void* world, const td_proxy* probe, const td_sweep_input* in, td_sweep_hit* out) {
    *out = td_sweep_hit{};
    if (world == nullptr || probe == nullptr || in == nullptr || probe->count < 1 || probe->count > b2_maxPolygonVertices)
        return 0;
    const b2Vec2 start(in->startX, in->startY), end(in->endX, in->endY);
    const float inflation = std::max(in->inflation, 0.0f);
    if (!Finite(start.x) || !Finite(start.y) || !Finite(end.x) || !Finite(end.y) || !Finite(inflation) ||
        !Finite(probe->radius) || !(probe->radius >= 0.0f))
        return 0;
    const b2Vec2 d(end.x - start.x, end.y - start.y);

    // The probe's core points (its radius is added to b2ShapeCast's and left out of b2Distance's), and the half extent of
    // the box around the probe's origin that holds the probe grown by its radius.
    b2Vec2 points[b2_maxPolygonVertices];
    b2Vec2 half(probe->radius, probe->radius);
    for (int32_t i = 0; i < probe->count; ++i) {
        points[i].Set(probe->v[2 * i], probe->v[2 * i + 1]);
        half.Set(std::max(half.x, std::fabs(points[i].x) + probe->radius), std::max(half.y, std::fabs(points[i].y) + probe->radius));
    }
    const float radius = probe->radius + inflation;
    const float sigma = std::max(k_Sigma, radius);
    b2DistanceProxy swept, probeCore;
    swept.Set(points, probe->count, radius);
    probeCore.Set(points, probe->count, 0.0f);

    // Broad phase over the swept box grown by the reach (half extent + inflation + the fixtures' skin).
    const float grow = inflation + k_Sigma;
    const b2Vec2 reach(half.x + grow, half.y + grow);
    b2AABB box;
    box.lowerBound.Set(std::min(start.x, end.x) - reach.x, std::min(start.y, end.y) - reach.y);
    box.upperBound.Set(std::max(start.x, end.x) + reach.x, std::max(start.y, end.y) + reach.y);
    thread_local std::vector<Candidate> candidates;
    candidates.clear();
    const b2BroadPhase& broadPhase = td::AsWorld(world)->world.GetContactManager().m_broadPhase;
    SweepGather gather{&broadPhase, &candidates, start, d, reach, in->maskBits};
    broadPhase.Query(&gather, box);
    // Like Box2D's own tree casts (b2DynamicTree::RayCast clips its segment to the best fraction so far): visit in order of
    // entry and stop once the next entry lies beyond the best contact, which no proxy entered later can beat.
    if (candidates.size() > 1)
        std::sort(candidates.begin(), candidates.end(), [](const Candidate& l, const Candidate& r) {
            return l.entry < r.entry || (l.entry == r.entry && l.order < r.order);
        });

    const bool conservative = in->conservative != 0;
    const float noise = 1e-6f * (1.0f + std::sqrt(d.x * d.x + d.y * d.y));
    Best best;
    for (const Candidate& c : candidates) {
        if (c.entry > best.t || (conservative && best.found && c.entry >= best.t))
            break; // entered after the best contact (conservative: no earlier than it, only the fraction matters)
        b2Fixture* f = c.proxy->fixture;
        const int64_t id = static_cast<int64_t>(f->GetUserData().pointer);
        b2DistanceProxy skinned;
        skinned.Set(f->GetShape(), c.proxy->childIndex);
        b2DistanceProxy core = skinned;
        if (skinned.m_vertices == skinned.m_buffer) core.m_vertices = core.m_buffer; // a chain's edge is copied into the proxy
        core.m_radius = 0.0f;
        const b2Transform& xf = f->GetBody()->GetTransform();

        // b2ShapeCast first: a hit at λ > 0 proves the start clear (its first separating plane lay beyond σ); λ = 0 means
        // touching at the start. Only when it reports nothing and the probe starts within the child's reach is b2Distance
        // asked whether it starts within σ (b2ShapeCast reports no initial overlap).
        b2ShapeCastInput cast;
        cast.proxyA = skinned;
        cast.proxyB = swept;
        cast.transformA = xf;
        cast.transformB = At(start);
        cast.translationB = d;
        b2ShapeCastOutput output;
        const bool hit = b2ShapeCast(&output, &cast);
        if (hit && output.lambda > 0.0f) {
            float t = std::min(output.lambda, 1.0f);
            b2Vec2 n = output.normal;
            b2Vec2 point(output.point.x - k_Sigma * n.x, output.point.y - k_Sigma * n.y); // b2ShapeCast's point lies on A's skin
            if (!conservative && best.Beaten(t, id)) t = Advance(core, xf, probeCore, start, d, t, sigma, &n, &point);
            if (best.Beaten(t, id)) best.Take(t, id, c.proxy, n, point, false);
            continue;
        }

        // λ = 0 (b2ShapeCast converged at the start, within its tolerance of σ) or no result: whether the probe starts
        // within σ is measured with b2Distance, since b2ShapeCast's "touching" reaches 2.5 mm past σ.
        const bool nearStart = start.x >= c.min.x && start.x <= c.max.x && start.y >= c.min.y && start.y <= c.max.y;
        if (!hit && !nearStart) continue;
        b2DistanceOutput gap = Gap(core, xf, probeCore, start);
        if (gap.distance > sigma + 2.0f * k_Tolerance) continue; // clear at the start, and b2ShapeCast found no contact
        b2Vec2 onSurface = gap.pointA;
        b2Vec2 normal(0.0f, 0.0f);
        if (gap.distance > 1e-6f) {
            normal.Set((gap.pointB.x - onSurface.x) / gap.distance, (gap.pointB.y - onSurface.y) / gap.distance);
        } else if (hit) {
            normal = output.normal;
        } else if (d.x * d.x + d.y * d.y > 0.0f) {
            float length = std::sqrt(d.x * d.x + d.y * d.y);
            normal.Set(-(d.x / length), -(d.y / length));
        }
        if (gap.distance > sigma) {
            // Within b2ShapeCast's tolerance of σ at the start, where it refuses to cast ("initial overlap") or reports
            // λ = 0: the contact, if any, is found by advancing along the normal.
            float t = Advance(core, xf, probeCore, start, d, 0.0f, sigma, &normal, &onSurface);
            if (t <= 1.0f && best.Beaten(t, id)) best.Take(t, id, c.proxy, normal, onSurface, false);
            continue;
        }

        const bool into = normal.x * d.x + normal.y * d.y < -noise || d.x * d.x + d.y * d.y <= noise * noise;
        if ((conservative || into) && best.Beaten(0.0f, id)) best.Take(0.0f, id, c.proxy, normal, onSurface, true);
    }

    if (!best.found) return 0;
    *out = td_sweep_hit{best.point.x, best.point.y, best.normal.x, best.normal.y, best.t, best.inside ? 1 : 0, best.id,
                        best.proxy->fixture, best.proxy->childIndex, 0};
    return 1;
}
