// The exact fallbacks of every filtered predicate. This is the one translation unit of lib/ that
// includes CGAL: CGAL::Mpzf represents every double exactly and adds, subtracts and multiplies
// without rounding, so each polynomial below is evaluated exactly from the double inputs.
// Determinants first try the error-free witness of error_free.h (the double evaluation was
// exact: typical of exactly degenerate lattice inputs), which costs a few dozen flops.
// Only Mpzf (exact ring operations) is used here, never interval arithmetic, so CGAL's start-up
// check of the rounding mode is not needed; disabling it keeps programs runnable under
// valgrind, which does not emulate rounding modes.
#define CGAL_DISABLE_ROUNDING_MATH_CHECK 1
#include "core/check.h"
#include "predicates/context.h"
#include "predicates/error_free.h"
#include "predicates/exact.h"

#include <CGAL/Mpzf.h>
#include <cmath>

namespace vo::exact {

namespace {

using Z = CGAL::Mpzf;

struct ZVec {
    Z x, y, z;
};

Z zd(double v) {
    VO_CHECK_MSG(std::isfinite(v), "exact predicate called with a non-finite input");
    return Z(v);
}
ZVec zv(const Vec3& v) {
    return {zd(v.x), zd(v.y), zd(v.z)};
}
ZVec sub(const ZVec& a, const ZVec& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
ZVec crs(const ZVec& a, const ZVec& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Z dt(const ZVec& a, const ZVec& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Z det(const ZVec& a, const ZVec& b, const ZVec& c) {
    return dt(a, crs(b, c));
}

Sign to_sign(const Z& z) {
    int s = static_cast<int>(z.sign());
    return s > 0 ? Sign::positive : (s < 0 ? Sign::negative : Sign::zero);
}

// The first stage of every determinant below: the double evaluation, when it was exact
// (error_free.h). `p`, `q`, `v` are the columns, each given as a difference x - y of inputs
// (y = nullptr: x itself).
struct Column {
    const Vec3* x;
    const Vec3* y;
};
bool float_det_sign(Column p, Column q, Column v, Sign& out) {
    Vec3 c[3];
    const Column cols[3] = {p, q, v};
    for (int k = 0; k < 3; ++k) {
        if (cols[k].y == nullptr) {
            c[k] = *cols[k].x;
        } else if (!error_free::difference(*cols[k].x, *cols[k].y, c[k])) {
            return false;
        }
    }
    int s;
    if (!error_free::det3_sign(c[0], c[1], c[2], s)) return false;
    out = s > 0 ? Sign::positive : (s < 0 ? Sign::negative : Sign::zero);
    return true;
}

} // namespace

Sign orient2d(Vec2 a, Vec2 b, Vec2 c) {
    Z ax = zd(a.x), ay = zd(a.y);
    return to_sign((zd(b.x) - ax) * (zd(c.y) - ay) - (zd(b.y) - ay) * (zd(c.x) - ax));
}

Sign orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    Sign f;
    if (float_det_sign({&b, &a}, {&c, &a}, {&d, &a}, f)) return f;
    ZVec za = zv(a);
    return to_sign(det(sub(zv(b), za), sub(zv(c), za), sub(zv(d), za)));
}

Sign orient_dir(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& v) {
    Sign f;
    if (float_det_sign({&b, &a}, {&c, &a}, {&v, nullptr}, f)) return f;
    ZVec za = zv(a);
    return to_sign(dt(crs(sub(zv(b), za), sub(zv(c), za)), zv(v)));
}

Sign ray_side(const Vec3& a, const Vec3& b, const Vec3& o, const Vec3& d) {
    Sign f;
    if (float_det_sign({&a, &o}, {&b, &o}, {&d, nullptr}, f)) return f;
    ZVec zo = zv(o);
    return to_sign(det(sub(zv(a), zo), sub(zv(b), zo), zv(d)));
}

Sign orient_edges(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& p) {
    Sign f;
    if (float_det_sign({&b, &a}, {&d, &c}, {&p, &a}, f)) return f;
    ZVec za = zv(a);
    return to_sign(det(sub(zv(b), za), sub(zv(d), zv(c)), sub(zv(p), za)));
}

Sign det_dir(const Vec3& a, const Vec3& b, const Vec3& v, const Vec3& w) {
    Sign f;
    if (float_det_sign({&b, &a}, {&v, nullptr}, {&w, nullptr}, f)) return f;
    return to_sign(det(sub(zv(b), zv(a)), zv(v), zv(w)));
}

Sign det3(const Vec3& u, const Vec3& v, const Vec3& w) {
    Sign f;
    if (float_det_sign({&u, nullptr}, {&v, nullptr}, {&w, nullptr}, f)) return f;
    return to_sign(det(zv(u), zv(v), zv(w)));
}

Sign cross_dot(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e,
               const Vec3& f) {
    ZVec za = zv(a), zd_ = zv(d);
    ZVec n1 = crs(sub(zv(b), za), sub(zv(c), za));
    ZVec n2 = crs(sub(zv(e), zd_), sub(zv(f), zd_));
    return to_sign(dt(n1, n2));
}

Sign closed_volume(const Vec3* p, const int (*tris)[3], std::size_t ntris) {
    ZVec p0 = zv(p[0]);
    Z sum(0);
    for (std::size_t t = 0; t < ntris; ++t)
        sum = sum + det(sub(zv(p[tris[t][0]]), p0), sub(zv(p[tris[t][1]]), p0),
                        sub(zv(p[tris[t][2]]), p0));
    return to_sign(sum);
}

// Section 4.1 / HARD-PARTS §4: t_i = n_i / D_i with n_i = N_i.(a_i - o), D_i = N_i.d; the sign
// of t_1 - t_2 is sign(D_1 D_2) times the first non-zero coefficient of n_1 D_2 - n_2 D_1 as a
// polynomial in the perturbation parameter eps.
Sign compare_hits(const Triangle3& f1, const Triangle3& f2, const Vec3& o, const Vec3& d,
                  const Vec3& p1, const Vec3& p2, bool move_origin) {
    ZVec zo = zv(o), zdir = zv(d), zp1 = zv(p1), zp2 = zv(p2);
    ZVec a1 = zv(f1.a), a2 = zv(f2.a);
    ZVec n1 = crs(sub(zv(f1.b), a1), sub(zv(f1.c), a1));
    ZVec n2 = crs(sub(zv(f2.b), a2), sub(zv(f2.c), a2));
    Z num1 = dt(n1, sub(a1, zo)), num2 = dt(n2, sub(a2, zo));
    Z den1 = dt(n1, zdir), den2 = dt(n2, zdir);
    Sign dsign = to_sign(den1) * to_sign(den2);
    VO_CHECK_MSG(dsign != Sign::zero, "compare_hits: ray parallel to a face plane");
    Z c[3];
    c[0] = num1 * den2 - num2 * den1;
    if (move_origin) { // n_i(eps) = n_i - eps N_i.p1 - eps^2 N_i.p2, D_i constant
        c[1] = dt(n2, zp1) * den1 - dt(n1, zp1) * den2;
        c[2] = dt(n2, zp2) * den1 - dt(n1, zp2) * den2;
    } else { // D_i(eps) = D_i + eps N_i.p1 + eps^2 N_i.p2, n_i constant
        c[1] = num1 * dt(n2, zp1) - num2 * dt(n1, zp1);
        c[2] = num1 * dt(n2, zp2) - num2 * dt(n1, zp2);
    }
    for (const Z& ci : c) {
        Sign s = to_sign(ci);
        if (s != Sign::zero) return s * dsign;
    }
    return Sign::zero;
}

namespace {

// The exact value of the audited polynomial (AuditPoly), before its factor.
Z audit_value(const AuditInputs& in) {
    auto P = [&](int k) { return zv(in.p[static_cast<std::size_t>(k)]); };
    switch (in.poly) {
    case AuditPoly::orient2d: {
        ZVec a = P(0), b = P(1), c = P(2);
        return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    }
    case AuditPoly::orient3d:
        return det(sub(P(1), P(0)), sub(P(2), P(0)), sub(P(3), P(0)));
    case AuditPoly::orient_dir:
        return dt(crs(sub(P(1), P(0)), sub(P(2), P(0))), P(3));
    case AuditPoly::ray_side:
        return det(sub(P(0), P(2)), sub(P(1), P(2)), P(3));
    case AuditPoly::det_dir:
        return det(sub(P(1), P(0)), P(2), P(3));
    case AuditPoly::cross_dot:
        return dt(crs(sub(P(1), P(0)), sub(P(2), P(0))), crs(sub(P(4), P(3)), sub(P(5), P(3))));
    case AuditPoly::orient_edges:
        return det(sub(P(1), P(0)), sub(P(3), P(2)), sub(P(4), P(0)));
    case AuditPoly::plane_hits: {
        ZVec o = P(6), d = P(7);
        ZVec n1 = crs(sub(P(1), P(0)), sub(P(2), P(0))), n2 = crs(sub(P(4), P(3)), sub(P(5), P(3)));
        return dt(n1, sub(P(0), o)) * dt(n2, d) - dt(n2, sub(P(3), o)) * dt(n1, d);
    }
    case AuditPoly::hit_difference: // quotients: audit_quotient
    case AuditPoly::hit_t:
    case AuditPoly::inverse_hit_t:
    case AuditPoly::none:
        break;
    }
    return Z(0);
}

// The audited value as a quotient num / den with den > 0; for the polynomials den = 1 and `unit`
// is set, so that comparisons skip the multiplication by den. False when the quotient is
// undefined (den = 0) or the site states no polynomial.
struct Quotient {
    Z num, den;
    bool unit = false;
};

bool audit_quotient(const AuditInputs& in, Quotient& q) {
    Z& num = q.num;
    Z& den = q.den;
    auto P = [&](int k) { return zv(in.p[static_cast<std::size_t>(k)]); };
    switch (in.poly) {
    case AuditPoly::none:
        return false;
    case AuditPoly::hit_t:
    case AuditPoly::inverse_hit_t: {
        // t = N.(a - o) / N.d, or -1 / t = -N.d / N.(a - o)
        ZVec n = crs(sub(P(1), P(0)), sub(P(2), P(0)));
        num = dt(n, sub(P(0), P(3))), den = dt(n, P(4));
        if (in.poly == AuditPoly::inverse_hit_t) std::swap(num, den), num = -num;
        break;
    }
    case AuditPoly::hit_difference: {
        // t1 - t2 = (n1 D2 - n2 D1) / (D1 D2)
        ZVec o = P(6), d = P(7);
        ZVec n1 = crs(sub(P(1), P(0)), sub(P(2), P(0))), n2 = crs(sub(P(4), P(3)), sub(P(5), P(3)));
        Z D1 = dt(n1, d), D2 = dt(n2, d);
        num = dt(n1, sub(P(0), o)) * D2 - dt(n2, sub(P(3), o)) * D1, den = D1 * D2;
        break;
    }
    default:
        num = audit_value(in), den = Z(1), q.unit = true;
        break;
    }
    if (to_sign(den) == Sign::zero) return false;
    num = Z(in.factor) * num;
    if (to_sign(den) == Sign::negative) num = -num, den = -den;
    return true;
}

// z * den, without the multiplication for the polynomials' den = 1.
Z times(double z, const Quotient& q) {
    return q.unit ? zd(z) : zd(z) * q.den;
}

int quotient_position(const Quotient& q, double lo, double hi) {
    if (to_sign(q.num - times(lo, q)) == Sign::negative) return -1;
    if (to_sign(q.num - times(hi, q)) == Sign::positive) return 1;
    return 0;
}

} // namespace

int audit_position(const AuditInputs& in, double lo, double hi) {
    Quotient q;
    if (!audit_quotient(in, q)) return 0;
    return quotient_position(q, lo, hi);
}

AuditCheck audit_check(const AuditInputs& in, double value, double slack) {
    Quotient q;
    if (!audit_quotient(in, q)) return {};
    AuditCheck c;
    c.position = quotient_position(q, value - slack, value + slack);
    c.error = std::fabs(CGAL::to_double(q.num - times(value, q)));
    if (!q.unit) c.error /= CGAL::to_double(q.den);
    return c;
}

} // namespace vo::exact
