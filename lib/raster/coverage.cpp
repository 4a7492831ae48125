#include "raster/coverage.h"

#include "core/check.h"
#include "raster/plane_hits.h"
#include "raster/scan_detail.h"

#include <algorithm>
#include <limits>

namespace vo {

namespace {

using bounds::gamma;
using scan_detail::in_range;
using scan_detail::round_up;
constexpr double kU = bounds::kUnitRoundoff;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Decision threshold from an error bound: |E~| > T implies |E~| - u|E~| > B.
double threshold(double b) {
    return b * (1.0 + 4.0 * kU) / (1.0 - kU);
}

struct Pt {
    double x, y;
};

// Clips a convex polygon by h0 + h1 X + h2 Y >= -slack (Sutherland-Hodgman, one plane).
int clip_polygon(const Pt* in, int n, const double h[3], double slack, Pt* out) {
    int m = 0;
    for (int k = 0; k < n; ++k) {
        const Pt &p = in[k], &q = in[(k + 1) % n];
        double vp = h[0] + h[1] * p.x + h[2] * p.y + slack;
        double vq = h[0] + h[1] * q.x + h[2] * q.y + slack;
        if (vp >= 0) out[m++] = p;
        if ((vp >= 0) != (vq >= 0)) {
            double s = vp / (vp - vq);
            out[m++] = {p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)};
        }
    }
    return m;
}

} // namespace

bool TriangleScan::setup(const PixelGrid& grid, const Vec3& a, const Vec3& b, const Vec3& c,
                         const PixelRect& clip, ExactContext& ctx) {
    return setup(grid, a, b, c, clip, grid.camera().facing(a, b, c, ctx), nullptr, ctx);
}

bool TriangleScan::setup(const PixelGrid& grid, const Vec3& a, const Vec3& b, const Vec3& c,
                         const PixelRect& clip, Sign facing, const PixelRect* hint,
                         ExactContext& ctx, bool depth) {
    grid_ = &grid;
    v_[0] = a, v_[1] = b, v_[2] = c;
    facing_ = facing;
    if (facing_ == Sign::zero) return false;
    sigma_ = facing_ == Sign::positive ? -1.0 : 1.0;
    if (!setup_edges()) return false;
    if (hint) {
        rect_ = hint->intersect(clip);
        if (rect_.empty()) return false;
    } else if (!setup_rect(clip)) {
        return false;
    }
    setup_columns();
    for (Edge& e : e_) e.bound = ctx.policy.fast_bound(PredicateKind::pixel_edge, e.bound);
    depth_ = depth;
    if (depth) setup_depth();
    return true;
}

// Perspective, direction perturbed by eps r - eps^2 u: E' = G.r, then -G.u. Orthographic,
// origin perturbed likewise: E' = -r.M, then u.M with M = (q - p) x f.
bool edge_owns_tie(const Camera& cam, const Vec3& p, const Vec3& q, Sign facing,
                   ExactContext& ctx) {
    Sign tie;
    if (cam.perspective()) {
        tie = ray_side(p, q, cam.eye(), cam.right(), ctx);
        if (tie == Sign::zero) tie = -ray_side(p, q, cam.eye(), cam.up(), ctx);
    } else {
        tie = -det_dir(p, q, cam.forward(), cam.right(), ctx);
        if (tie == Sign::zero) tie = det_dir(p, q, cam.forward(), cam.up(), ctx);
    }
    return tie == -facing;
}

// The top-left tie-break of edge k, computed the first time a centre falls exactly on it.
bool TriangleScan::owns_tie(int k, ExactContext& ctx) const {
    const Edge& e = e_[k];
    if (e.owns_tie < 0)
        e.owns_tie = edge_owns_tie(grid_->camera(), v_[k], v_[(k + 1) % 3], facing_, ctx) ? 1 : 0;
    return e.owns_tie != 0;
}

