#pragma once
// Exact coverage of pixel centres by a triangle (SPEC §2, HARD-PARTS §2-3), shared by the
// A-buffer and the renderer.
//
// The pixel ray of (i, j) meets triangle (a, b, c) iff its three edge functions
//   perspective:  E_ab = det(a - e, b - e, d)       (e the eye, d the ray direction)
//   orthographic: E_ab = det(a - o, b - o, f)       (o the ray origin, f the view direction)
// all have the sign sigma = -facing; this includes t > 0 for perspective rays (no clipping at the
// eye plane is needed). A float filter decides each sign (derived bounds in coverage.cpp); the
// rest go to exact::ray_side on the very same doubles.
//
// The top-left rule as a symbolic perturbation: a centre exactly on an edge is decided for the
// ray moved by eps * r - eps^2 * u (eps -> 0+), r and u the camera's right and up vectors: the
// direction (perspective) or the origin (orthographic) moves right, then down. For every edge
// this is a per-triangle constant (the sign of E's derivative along r, then along -u), so a
// centre on an edge shared by two faces belongs to exactly one, and a vertex on a centre to
// exactly one of the faces around it, as with Direct3D/OpenGL's top-left rule. It also means
// every relation found at a pixel is a true occlusion for a real ray (the perturbed one).
#include "predicates/predicates.h"
#include "raster/pixel_grid.h"

#include <array>
#include <cmath>
#include <vector>

namespace vo {

// The approximate ray parameter of a covered pixel's hit with the triangle's plane and a bound
// on its error: |t_exact - t| <= t_err (t_err is +inf when the bound is unknown).
struct PixelHit {
    double t;
    double t_err;
};

// Filtered exact: the top-left rule for edge (p, q) of a triangle with the given facing (not
// zero): whether a pixel centre exactly on the edge's projection belongs to the triangle, i.e.
// whether the edge function's derivative along the perturbation (r, then -u) has the sign
// -facing. TriangleScan and the A-buffer's FaceScan both decide ties with it.
bool edge_owns_tie(const Camera& cam, const Vec3& p, const Vec3& q, Sign facing, ExactContext& ctx);

// Filtered exact: the sign of sigma det(p - o, q - o, d) on pixel (i, j)'s own ray, given its
// float approximation `value` (already times sigma = -facing) within `bound`; counted as
// PredicateKind::pixel_edge, audited under an audit (`site` names the caller). Zero: the centre
// lies on the edge (edge_owns_tie decides). TriangleScan and FaceScan both decide through it.
Sign pixel_edge_sign(const PixelGrid& grid, const Vec3& p, const Vec3& q, double sigma, int i,
                     int j, double value, double bound, const char* site, ExactContext& ctx);

class TriangleScan {
  public:
    // Filtered exact: prepares triangle (a, b, c) for scanning inside `clip`. Returns false when
    // it is edge-on (facing zero: no ray crosses its interior) or covers no pixel of `clip`.
    bool setup(const PixelGrid& grid, const Vec3& a, const Vec3& b, const Vec3& c,
               const PixelRect& clip, ExactContext& ctx);
    // The same, with the facing already known (exactly) and, optionally, a conservative
    // rectangle of the covered pixels (e.g. from projected vertices) that replaces the
    // image-plane clipping.
    // `depth` false skips what PixelHit needs (scan then passes t = t_err = 0).
    bool setup(const PixelGrid& grid, const Vec3& a, const Vec3& b, const Vec3& c,
               const PixelRect& clip, Sign facing, const PixelRect* hint, ExactContext& ctx,
               bool depth = true);

    // Front-facing (positive), back-facing (negative); valid after a successful setup.
    Sign facing() const { return facing_; }
    // Conservative bounding rectangle of the covered pixels (inside clip).
    const PixelRect& rect() const { return rect_; }
    const Vec3& vertex(int k) const { return v_[k]; }

    // Filtered exact: calls fn(i, j, PixelHit) for every pixel centre of rect() that the
    // triangle covers (top-left rule for centres on edges), row by row.
    template <typename Fn>
    void scan(ExactContext& ctx, Fn&& fn) const;

    // The same pixels as scan, without depths: fn(i, j, strict), strict when no edge function
    // of the pixel was exactly zero (the ray crosses the triangle's interior, not an edge or a
    // vertex). Set up with depth false.
    template <typename Fn>
    void scan_strict(ExactContext& ctx, Fn&& fn) const;

    // Filtered exact: whether the triangle covers pixel (i, j) (the same decision as scan).
    bool covers(int i, int j, ExactContext& ctx) const;

  private:
    struct Edge {
        Vec3 g;                  // perspective (a - e) x (b - e); orthographic (b - a) x f
        Vec3 gabs;               // magnitudes of g's monomials
        double err;              // |E - E~| <= err + u |E~| for every pixel of rect()
        double bound;            // |E~| > bound decides the sign (+inf: always exact)
        mutable int8_t owns_tie; // top-left outcome on the edge: -1 not yet computed, 0, 1
        double h[3];             // E ~ h0 + h1 X + h2 Y over the image plane (bounding only)
    };

