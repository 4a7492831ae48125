#pragma once
// Exact constructions of the oracle, behind plain functions: the one CGAL translation unit of
// oracle/ (exact_cgal.cpp, CGAL::Gmpq rationals built from the double inputs) implements them.
// Only the rare paths call these (non-convex cells, rays lying in a face plane, and the exact
// fallback of depth comparisons that involve them); the common depth comparisons use the
// filtered compare in oracle/depth.h.
#include "core/sign.h"
#include "core/vec.h"

namespace vo::oracle_exact {

// A ray parameter defined by geometry, for the line o + t d:
//  plane:     the line meets the plane of triangle (a, b, c): t = N.(a - o) / (N.d),
//             N = (b - a) x (c - a); requires N.d != 0;
//  edge_line: the line lies in the plane of triangle (a, b, c) and meets the supporting line
//             of its edge (a, b): t = ((a - o) x (b - a)).N / ((d x (b - a)).N); requires the
//             denominator != 0;
//  eye:       t = 0.
struct ParamDef {
    enum class Kind : uint8_t { eye, plane, edge_line };
    Kind kind = Kind::eye;
    Vec3 a, b, c;
};

// Exact: sign(t(p) - t(q)).
Sign compare(const ParamDef& p, const ParamDef& q, const Vec3& o, const Vec3& d);
// Approximate: t(p) rounded from its exact value.
double value(const ParamDef& p, const Vec3& o, const Vec3& d);

// Exact: the line o + t d lies in the plane of the non-degenerate triangle (p0, p1, p2); its
// intersection with the closed triangle is {t : lo <= t <= hi}. `positive` tells whether that
// is a segment of positive length; lo_edge / hi_edge name the edges k = (p_k, p_k+1) whose
// supporting lines give lo and hi.
struct Overlap {
    bool positive = false;
    int lo_edge = -1, hi_edge = -1;
};
Overlap coplanar_overlap(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& o,
                         const Vec3& d);

} // namespace vo::oracle_exact
