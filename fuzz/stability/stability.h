#pragma once
// Numerical-stability sweeps (`visorder stability`, tests/fuzz/stability_*_test.cpp): the same
// cases run twice, once with the exact predicates (the product) and once with Arith::float_only
// (the same code with every exact fallback disabled), against the exact oracle as the reference;
// and the segment integrator against a 50-digit reference beside the naive textbook formulas.
//
// Sweeps:
//  geometry     one mesh scaled by 1e-8 .. 1e8 (powers of ten, and the same scales rounded to
//               powers of two, where the transform is exact), offset by up to 1e6 (exactly),
//               slivers and needles down to dihedral angles of 1e-4 degrees, near-coplanar
//               exterior faces of different components 0 .. 2^20 ulps apart, tiny cells;
//  views        the eye on a face plane, on an edge, on a vertex, inside a cell, 1e6 diameters
//               away, orthographic exactly along the grid axes (rays through edges), fields of
//               view 1e-3 .. 179 degrees, and cyclic views (which must be reported as cycles);
//  integration  optical depth per segment 1e-12 .. 1e4, entry and exit scalars equal or one ulp
//               apart, transfer functions with jumps, zero-length segments.
//
// Every number here is measured, not asserted: checks() turns the results into the list of
// properties that must hold (and the tests and the command's exit status use it).
#include "predicates/predicates.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace vo::stability {

struct Options {
    bool quick = false;   // fewer parameter values and smaller images (the test suite's size)
    unsigned threads = 1; // oracle tracing
    bool isolate = true;  // run each float-only variant in a child process (a crash -> an error)
    int image = 48;       // image side in pixels (quick: 32)
};

// One arithmetic variant of one order case: SXMPVO sort, order check against the oracle's exact
// pixel lists, software render in that order, image against the oracle's reference image.
struct VariantResult {
    std::string error;                   // exception or crash (empty when it ran)
    int64_t violating_pixels = 0;        // pixels whose list the order contradicts
    int64_t violating_pairs = 0;         // consecutive segment pairs out of order
    double image_max_abs = 0;            // |render - oracle image|, max over pixels and channels
    int64_t image_over_1e5 = 0;          // pixels with a channel off by more than 1e-5
    int64_t image_differing = 0;         // pixels not bit-identical
    bool image_finite = true;            // no NaN or Inf in the rendered image
    uint64_t sort_uncertain = 0;         // ExactStats::total() of the sort: filter failures
    uint64_t render_uncertain = 0;       // ... of the render
    ExactStats sort_stats, render_stats; // the same per predicate kind
    int64_t cyclic_components = 0;       // strongly connected components the sorter reported
    int64_t witnesses = 0;               // witness cycles it listed
    int64_t witnesses_verified = 0;      // ... of which every step was re-checked exactly
    int64_t broken_relations = 0;        // relations ignored to complete the order
    bool reported_cycle() const { return cyclic_components > 0 || broken_relations > 0; }
    double seconds = 0; // sort + check + render
};

// How a variant did (verdict()).
enum class Verdict : uint8_t {
    pass,         // no violation, no cycle, image bit-identical (exact) or within 1e-5 (float)
    cyclic,       // cycles reported, all verified, and the oracle confirms no order exists
    violations,   // order violations in a view that has a correct order
    image,        // no violation, but the image differs from the oracle's beyond the bound
    false_cycle,  // cycles reported where the oracle has a correct order, or unverified ones
    missed_cycle, // no cycle reported where the oracle has none
    error,        // an exception or a crash
};
const char* to_string(Verdict v);

struct OrderCase {
    std::string sweep, group, name, param; // group: "scale", "offset", "sliver", ...
    int64_t cells = 0, pixels = 0, covered = 0;
    bool oracle_cyclic = false; // no order satisfies every pixel list (exact)
    bool expect_cyclic = false; // by construction (cyclic family views)
    uint64_t oracle_uncertain = 0;
    double oracle_seconds = 0;
    VariantResult exact, floats;
    // Against the group's base case (scale 1, offset 0), exact variant; NaN / -1 when n/a.
    double base_image_diff = std::numeric_limits<double>::quiet_NaN();
    int base_order_same = -1; // 1: the exact order equals the base case's
    Verdict verdict(bool exact_variant) const;
};

// One integrator case: ours (integrate_segment) and the naive textbook formulas in double,
// each against the 50-digit reference (largest relative error over r, g, b, a).
struct IntegrationCase {
    std::string group, name, param;
    double optical_depth = 0; // of the whole segment (reference)
    double ours_rel_error = 0, naive_rel_error = 0;
    bool ours_finite = true, naive_finite = true;
    double ours_ns = 0, naive_ns = 0; // per call
};

struct Report {
    Options options;
    std::vector<OrderCase> geometry, views;
    std::vector<IntegrationCase> integration;
    double seconds = 0;
};

// Each sweep alone (deterministic cases; the times vary).
std::vector<OrderCase> geometry_sweep(const Options& opt);
std::vector<OrderCase> view_sweep(const Options& opt);
std::vector<IntegrationCase> integration_sweep(const Options& opt);
Report run_all(const Options& opt);

// A property the report must show, and whether it does.
struct Check {
    std::string name;     // "exact: no order violation", ...
    bool required = true; // false: reported only (what floats get wrong)
    bool ok = false;
    std::string detail; // the measured value or the first offending case
};
// The properties of the issue: zero violations (or verified cycles where expected) for every
// exact case and bit-identical images, float-only failing somewhere (reported, not required),
// integrator relative error <= 1e-9 without NaN or Inf, images independent of the offset up to
// float rounding (the measured bound is in detail).
std::vector<Check> checks(const Report& r);
bool all_required_ok(const std::vector<Check>& c);

} // namespace vo::stability
