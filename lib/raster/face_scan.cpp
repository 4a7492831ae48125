#include "raster/face_scan.h"

#include "raster/coverage.h"
#include "raster/plane_hits.h"
#include "raster/scan_detail.h"

#include <cmath>
#include <limits>

namespace vo {

namespace {

using bounds::gamma;
using scan_detail::in_range;
using scan_detail::round_up;
constexpr double kU = bounds::kUnitRoundoff;
constexpr double kInf = std::numeric_limits<double>::infinity();

// |a| + (w - 1) |b| + (h - 1) |c|: the largest magnitude of the affine terms over the image.
double affine_max(const PixelGrid& g, double a, double b, double c) {
    return std::fabs(a) + static_cast<double>(g.width() - 1) * std::fabs(b) +
           static_cast<double>(g.height() - 1) * std::fabs(c);
}

} // namespace

void FaceScan::setup(const PixelGrid& grid, const Vec3& a, const Vec3& b, const Vec3& c,
                     Sign facing, bool keys) {
    grid_ = &grid;
    v_[0] = a, v_[1] = b, v_[2] = c;
    facing_ = facing;
    sigma_ = facing == Sign::positive ? -1.0 : 1.0;
    perspective_ = grid.perspective();
    owns_tie_[0] = owns_tie_[1] = owns_tie_[2] = -1;
    key_err_ = kInf;
    if (perspective_)
        setup_perspective(keys);
    else
        setup_orthographic(keys);
}

// Perspective, edge (p, q): sigma E = sigma G.d, G = (p - e) x (q - e), d = v(i, j) the pixel
// ray's direction. G~ = fl((p - e) x (q - e)) errs by at most gamma5 Gabs (4 roundings per
// monomial of the exact factors; Gabs = |p1| + |p2| per component from the same rounded
// products, so also Gabs >= |G~|), and with the model M(i, j) = origin + i step_i + j step_j,
// X = extent >= |M|, D = deviation >= |d - M|:
//   sigma E - e_k = sigma (G - G~).d + sigma G~.(d - M) + (sigma G~.M - (a + i b + j c))
//                   + ((a + i b + j c) - e_k),
// bounded by gamma5 Gabs.(X + D) + |G~|.D + gamma3 |G~|.X (the three dot products a, b, c)
// + gamma4 |G~|.X (e_k's four roundings of terms at most |G~|.X (1 + gamma3)):
//   err_k = Gabs.(gamma8 X + D + gamma5 (X + D)) (|G~| <= Gabs), rounded up.
//
// The key: S = sigma N.d is the sum of the three sigma E_k exactly (N = sum of the G_k), its
// value fl(fl(e_0 + e_1) + e_2) errs by eS = sum err_k + gamma2 Smax, Smax bounding the sum of
// the |e_k|. With n = sigma N.(a - e), N = (b - a) x (c - a) (for sigma = -1 from the swapped
// differences, exactly -N) (> 0 wherever a pixel is covered,
// as t = n / S > 0), n~ its value within en (8 roundings per monomial, gamma9 with the
// magnitudes of the rounded factors) and key~ = fl(S~ fl(-1 / n~)) for key = -S / n = -1 / t:
//   |key - key~| <= eS / (n~ - en) + Smax en / ((n~ - en) n~) + gamma2 Smax / n~,
// with 1 / (n~ - en) <= (1 / n~)(1 + 2 en / n~) for n~ > 2 en; infinite otherwise.
void FaceScan::setup_perspective(bool keys) {
    const PixelModel& m = grid_->model();
    const Vec3& eye = grid_->camera().eye();
    const Vec3 w = gamma(8) * m.extent + m.deviation + gamma(5) * (m.extent + m.deviation);
    const Vec3 A[3] = {v_[0] - eye, v_[1] - eye, v_[2] - eye};
    const double fmax = detail::nan_max(
        detail::max_abs3(A[0]), detail::nan_max(detail::max_abs3(A[1]), detail::max_abs3(A[2])));
    const bool ok = bounds::factor_in_range(fmax);
    const double wi = static_cast<double>(grid_->width() - 1),
                 hj = static_cast<double>(grid_->height() - 1);
    // sigma E_k = det(P, Q, d) with (P, Q) = (A_k, A_k+1), or (A_k+1, A_k) for sigma = -1: the
    // swap negates every product difference exactly.
    const bool swap = sigma_ < 0;
    double sum_err = 0, smax = 0;
    for (int k = 0; k < 3; ++k) {
        const Vec3 &P = swap ? A[(k + 1) % 3] : A[k], &Q = swap ? A[k] : A[(k + 1) % 3];
        const double p1 = P.y * Q.z, p2 = P.z * Q.y, p3 = P.z * Q.x, p4 = P.x * Q.z, p5 = P.x * Q.y,
                     p6 = P.y * Q.x;
        const Vec3 g{p1 - p2, p3 - p4, p5 - p6};
        const Vec3 gabs{std::fabs(p1) + std::fabs(p2), std::fabs(p3) + std::fabs(p4),
                        std::fabs(p5) + std::fabs(p6)}; // >= |G~| componentwise
        Edge& e = e_[k];
        e.a = dot(g, m.origin), e.b = dot(g, m.step_i), e.c = dot(g, m.step_j);
        e.err = round_up(dot(gabs, w));
        sum_err += e.err;
        smax += (std::fabs(e.a) + wi * std::fabs(e.b)) + hj * std::fabs(e.c);
    }
    if (!ok || !std::isfinite(sum_err + smax)) // also NaN: every decision exact
        for (Edge& e : e_) e.err = kInf;
    if (!keys) return;
    smax *= 1.0 + gamma(8);
    const Vec3 B = swap ? v_[2] - v_[0] : v_[1] - v_[0], C = swap ? v_[1] - v_[0] : v_[2] - v_[0];
    const double n1 = B.y * C.z, n2 = B.z * C.y, n3 = B.z * C.x, n4 = B.x * C.z, n5 = B.x * C.y,
                 n6 = B.y * C.x;
    const Vec3 nabs{std::fabs(n1) + std::fabs(n2), std::fabs(n3) + std::fabs(n4),
                    std::fabs(n5) + std::fabs(n6)};
    const double num = dot(Vec3{n1 - n2, n3 - n4, n5 - n6}, A[0]);
    const double en = round_up(gamma(9) * dot(nabs, abs(A[0])));
    const double inv = 1.0 / num;
    key_scale_ = -inv;
    const double es = sum_err + gamma(2) * smax;
    key_err_ =
        round_up((es + smax * en * inv) * (inv * (1.0 + 2.0 * en * inv)) + gamma(2) * smax * inv);
    if (!ok || !std::isfinite(sum_err + smax)) key_err_ = kInf;
    if (!(num > 2.0 * en) || !std::isfinite(key_err_)) key_err_ = kInf;
}

// Orthographic, edge (p, q): sigma E = sigma Mv.(p - o), Mv = (q - p) x f, o = v(i, j) the pixel
// ray's origin. With P~ = fl(p - origin) (|p - origin| <= Pd = |P~| (1 + 2u)):
//   a = sigma Mv~.P~, b = -sigma Mv~.step_i, c = -sigma Mv~.step_j, and as for perspective
//   err_k = |Mv~|.(gamma8 (Pd + X) + D) + Mvabs.(gamma5 (Pd + X + D))
// (Mv~ 3 roundings per monomial, the rounding of P~ inside gamma8). The key t = N.(a - o) / (N.f)
// has its numerator L evaluated the same way (N~ with 4 roundings: gamma6 for its Nabs term);
// with den~ = fl(N~.f) within eD (7 roundings) and key~ = fl(L~ fl(1 / den~)):
//   |key - key~| <= (eL + Lmax eD / |den~|) / (|den~| - eD) + gamma2 Lmax / |den~|.
void FaceScan::setup_orthographic(bool keys) {
    const PixelModel& m = grid_->model();
    const Vec3& f = grid_->camera().forward();
    auto affine = [&](const Vec3& g, const Vec3& gabs, const Vec3& p, double sign, int k_abs,
                      double& a, double& b, double& c) {
        Vec3 P = p - m.origin;
        Vec3 pd = abs(P) * (1.0 + 2.0 * kU);
        a = sign * dot(g, P), b = -sign * dot(g, m.step_i), c = -sign * dot(g, m.step_j);
        double err = dot(abs(g), gamma(8) * (pd + m.extent) + m.deviation) +
                     dot(gabs, gamma(k_abs) * (pd + m.extent + m.deviation));
        bool ok = bounds::factor_in_range(max_abs(P)) || max_abs(P) == 0.0;
        return ok && std::isfinite(a + b + c) ? round_up(err) : kInf;
    };
    for (int k = 0; k < 3; ++k) {
        const Vec3& p = v_[k];
        Vec3 Q = v_[(k + 1) % 3] - p;
        Vec3 g = cross(Q, f);
        Edge& e = e_[k];
        e.err = affine(g, cross_magnitude(Q, f), p, sigma_, 5, e.a, e.b, e.c);
        if (!in_range(Q, f)) e.err = kInf;
    }
    if (!keys) return;
    const Vec3 B = v_[1] - v_[0], C = v_[2] - v_[0];
    const Vec3 n = cross(B, C), nabs = cross_magnitude(B, C);
    const double el = affine(n, nabs, v_[0], 1.0, 6, key_a_, key_b_, key_c_);
    const double lmax = affine_max(*grid_, key_a_, key_b_, key_c_) * (1.0 + gamma(8));
    const double den = dot(n, f), ed = round_up(gamma(7) * dot(nabs, abs(f)));
    const double ad = std::fabs(den);
    key_scale_ = 1.0 / den;
    key_err_ = ad > ed && in_range(B, C)
                   ? round_up((el + lmax * ed / ad) / (ad - ed) + gamma(2) * lmax / ad)
                   : kInf;
    if (!std::isfinite(key_err_)) key_err_ = kInf;
}

// The exact sign of edge k at pixel (i, j) on the pixel's own ray (as TriangleScan decides it).
bool FaceScan::inside_uncertain(int k, int i, int j, double value, ExactContext& ctx,
                                bool& tie) const {
    const Vec3 &p = v_[k], &q = v_[(k + 1) % 3];
    Sign s = pixel_edge_sign(*grid_, p, q, sigma_, i, j, value, e_[k].err,
                             "A-buffer edge function ray_side(p, q, o, d) times -facing", ctx);
    if (s != Sign::zero) return s == Sign::positive;
    tie = true;
    if (owns_tie_[k] < 0) owns_tie_[k] = edge_owns_tie(grid_->camera(), p, q, facing_, ctx) ? 1 : 0;
    return owns_tie_[k] != 0;
}

} // namespace vo
