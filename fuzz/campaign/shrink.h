#pragma once
// Shrinking a failing case to a small reproducer that fails the same way (same FailureKind):
// delta debugging on the cell list (Zeller's ddmin: keep a subset of the cells while the
// failure persists), then a smaller image (fewer pixels over the same field, or for an
// orthographic view a window of the same pixels around the first violating pixel), then a
// simpler view (coordinates rounded to few significant digits), then the cells once more.
#include "campaign/order_source.h"
#include "campaign/run_case.h"
#include "mesh/mesh.h"
#include "view/view.h"

#include <cstdint>

namespace vo::campaign {

struct ShrinkOptions {
    double seconds = 20; // wall-clock budget (checked between tests)
    int max_tests = 400; // case runs
};

// Ground truth that survives the changes: an acyclic mesh stays acyclic for any subset of its
// cells and any view; a view's own claim holds for subsets (with that view) only when it is an
// acyclic claim; a cyclic claim survives neither.
struct ShrinkTruth {
    TruthKind mesh_claim = TruthKind::unknown; // truth.kind == acyclic, else unknown
    TruthKind view_claim = TruthKind::unknown; // the failing view's claim (view_claim())
};

struct ShrinkResult {
    Mesh mesh;
    View view;
    CaseCheck check;                      // the last failing run (its order included)
    TruthKind claim = TruthKind::unknown; // the truth that holds for the result
    int tests = 0;                        // case runs
    double seconds = 0;
    int64_t cells_before = 0;
    bool budget_hit = false;
};

// `check` is the failing run of (mesh, view) with `opt`. Approximate (a heuristic search: the
// result fails the same way, but need not be minimal).
ShrinkResult shrink_case(const Mesh& mesh, const View& view, const CheckOptions& opt,
                         const CaseCheck& check, const ShrinkTruth& truth, OrderSource& source,
                         const ShrinkOptions& so = {});

// `v` with eye, target, up, fovy and ortho height rounded to `digits` significant decimal
// digits (an up vector that becomes parallel to the view direction is kept).
View rounded_view(const View& v, int digits);

} // namespace vo::campaign