    // fn(i, j, val, strict) for every covered pixel of rect(), val its three edge values.
    template <bool Strict, typename Fn>
    void scan_rows(ExactContext& ctx, Fn&& fn) const;
    bool setup_edges();
    bool owns_tie(int k, ExactContext& ctx) const;
    bool setup_rect(const PixelRect& clip);
    double monomial_magnitude(const Edge& e, const Vec3& p, double xm, double ym) const;
    void setup_columns();
    void setup_depth();
    // Sign of edge k at pixel (i, j) multiplied by sigma, given its approximate value; `tie` is
    // set when the exact sign is zero (the top-left rule decided).
    bool inside_uncertain(int k, int i, int j, double value, ExactContext& ctx) const {
        bool tie;
        return inside_uncertain(k, i, j, value, ctx, tie);
    }
    bool inside_uncertain(int k, int i, int j, double value, ExactContext& ctx, bool& tie) const;
    double edge_value(int k, int i, int j) const {
        return col_val_[k][static_cast<std::size_t>(i - rect_.x0)] + row_value(k, j);
    }
    double row_value(int k, int j) const;
    PixelHit hit(int i, int j, const double (&val)[3]) const;

    const PixelGrid* grid_ = nullptr;
    Vec3 v_[3];
    Sign facing_ = Sign::zero;
    double sigma_ = 0; // -facing as +-1
    Edge e_[3];
    PixelRect rect_;
    // Per column of rect_: sigma * (g . column(i)) (perspective) or sigma * g . (a - column(i))
    // (orthographic); per-column max |a - column(i)| for the orthographic bound.
    std::vector<double> col_val_[3];
    std::vector<double> col_num_; // orthographic depth numerator per column
    Vec3 col_dmax_[3];
    // Depth: t = num / den. Perspective: num constant, den = sigma * sum of edge values.
    // Orthographic: den constant, num = N.(a - o) per pixel (col_num_ + row part).
    Vec3 n_; // N = (b - a) x (c - a), approximate
    double num_ = 0, num_err_ = 0, den_ = 0, den_err_ = 0;
    double num_bound_ = 0; // orthographic: error bound of the per-pixel numerator
    bool depth_ = true;
};

// ---------------------------------------------------------------------------------------------

inline double TriangleScan::row_value(int k, int j) const {
    const Vec3& y = grid_->row(j);
    double q = dot(e_[k].g, y);
    return grid_->perspective() ? sigma_ * q : -sigma_ * q;
}

// The row loop of scan and scan_strict. With Strict, `strict` tells whether no edge function of
// the pixel was exactly zero; without, it is always true (and the ties are not tracked).
template <bool Strict, typename Fn>
void TriangleScan::scan_rows(ExactContext& ctx, Fn&& fn) const {
    const int w = rect_.x1 - rect_.x0 + 1;
    for (int j = rect_.y0; j <= rect_.y1; ++j) {
        const double q0 = row_value(0, j), q1 = row_value(1, j), q2 = row_value(2, j);
        const double* p0 = col_val_[0].data();
        const double* p1 = col_val_[1].data();
        const double* p2 = col_val_[2].data();
        const double b0 = e_[0].bound, b1 = e_[1].bound, b2 = e_[2].bound; // +inf: exact
        for (int x = 0; x < w; ++x) {
            double val[3] = {p0[x] + q0, p1[x] + q1, p2[x] + q2};
            // Certain outside on any edge: skip. Certain inside on all: covered.
            if (val[0] < -b0 || val[1] < -b1 || val[2] < -b2) continue;
            int i = rect_.x0 + x;
            bool strict = true;
            if (!(val[0] > b0 && val[1] > b1 && val[2] > b2)) {
                bool in = true;
                for (int k = 0; k < 3 && in; ++k) {
                    bool tie = false;
                    if (!(val[k] > e_[k].bound)) in = inside_uncertain(k, i, j, val[k], ctx, tie);
                    if constexpr (Strict) strict = strict && !tie;
                }
                if (!in) continue;
            }
            fn(i, j, val, strict);
        }
    }
}

template <typename Fn>
void TriangleScan::scan(ExactContext& ctx, Fn&& fn) const {
    scan_rows<false>(ctx, [&](int i, int j, const double (&val)[3], bool) {
        fn(i, j, depth_ ? hit(i, j, val) : PixelHit{0.0, 0.0});
    });
}

template <typename Fn>
void TriangleScan::scan_strict(ExactContext& ctx, Fn&& fn) const {
    scan_rows<true>(ctx, [&](int i, int j, const double (&)[3], bool strict) { fn(i, j, strict); });
}

} // namespace vo
