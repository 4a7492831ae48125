// The one CGAL translation unit of oracle/: exact ray parameters as rationals (CGAL::Gmpq), built
// from the double inputs without rounding. Called on rare paths only (see exact_params.h).
#include "core/check.h"
#include "oracle/exact_params.h"

#include <CGAL/Gmpq.h>
#include <cmath>

namespace vo::oracle_exact {

namespace {

using Q = CGAL::Gmpq;

struct QVec {
    Q x, y, z;
};

Q qd(double v) {
    VO_CHECK_MSG(std::isfinite(v), "exact oracle construction with a non-finite input");
    return Q(v);
}
QVec qv(const Vec3& v) {
    return {qd(v.x), qd(v.y), qd(v.z)};
}
QVec sub(const QVec& a, const QVec& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
QVec crs(const QVec& a, const QVec& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Q dt(const QVec& a, const QVec& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

Sign sign_of_q(const Q& q) {
    int s = q.sign();
    return s > 0 ? Sign::positive : (s < 0 ? Sign::negative : Sign::zero);
}

Q param(const ParamDef& p, const QVec& o, const QVec& d) {
    if (p.kind == ParamDef::Kind::eye) return Q(0);
    QVec a = qv(p.a), b = qv(p.b), c = qv(p.c);
    QVec n = crs(sub(b, a), sub(c, a));
    if (p.kind == ParamDef::Kind::plane) {
        Q den = dt(n, d);
        VO_CHECK_MSG(den.sign() != 0, "plane parameter of a ray parallel to the plane");
        return dt(n, sub(a, o)) / den;
    }
    QVec e = sub(b, a);
    Q den = dt(crs(d, e), n);
    VO_CHECK_MSG(den.sign() != 0, "edge-line parameter of a ray parallel to the edge");
    return dt(crs(sub(a, o), e), n) / den;
}

} // namespace

Sign compare(const ParamDef& p, const ParamDef& q, const Vec3& o, const Vec3& d) {
    QVec zo = qv(o), zd = qv(d);
    return sign_of_q(param(p, zo, zd) - param(q, zo, zd));
}

double value(const ParamDef& p, const Vec3& o, const Vec3& d) {
    return param(p, qv(o), qv(d)).to_double();
}

// h_k(t) = alpha_k + t beta_k >= 0 is the inner side of edge k in the triangle's plane.
Overlap coplanar_overlap(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& o,
                         const Vec3& d) {
    QVec p[3] = {qv(p0), qv(p1), qv(p2)};
    QVec zo = qv(o), zd = qv(d);
    QVec n = crs(sub(p[1], p[0]), sub(p[2], p[0]));
    Overlap r;
    Q lo, hi;
    for (int k = 0; k < 3; ++k) {
        QVec e = sub(p[(k + 1) % 3], p[k]);
        Q alpha = dt(crs(e, sub(zo, p[k])), n), beta = dt(crs(e, zd), n);
        if (beta.sign() == 0) {
            if (alpha.sign() < 0) return {};
            continue;
        }
        Q t = -alpha / beta;
        if (beta.sign() > 0 && (r.lo_edge < 0 || t > lo)) lo = t, r.lo_edge = k;
        if (beta.sign() < 0 && (r.hi_edge < 0 || t < hi)) hi = t, r.hi_edge = k;
    }
    VO_CHECK_MSG(r.lo_edge >= 0 && r.hi_edge >= 0, "coplanar overlap of a degenerate triangle");
    r.positive = lo < hi;
    return r;
}

} // namespace vo::oracle_exact