// Edge functions and their image-plane forms (the tie-breaks are computed lazily).
bool TriangleScan::setup_edges() {
    const Camera& cam = grid_->camera();
    const Vec3 &eye = cam.eye(), &f = cam.forward(), &r = cam.right(), &u = cam.up();
    for (int k = 0; k < 3; ++k) {
        const Vec3 &p = v_[k], &q = v_[(k + 1) % 3];
        Edge& e = e_[k];
        e.owns_tie = -1;
        if (cam.perspective()) {
            Vec3 A = p - eye, B = q - eye;
            e.g = cross(A, B), e.gabs = cross_magnitude(A, B);
            e.h[0] = dot(e.g, f), e.h[1] = dot(e.g, r), e.h[2] = dot(e.g, u);
            e.err = in_range(A, B) ? 0.0 : kInf;
        } else {
            Vec3 B = q - p;
            e.g = cross(B, f), e.gabs = cross_magnitude(B, f);
            e.h[0] = dot(e.g, p - eye), e.h[1] = -dot(e.g, r), e.h[2] = -dot(e.g, u);
            e.err = in_range(B, f) ? 0.0 : kInf;
        }
        if (!std::isfinite(e.h[0] + e.h[1] + e.h[2])) return false;
    }
    return true;
}

// The covered region is {X, Y : sigma E_k(X, Y) > 0, k = 0..2} in the image plane: clip the
// clip rectangle by the three half-planes, relaxed by a margin far above their rounding error,
// and pad the result by a pixel. The exact per-pixel test decides; this only bounds the scan.
// The error of h~ is not relative to |h|: G~ = fl((p - e) x (q - e)) errs by up to ~gamma5 of
// its monomials' magnitudes (gabs), which dwarf |G| when the edge's line passes within rounding
// of the eye (fuzz campaign seed 99, case 915: an eye 1e-17 from an edge of the cell around it
// lost a pixel of that cell's exit). So the margin is 1e-9 of both magnitudes.
// The magnitude of the monomials behind h = (G.f, G.r, G.u) (perspective; orthographic
// (M.(p - e), -M.r, -M.u)) over the clip rectangle: the scale of h's rounding error.
double TriangleScan::monomial_magnitude(const Edge& e, const Vec3& p, double xm, double ym) const {
    const Camera& cam = grid_->camera();
    const double h0 =
        cam.perspective() ? dot(e.gabs, abs(cam.forward())) : dot(e.gabs, abs(p - cam.eye()));
    return h0 + dot(e.gabs, abs(cam.right())) * (xm + 1) + dot(e.gabs, abs(cam.up())) * (ym + 1);
}

bool TriangleScan::setup_rect(const PixelRect& clip) {
    if (clip.empty()) return false;
    double xa = grid_->x_of(clip.x0), xb = grid_->x_of(clip.x1);
    double ya = grid_->y_of(clip.y1), yb = grid_->y_of(clip.y0);
    Pt poly[2][8] = {{{xa, ya}, {xb, ya}, {xb, yb}, {xa, yb}}};
    int n = 4, cur = 0;
    const double xm = std::fmax(std::fabs(xa), std::fabs(xb)),
                 ym = std::fmax(std::fabs(ya), std::fabs(yb));
    for (int k = 0; k < 3 && n > 0; ++k) {
        const Edge& e = e_[k];
        double h[3] = {sigma_ * e.h[0], sigma_ * e.h[1], sigma_ * e.h[2]};
        double mag = std::fabs(h[0]) + std::fabs(h[1]) * (xm + 1) + std::fabs(h[2]) * (ym + 1);
        double slack = 1e-9 * (mag + monomial_magnitude(e, v_[k], xm, ym)); // >> h's rounding
        n = clip_polygon(poly[cur], n, h, slack, poly[1 - cur]);
        cur = 1 - cur;
    }
    if (n == 0) return false;
    double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
    for (int k = 0; k < n; ++k) {
        x0 = std::fmin(x0, poly[cur][k].x), x1 = std::fmax(x1, poly[cur][k].x);
        y0 = std::fmin(y0, poly[cur][k].y), y1 = std::fmax(y1, poly[cur][k].y);
    }
    auto clampi = [](double v, int lo, int hi) {
        if (!(v > lo)) return lo; // also NaN
        if (!(v < hi)) return hi;
        return static_cast<int>(v);
    };
    rect_.x0 = clampi(std::floor(grid_->column_at(x0)) - 1, clip.x0, clip.x1);
    rect_.x1 = clampi(std::ceil(grid_->column_at(x1)) + 1, clip.x0, clip.x1);
    rect_.y0 = clampi(std::floor(grid_->row_at(y1)) - 1, clip.y0, clip.y1);
    rect_.y1 = clampi(std::ceil(grid_->row_at(y0)) + 1, clip.y0, clip.y1);
    return !rect_.empty();
}

