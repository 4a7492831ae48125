#pragma once
// Internals shared by the two pixel scans, TriangleScan (coverage.cpp) and the A-buffer's
// FaceScan (face_scan.cpp): helpers of their float filters' error bounds. Not installed API.
// (The magnitudes of a cross product's monomials, which both also need, are cross_magnitude in
// raster/plane_hits.h.)
#include "predicates/predicates.h"

namespace vo::scan_detail {

// A bound B computed in floating point (a few dozen operations, each off by at most u relative),
// rounded up generously for its own evaluation, plus the underflow slack of a degree-3
// polynomial (error_bounds.h).
inline double round_up(double b) {
    return b * (1.0 + 64.0 * bounds::kUnitRoundoff) + bounds::underflow_slack(3);
}

// Whether the factors a and b of a cross product are in the float filter's range (or all zero);
// otherwise its decisions go to the exact path.
inline bool in_range(const Vec3& a, const Vec3& b) {
    double f = detail::nan_max(detail::max_abs3(a), detail::max_abs3(b));
    return bounds::factor_in_range(f) || f == 0.0;
}

} // namespace vo::scan_detail
