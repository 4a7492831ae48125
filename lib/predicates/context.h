#pragma once
// The per-thread state of the filtered predicates (ExactContext) and the one place where a float
// filter's decision is taken: decide(). Every filter of lib/ (predicates.h, raster/, render/,
// oracle/) computes a float value and a derived error bound, then calls decide(), which returns
// the filter's sign when |value| > bound and the exact fallback's otherwise, counted.
//
// The context's FilterPolicy changes what decide() does, at run time and per context:
//  - audit: every decision the filter takes is re-decided by the exact fallback, and each
//    disagreement is counted and the first one kept with the predicate's literal inputs
//    (ExactStats::first_disagreement); the returned sign is the one the filter took, so an
//    audited run computes exactly what an unaudited one does;
//  - bound_scale(kind): multiplies that kind's error bounds (1 by default). Values below 1
//    make the filter decide where it must not: the fuzz campaign's self-test uses this to
//    seed the bug "an error bound too small" into every context of a case at once (sorter,
//    renderer, oracle), which is what such a bug in shared code does.
// A default policy costs one predictable branch per decision.
#include "core/sign.h"
#include "core/vec.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>

namespace vo {

enum class PredicateKind : uint8_t {
    orient2d,
    orient3d,
    orient_dir,
    ray_side,
    det_dir,
    cross_dot,
    volume,
    pixel_edge,   // raster/: pixel centre against a projected edge
    hit_depth,    // raster/, render/, oracle/: depth order of two hits on a pixel ray
    arrow,        // sort/: eye against an interior face plane (Phase I)
    orient_edges, // mesh/: separating planes of the overlap check
    count
};
inline constexpr int kPredicateKinds = static_cast<int>(PredicateKind::count);
const char* to_string(PredicateKind k);
// The kind of that name (to_string), or PredicateKind::count.
PredicateKind parse_predicate_kind(const std::string& s);

// The polynomial a filter evaluates, for the audit's exact check of its error bound (exact.h:
// audit_position): the float value must lie within its bound of factor * P(p[0..n-1]).
enum class AuditPoly : uint8_t {
    none,           // the site states no polynomial: the audit checks the sign only
    orient2d,       // (b - a) x (c - a), points p0..p2 (z ignored)
    orient3d,       // det(b - a, c - a, d - a)
    orient_dir,     // ((b - a) x (c - a)) . v
    ray_side,       // det(a - o, b - o, d)
    det_dir,        // det(b - a, v, w)
    cross_dot,      // ((b - a) x (c - a)) . ((e - d) x (f - d))
    orient_edges,   // det(b - a, d - c, p - a)
    hit_difference, // t1 - t2 on the ray (p6, p7) of the planes of (p0, p1, p2), (p3, p4, p5)
    plane_hits,     // n1 D2 - n2 D1 of the same planes and ray (raster/plane_hits.h)
    hit_t,          // t on the ray (p3, p4) of the plane of (p0, p1, p2)
    inverse_hit_t,  // -1 / t of the same (the A-buffer's perspective depth key)
};

// The literal inputs of one decision, for a reproducer: up to 8 points (2D points have z = 0),
// what they are (`site`, e.g. "orient3d(a, b, c, d)") and the polynomial the float value
// approximates (times `factor`, a power of two or -1).
struct AuditInputs {
    const char* site = "";
    int n = 0;
    std::array<Vec3, 8> p{};
    AuditPoly poly = AuditPoly::none;
    double factor = 1;
    AuditInputs() = default;
    AuditInputs(const char* s, std::initializer_list<Vec3> pts, AuditPoly q = AuditPoly::none,
                double f = 1)
        : site(s), poly(q), factor(f) {
        for (const Vec3& v : pts)
            if (n < 8) p[static_cast<std::size_t>(n++)] = v;
    }
};

namespace exact {
// Where the exact value factor * P(inputs) lies against [lo, hi]: -1 below, 0 inside, +1 above
// (exact: Mpzf; lo and hi are doubles). P and its inputs as AuditPoly states; none: 0.
int audit_position(const AuditInputs& in, double lo, double hi);

// The audit of one float value against the exact one: where the exact value lies against
// [value - slack, value + slack] (exact, as audit_position), and |exact - value| rounded to a
// double (for reporting only; 0 when the site states no polynomial).
struct AuditCheck {
    int position = 0;
    double error = 0;
};
AuditCheck audit_check(const AuditInputs& in, double value, double slack);
} // namespace exact

// An audited decision the filter took wrongly: its sign, the exact one, the float value and the
// (scaled) bound it was compared with.
// outside_bound: the sign was right, but the float value lies farther from the exact one than
// its bound allows.
struct AuditFinding {
    PredicateKind kind = PredicateKind::count; // count: none recorded
    Sign filter = Sign::zero, exact = Sign::zero;
    double value = 0, bound = 0;
    AuditInputs inputs;
    bool outside_bound = false;
    bool empty() const { return kind == PredicateKind::count; }
};

// How often each predicate could not be decided by its float filter (and so ran exactly, or, in
// float_only mode, took the float sign); with an audit, how many decisions were re-decided and
// how many of them disagreed.
// bound_use: per kind, the largest |float value - exact value| an audit saw, as a share of the
// bound the filter used (plus the value's own rounding): above 1 is a disagreement; a bound k
// times too small can show only where the share exceeds 1 / k.
struct ExactStats {
    std::array<std::uint64_t, kPredicateKinds> uncertain{};
    std::array<std::uint64_t, kPredicateKinds> audited{};
    std::array<std::uint64_t, kPredicateKinds> disagreed{};
    std::array<double, kPredicateKinds> bound_use{};
    AuditFinding first_disagreement;
    std::uint64_t& operator[](PredicateKind k) { return uncertain[static_cast<int>(k)]; }
    std::uint64_t operator[](PredicateKind k) const { return uncertain[static_cast<int>(k)]; }
    std::uint64_t total() const; // uncertain, over all kinds
    std::uint64_t audited_total() const;
    std::uint64_t disagreements() const;
    void record_disagreement(const AuditFinding& f);
    void note_bound_use(PredicateKind k, double share) {
        double& u = bound_use[static_cast<std::size_t>(k)];
        if (share > u) u = share;
    }
    // Sums the counters (bound_use: the larger); keeps this one's first disagreement, else o's.
    ExactStats& operator+=(const ExactStats& o);
};

enum class Arith : uint8_t { exact, float_only };

// What the filters do besides deciding (see the file comment). Immutable once set up; copied
// into every context made from another (ExactContext::fresh()).
class FilterPolicy {
  public:
    FilterPolicy() { scale_.fill(1.0); }
    bool active() const { return active_; }
    bool audit() const { return audit_; }
    double bound_scale(PredicateKind k) const { return scale_[static_cast<std::size_t>(k)]; }
    void set_audit(bool on) { audit_ = on, update(); }
    // scale > 0 (1: the derived bound).
    void set_bound_scale(PredicateKind k, double scale) {
        scale_[static_cast<std::size_t>(k)] = scale, update();
    }
    bool scaled() const {
        for (double s : scale_)
            if (s != 1.0) return true;
        return false;
    }
    // For filters whose fast path compares against a precomputed bound without calling decide()
    // (a scan loop): the bound to use there. Under an audit +inf, so that every decision reaches
    // decide(), which then compares with the real (scaled) bound and audits.
    double fast_bound(PredicateKind k, double bound) const {
        if (!active_) return bound;
        return audit_ ? INFINITY : bound * bound_scale(k);
    }