// Per-column parts of the edge functions and their error bounds.
//
// Perspective, E = G.d with d = fl(X_i + Y_j) (the pixel ray), E~ = fl(fl(G~.X_i) + fl(G~.Y_j)):
//   |E - E~| <= |G - G~|.|d| + |G~|.|d - X_i - Y_j| + gamma3 |G~|.(|X_i| + |Y_j|) + u|E~|
//            <= gamma5 Gabs.Dm + u |G~|.Dm + gamma3 |G~|.(Xm + Ym) + u|E~|,
// Dm = (Xm + Ym)(1 + 2u) bounding |d|, Xm, Ym the grid maxima (G~ has 4 roundings per monomial;
// gamma5 also covers Gabs being computed from rounded factors).
// Orthographic, E = M.(a - o), o = fl(X_i + Y_j) (X_i includes the eye), M = (b - a) x f:
//   with D_i = fl(a - X_i), E~ = fl(fl(M~.D_i) - fl(M~.Y_j)):
//   |E - E~| <= gamma4 Mabs.(Dm + Ym + u Om)(1 + u) + u |M~|.(Dm + Om)
//               + gamma3 |M~|.Dm + gamma3 |M~|.Ym + u|E~|,
// Dm the maximum |D_i| over the columns, Om = (Xm + Ym)(1 + 2u) bounding |o|.
void TriangleScan::setup_columns() {
    const int w = rect_.x1 - rect_.x0 + 1;
    const Vec3 &xm = grid_->column_max(), &ym = grid_->row_max();
    const Vec3 dm = (xm + ym) * (1.0 + 2.0 * kU);
    for (int k = 0; k < 3; ++k) {
        Edge& e = e_[k];
        auto& col = col_val_[k];
        col.resize(static_cast<std::size_t>(w));
        Vec3 ga = abs(e.g);
        if (grid_->perspective()) {
            for (int x = 0; x < w; ++x)
                col[static_cast<std::size_t>(x)] = sigma_ * dot(e.g, grid_->column(rect_.x0 + x));
            e.err += gamma(5) * dot(e.gabs, dm) + kU * dot(ga, dm) + gamma(3) * dot(ga, xm + ym);
        } else {
            Vec3 dmax;
            const Vec3& p = v_[k];
            for (int x = 0; x < w; ++x) {
                Vec3 d = p - grid_->column(rect_.x0 + x);
                dmax = max(dmax, abs(d));
                col[static_cast<std::size_t>(x)] = sigma_ * dot(e.g, d);
            }
            col_dmax_[k] = dmax;
            e.err += gamma(4) * dot(e.gabs, (dmax + ym + kU * dm) * (1.0 + kU)) +
                     kU * dot(ga, dmax + dm) + gamma(3) * dot(ga, dmax) + gamma(3) * dot(ga, ym);
        }
        e.err = round_up(e.err);
        e.bound = threshold(e.err);
    }
}

