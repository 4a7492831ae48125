#include "exact_insphere.h"

#include "core/check.h"
#include "predicates/predicates.h"

#include <array>
#include <cmath>
#include <gmpxx.h>

namespace vo::test {

namespace {

// x = m 2^k with integer m (|m| < 2^53): returns k (the exponent of the last mantissa bit).
int low_exponent(double x) {
    if (x == 0) return 1 << 20;
    int e = 0;
    double m = std::frexp(x, &e); // x = m 2^e, m in [0.5, 1)
    int64_t mi = static_cast<int64_t>(std::ldexp(m, 53));
    int k = e - 53;
    while ((mi & 1) == 0) mi >>= 1, ++k;
    return k;
}

mpz_class scaled(double x, int k) {
    // x 2^-k is an integer when k is at most x's low exponent.
    if (x == 0) return 0;
    int e = 0;
    double m = std::frexp(x, &e);
    int64_t mi = static_cast<int64_t>(std::ldexp(m, 53));
    int shift = e - 53 - k;
    if (shift < 0) {
        VO_CHECK(mi % (int64_t{1} << -shift) == 0);
        return mpz_class(static_cast<long>(mi / (int64_t{1} << -shift)));
    }
    mpz_class r(static_cast<long>(mi));
    r <<= static_cast<unsigned>(shift);
    return r;
}

mpz_class det3(const mpz_class m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// det of the 4x4 rows (p_i - e, |p_i - e|^2), by expansion along the last column.
mpz_class lifted_det(const mpz_class d[4][3]) {
    mpz_class total = 0;
    for (int r = 0; r < 4; ++r) {
        mpz_class lift = d[r][0] * d[r][0] + d[r][1] * d[r][1] + d[r][2] * d[r][2];
        mpz_class minor[3][3];
        for (int i = 0, row = 0; i < 4; ++i) {
            if (i == r) continue;
            for (int k = 0; k < 3; ++k) minor[row][k] = d[i][k];
            ++row;
        }
        mpz_class term = lift * det3(minor);
        if ((r + 3) % 2 == 0)
            total += term;
        else
            total -= term;
    }
    return total;
}

int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    ExactContext ctx;
    int o = to_int(orient3d(a, b, c, d, ctx));
    VO_CHECK(o != 0);
    return o;
}

} // namespace

int insphere_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e) {
    const Vec3 p[5] = {a, b, c, d, e};
    int k = 1 << 20;
    for (const Vec3& q : p)
        for (int i = 0; i < 3; ++i) k = std::min(k, low_exponent(q[i]));
    if (k == 1 << 20) k = 0;
    mpz_class diff[4][3];
    for (int r = 0; r < 4; ++r)
        for (int i = 0; i < 3; ++i) diff[r][i] = scaled(p[r][i], k) - scaled(e[i], k);
    int s = sgn(lifted_det(diff));
    // For positively oriented (a, b, c, d), a point inside gives a negative determinant.
    return s * orientation(a, b, c, d);
}

int insphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e,
             int64_t* exact_calls) {
    const Vec3 p[4] = {a, b, c, d};
    long double m[4][4], perm_bound = 0;
    for (int r = 0; r < 4; ++r) {
        Vec3 q = p[r] - e;
        m[r][0] = q.x, m[r][1] = q.y, m[r][2] = q.z;
        m[r][3] = static_cast<long double>(q.x) * q.x + static_cast<long double>(q.y) * q.y +
                  static_cast<long double>(q.z) * q.z;
    }
    long double det = 0;
    for (int r = 0; r < 4; ++r) {
        long double minor[3][3];
        for (int i = 0, row = 0; i < 4; ++i) {
            if (i == r) continue;
            for (int k = 0; k < 3; ++k) minor[row][k] = m[i][k];
            ++row;
        }
        long double d3 = minor[0][0] * (minor[1][1] * minor[2][2] - minor[1][2] * minor[2][1]) -
                         minor[0][1] * (minor[1][0] * minor[2][2] - minor[1][2] * minor[2][0]) +
                         minor[0][2] * (minor[1][0] * minor[2][1] - minor[1][1] * minor[2][0]);
        long double a3 =
            std::fabs(minor[0][0]) *
                (std::fabs(minor[1][1] * minor[2][2]) + std::fabs(minor[1][2] * minor[2][1])) +
            std::fabs(minor[0][1]) *
                (std::fabs(minor[1][0] * minor[2][2]) + std::fabs(minor[1][2] * minor[2][0])) +
            std::fabs(minor[0][2]) *
                (std::fabs(minor[1][0] * minor[2][1]) + std::fabs(minor[1][1] * minor[2][0]));
        det += ((r + 3) % 2 == 0 ? 1 : -1) * m[r][3] * d3;
        perm_bound += std::fabs(m[r][3]) * a3;
    }
    // The differences p - e round (relative 2^-53 each); a generous bound on everything after.
    if (std::fabs(det) > 1e-10L * perm_bound) return (det > 0 ? 1 : -1) * orientation(a, b, c, d);
    if (exact_calls) ++*exact_calls;
    return insphere_exact(a, b, c, d, e);
}

DelaunayReport check_delaunay(const Mesh& m, const std::vector<Vec3>& points) {
    DelaunayReport r;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        auto ids = m.cell(c);
        VO_CHECK(ids.size() == 4);
        const Vec3 v[4] = {m.points[ids[0]], m.points[ids[1]], m.points[ids[2]], m.points[ids[3]]};
        ++r.tets;
        for (const Vec3& q : points) {
            if (q == v[0] || q == v[1] || q == v[2] || q == v[3]) continue;
            ++r.checks;
            int s = insphere(v[0], v[1], v[2], v[3], q, &r.exact_calls);
            if (s < 0) ++r.inside;
            if (s == 0) ++r.cospherical;
        }
    }
    return r;
}

std::vector<double> dihedral_angles_deg(const Vec3& a, const Vec3& b, const Vec3& c,
                                        const Vec3& d) {
    using L = long double;
    const Vec3 p[4] = {a, b, c, d};
    std::vector<double> out;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            int other[2], n = 0;
            for (int t = 0; t < 4; ++t)
                if (t != i && t != j) other[n++] = t;
            const int k = other[0], l = other[1];
            // The edge (i, j); the faces (i, j, k) and (i, j, l). Components in long double.
            L e[3], u[3], w[3];
            for (int x = 0; x < 3; ++x) {
                e[x] = L(p[j][x]) - L(p[i][x]);
                u[x] = L(p[k][x]) - L(p[i][x]);
                w[x] = L(p[l][x]) - L(p[i][x]);
            }
            auto cross = [](const L* s, const L* t, L* o) {
                o[0] = s[1] * t[2] - s[2] * t[1];
                o[1] = s[2] * t[0] - s[0] * t[2];
                o[2] = s[0] * t[1] - s[1] * t[0];
            };
            L n1[3], n2[3], x[3];
            cross(e, u, n1), cross(e, w, n2), cross(n1, n2, x);
            L dotn = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
            L sinn = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
            out.push_back(
                static_cast<double>(std::atan2(sinn, dotn) * 180 / 3.14159265358979323846L));
        }
    return out;
}

} // namespace vo::test