  private:
    void update() { active_ = audit_ || scaled(); }
    std::array<double, kPredicateKinds> scale_;
    bool audit_ = false, active_ = false;
};

// Per-thread predicate state: the arithmetic mode, the counters and the filter policy. Results
// carry a copy of the counters; there is no global state.
// (A constructor rather than an aggregate, so that ExactContext{arith, {}} keeps meaning "fresh
// counters, default policy".)
struct ExactContext {
    Arith arith = Arith::exact;
    ExactStats stats;
    FilterPolicy policy;
    ExactContext() = default;
    ExactContext(Arith a, ExactStats s = {}, FilterPolicy p = {}) // NOLINT: implicit on purpose
        : arith(a), stats(std::move(s)), policy(p) {}
    bool exact() const { return arith == Arith::exact; }
    // A context with the same mode and policy and fresh counters (for worker threads).
    ExactContext fresh() const { return ExactContext{arith, {}, policy}; }
};

// Counts an undecided case and returns the exact sign (or, in float_only mode, the float one).
template <typename ExactFn>
inline Sign resolve(ExactContext& ctx, PredicateKind kind, Sign float_sign, ExactFn&& exact_fn) {
    ++ctx.stats[kind];
    return ctx.exact() ? exact_fn() : float_sign;
}

namespace detail {

// The audit of a float value against its (scaled) bound, allowing one rounding of the value
// itself (u |value|): a violation is a disagreement (outside_bound); the share of the bound used
// is noted either way.
inline void check_bound(ExactContext& ctx, PredicateKind kind, Sign taken, Sign truth, double value,
                        double bound, const AuditInputs& in) {
    const double slack = bound + 0x1p-53 * std::fabs(value);
    const exact::AuditCheck c = exact::audit_check(in, value, slack);
    if (slack > 0) ctx.stats.note_bound_use(kind, c.error / slack);
    if (c.position != 0)
        ctx.stats.record_disagreement({kind, taken, truth, value, bound, in, true});
}

// The audit of one decision the filter took (sign `taken`, float value, scaled bound): its sign
// against the exact one and, when the site states its polynomial, the value within its bound of
// the exact value (one rounding of the value itself allowed: u |value|).
template <typename ExactFn, typename InputsFn>
void audit_decision(ExactContext& ctx, PredicateKind kind, Sign taken, double value, double bound,
                    ExactFn&& exact_fn, InputsFn&& inputs_fn) {
    ++ctx.stats.audited[static_cast<std::size_t>(kind)];
    Sign truth = exact_fn();
    if (truth != taken) {
        ctx.stats.record_disagreement({kind, taken, truth, value, bound, inputs_fn()});
        return;
    }
    AuditInputs in = inputs_fn();
    if (in.poly == AuditPoly::none || !(bound < INFINITY)) return;
    check_bound(ctx, kind, taken, truth, value, bound, in);
}

// decide() under an active policy: the bound scaled, and with an audit the exact sign of every
// decision compared with the one taken.
template <typename ExactFn, typename InputsFn>
Sign decide_with_policy(ExactContext& ctx, PredicateKind kind, double value, double bound,
                        ExactFn&& exact_fn, InputsFn&& inputs_fn) {
    bound *= ctx.policy.bound_scale(kind);
    const bool certain = value > bound || -value > bound;
    const Sign float_sign = sign_of(value);
    Sign taken = certain ? float_sign : resolve(ctx, kind, float_sign, exact_fn);
    if (!ctx.policy.audit()) return taken;
    if (!certain && ctx.exact()) { // the exact fallback decided
        ++ctx.stats.audited[static_cast<std::size_t>(kind)];
        return taken;
    }
    audit_decision(ctx, kind, taken, value, bound, exact_fn, inputs_fn);
    return taken;
}

} // namespace detail

// The decision of a float filter: `value` is the float evaluation of the predicate's
// polynomial and `bound` a derived bound on its error (|value - exact| <= bound, +inf when
// unknown), so |value| > bound decides sign(value). Otherwise exact_fn() decides (counted;
// float_only: the float sign). inputs_fn() gives the literal inputs for an audit reproducer;
// it is called only when an audit finds a disagreement.
template <typename ExactFn, typename InputsFn>
inline Sign decide(ExactContext& ctx, PredicateKind kind, double value, double bound,
                   ExactFn&& exact_fn, InputsFn&& inputs_fn) {
    if (!ctx.policy.active()) [[likely]] {
        if (value > bound) return Sign::positive;
        if (-value > bound) return Sign::negative;
        return resolve(ctx, kind, sign_of(value), exact_fn);
    }
    return detail::decide_with_policy(ctx, kind, value, bound, exact_fn, inputs_fn);
}

// Under an audit, checks one error bound a decision relies on (a hit's depth bound, say): the
// exact factor * P(inputs) lies within the (scaled) bound plus u |value| of `value`; a violation
// is a disagreement (outside_bound). Costs nothing otherwise.
template <typename InputsFn>
inline void audit_bound(ExactContext& ctx, PredicateKind kind, double value, double bound,
                        InputsFn&& inputs_fn) {
    if (!ctx.policy.audit()) [[likely]]
        return;
    bound *= ctx.policy.bound_scale(kind);
    if (!(bound < INFINITY)) return;
    ++ctx.stats.audited[static_cast<std::size_t>(kind)];
    AuditInputs in = inputs_fn();
    detail::check_bound(ctx, kind, sign_of(value), sign_of(value), value, bound, in);
}

// The same decision for filters with a fallback of their own (a cache, extra counters): true and
// the sign in `s` when the filter decides (under an audit, checked against exact_fn as decide()
// does); false when the caller's exact fallback must run.
template <typename ExactFn, typename InputsFn>
inline bool filter_decides(ExactContext& ctx, PredicateKind kind, double value, double bound,
                           Sign& s, ExactFn&& exact_fn, InputsFn&& inputs_fn) {
    if (ctx.policy.active()) [[unlikely]] {
        bound *= ctx.policy.bound_scale(kind);
        if (!(value > bound || -value > bound)) return false;
        s = sign_of(value);
        if (ctx.policy.audit())
            detail::audit_decision(ctx, kind, s, value, bound, exact_fn, inputs_fn);
        return true;
    }
    if (value > bound) return s = Sign::positive, true;
    if (-value > bound) return s = Sign::negative, true;
    return false;
}

} // namespace vo