// Depth t = num / den along the pixel ray, N = (b - a) x (c - a) (4 roundings per monomial).
// Perspective: num = N.(a - e) constant (8 roundings), den = N.d = sum of the edge values.
// Orthographic: den = N.f constant (7 roundings), num = N.(a - o) per pixel, bounded as an
// orthographic edge function with gamma5 for N's extra rounding.
void TriangleScan::setup_depth() {
    const Camera& cam = grid_->camera();
    const Vec3& a = v_[0];
    Vec3 B = v_[1] - a, C = v_[2] - a;
    n_ = cross(B, C);
    Vec3 nabs = cross_magnitude(B, C);
    if (cam.perspective()) {
        Vec3 ae = a - cam.eye();
        num_ = sigma_ * dot(n_, ae);
        num_err_ = round_up(gamma(8) * dot(nabs, abs(ae)));
        return;
    }
    const Vec3& f = cam.forward();
    den_ = dot(n_, f);
    den_err_ = round_up(gamma(7) * dot(nabs, abs(f)));
    const int w = rect_.x1 - rect_.x0 + 1;
    col_num_.resize(static_cast<std::size_t>(w));
    Vec3 dmax;
    for (int x = 0; x < w; ++x) {
        Vec3 d = a - grid_->column(rect_.x0 + x);
        dmax = max(dmax, abs(d));
        col_num_[static_cast<std::size_t>(x)] = dot(n_, d);
    }
    const Vec3 &xm = grid_->column_max(), &ym = grid_->row_max();
    const Vec3 om = (xm + ym) * (1.0 + 2.0 * kU);
    Vec3 na = abs(n_);
    num_bound_ =
        round_up(gamma(5) * dot(nabs, (dmax + ym + kU * om) * (1.0 + kU)) +
                 kU * dot(na, dmax + om) + gamma(3) * dot(na, dmax) + gamma(3) * dot(na, ym));
}

PixelHit TriangleScan::hit(int i, int j, const double (&val)[3]) const {
    if (grid_->perspective()) {
        double den = val[0] + val[1] + val[2];
        double eD = e_[0].err + e_[1].err + e_[2].err +
                    gamma(3) * (std::fabs(val[0]) + std::fabs(val[1]) + std::fabs(val[2]));
        double t = num_ / den;
        double err =
            den > eD ? (num_err_ + std::fabs(t) * eD) / (den - eD) + kU * std::fabs(t) : kInf;
        return {t, err * (1.0 + 8.0 * kU)};
    }
    double num = col_num_[static_cast<std::size_t>(i - rect_.x0)] - dot(n_, grid_->row(j));
    double num_err = num_bound_ + kU * std::fabs(num);
    double t = num / den_;
    double ad = std::fabs(den_);
    double err = ad > den_err_
                     ? (num_err + std::fabs(t) * den_err_) / (ad - den_err_) + kU * std::fabs(t)
                     : kInf;
    return {t, err * (1.0 + 8.0 * kU)};
}

Sign pixel_edge_sign(const PixelGrid& grid, const Vec3& p, const Vec3& q, double sigma, int i,
                     int j, double value, double bound, const char* site, ExactContext& ctx) {
    return decide( // the value is already multiplied by sigma (float_only: its sign)
        ctx, PredicateKind::pixel_edge, value, bound,
        [&] {
            Ray ray = grid.ray(i, j);
            Sign e = exact::ray_side(p, q, ray.origin, ray.dir); // det(p - o, q - o, d)
            return sigma < 0 ? -e : e;
        },
        [&] {
            Ray ray = grid.ray(i, j);
            return AuditInputs{site, {p, q, ray.origin, ray.dir}, AuditPoly::ray_side, sigma};
        });
}

// The exact sign of edge k at pixel (i, j), for a value the filter could not decide.
bool TriangleScan::inside_uncertain(int k, int i, int j, double value, ExactContext& ctx,
                                    bool& tie) const {
    tie = false;
    Sign s =
        pixel_edge_sign(*grid_, v_[k], v_[(k + 1) % 3], sigma_, i, j, value, threshold(e_[k].err),
                        "edge function ray_side(p, q, o, d) times -facing", ctx);
    if (s == Sign::zero) return tie = true, owns_tie(k, ctx);
    return s == Sign::positive;
}

bool TriangleScan::covers(int i, int j, ExactContext& ctx) const {
    if (i < rect_.x0 || i > rect_.x1 || j < rect_.y0 || j > rect_.y1) return false;
    for (int k = 0; k < 3; ++k) {
        double v = edge_value(k, i, j);
        if (v < -e_[k].bound) return false;
        if (!(v > e_[k].bound) && !inside_uncertain(k, i, j, v, ctx)) return false;
    }
    return true;
}

} // namespace vo
