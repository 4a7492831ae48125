#pragma once
// Exact coverage of pixel centres by one exterior triangle, for the A-buffer (paper section 4.1):
// the same decisions as TriangleScan (raster/coverage.h, SPEC §2: every edge function's exact
// sign, the top-left rule for centres on an edge), with a set-up of a few dozen operations per
// triangle and a per-pixel filter of a multiply and an add per edge, for the A-buffer's many
// small triangles.
//
// Each edge function sigma E_k(i, j) (sigma = -facing) is evaluated as the affine function
//   e_k(i, j) = fl(fl(a_k + fl(j c_k)) + fl(i b_k))
// of the pixel indices, a_k, b_k, c_k the edge's coefficients on the grid's affine model of the
// pixel rays (PixelModel); err_k bounds |sigma E_k - e_k| over the whole image (derivation in
// face_scan.cpp). |e_k| > err_k decides the sign; otherwise exact::ray_side on the pixel's own
// ray of doubles decides, counted as PredicateKind::pixel_edge (through decide(), so that an
// audit re-decides every sign and checks e_k against its bound).
//
// The depth key of a covered pixel is an increasing function of the ray parameter t of the hit
// with the triangle's plane, evaluated with a bound: perspective key = -1/t = -(sum of the edge
// values) / (sigma N.(a - e)), orthographic key = t = N.(a - o) / (N.f), the numerator again
// affine in (i, j). Keys of two triangles on one pixel ray compare exactly when they differ by
// more than the sum of their bounds; otherwise exact::compare_hits decides.
#include "predicates/predicates.h"
#include "raster/pixel_grid.h"

namespace vo {

class FaceScan {
  public:
    // Approximate set-up with derived bounds: triangle (a, b, c) with its exact facing (not
    // zero). Inputs far outside the filters' range give infinite bounds (every decision exact).
    // Without `keys` only the edge functions are set up (scan_strict; key_error() is +inf).
    void setup(const PixelGrid& grid, const Vec3& a, const Vec3& b, const Vec3& c, Sign facing,
               bool keys = true);

    // Filtered exact: calls fn(i, j, key) for every pixel centre of `rect` (inside the image)
    // that the triangle covers, row by row. The same pixels as TriangleScan::scan.
    template <typename Fn>
    void scan(const PixelRect& rect, ExactContext& ctx, Fn&& fn) const;

    // Filtered exact: calls fn(i, j, strict) for the same pixels as scan, strict when no edge
    // function of the pixel was exactly zero (TriangleScan::scan_strict's decision), without
    // depth keys: the renderer's scan of a cell's triangles.
    template <typename Fn>
    void scan_strict(const PixelRect& rect, ExactContext& ctx, Fn&& fn) const;

    // |key - exact key| <= key_error() for every pixel scan reports (+inf: unknown).
    double key_error() const { return key_err_; }
    Sign facing() const { return facing_; }

  private:
    struct Edge {
        double a, b, c; // sigma E_k ~ a + j c + i b
        double err;     // bound on the error of that evaluation over the image
    };
    void setup_perspective(bool keys);
    void setup_orthographic(bool keys);
    // The exact decision for edge k at pixel (i, j), given its approximate value; `tie` is set
    // when the exact sign is zero (the top-left rule decided).
    bool inside_uncertain(int k, int i, int j, double value, ExactContext& ctx, bool& tie) const;
    // What scan_rows hands to fn: the depth key (scan) or the strictness (scan_strict).
    enum class Report { key, strict };
    template <bool Perspective, Report R, typename Fn>
    void scan_rows(const PixelRect& rect, ExactContext& ctx, Fn& fn) const;

    const PixelGrid* grid_ = nullptr;
    Vec3 v_[3];
    Sign facing_ = Sign::zero;
    double sigma_ = 0;
    bool perspective_ = true;
    Edge e_[3];
    mutable int8_t owns_tie_[3] = {-1, -1, -1};
    // key = (perspective: the sum of the edge values; orthographic: key_a + j key_c + i key_b)
    // times key_scale_.
    double key_a_ = 0, key_b_ = 0, key_c_ = 0, key_scale_ = 0, key_err_ = 0;
};

// ---------------------------------------------------------------------------------------------

template <typename Fn>
void FaceScan::scan(const PixelRect& rect, ExactContext& ctx, Fn&& fn) const {
    if (perspective_)
        scan_rows<true, Report::key>(rect, ctx, fn);
    else
        scan_rows<false, Report::key>(rect, ctx, fn);
}

template <typename Fn>
void FaceScan::scan_strict(const PixelRect& rect, ExactContext& ctx, Fn&& fn) const {
    scan_rows<false, Report::strict>(rect, ctx, fn); // no key: the projection does not matter
}

// Each computed edge value fl(r_k + fl(i b_k)) is monotone in i, so the pixels of a row that
// are not certainly outside form one run: the row ends at the first certainly outside pixel
// after it.
template <bool Perspective, FaceScan::Report R, typename Fn>
void FaceScan::scan_rows(const PixelRect& rect, ExactContext& ctx, Fn& fn) const {
    const double a0 = e_[0].a, a1 = e_[1].a, a2 = e_[2].a;
    const double b0 = e_[0].b, b1 = e_[1].b, b2 = e_[2].b;
    const double c0 = e_[0].c, c1 = e_[1].c, c2 = e_[2].c;
    // Under an audit or scaled bounds (FilterPolicy) the fast path's bounds change with them.
    const double t0 = ctx.policy.fast_bound(PredicateKind::pixel_edge, e_[0].err),
                 t1 = ctx.policy.fast_bound(PredicateKind::pixel_edge, e_[1].err),
                 t2 = ctx.policy.fast_bound(PredicateKind::pixel_edge, e_[2].err);
    const double ka = key_a_, kb = key_b_, kc = key_c_, ks = key_scale_;
    for (int j = rect.y0; j <= rect.y1; ++j) {
        const double jd = j;
        const double r0 = a0 + jd * c0, r1 = a1 + jd * c1, r2 = a2 + jd * c2;
        const double rk = Perspective ? 0.0 : ka + jd * kc;
        bool entered = false;
        double id = rect.x0;
        for (int i = rect.x0; i <= rect.x1; ++i, id += 1.0) {
            const double v0 = r0 + id * b0, v1 = r1 + id * b1, v2 = r2 + id * b2;
            bool strict = true;
            if (!(v0 > t0 && v1 > t1 && v2 > t2)) {
                if (v0 < -t0 || v1 < -t1 || v2 < -t2) {
                    if (entered) break;
                    continue;
                }
                entered = true;
                const double v[3] = {v0, v1, v2};
                const double t[3] = {t0, t1, t2};
                bool in = true;
                for (int k = 0; k < 3 && in; ++k) {
                    bool tie = false;
                    if (!(v[k] > t[k])) in = inside_uncertain(k, i, j, v[k], ctx, tie);
                    strict = strict && !tie;
                }
                if (!in) continue;
            }
            entered = true;
            if constexpr (R == Report::strict)
                fn(i, j, strict);
            else
                fn(i, j, Perspective ? ((v0 + v1) + v2) * ks : (rk + id * kb) * ks);
        }
    }
}

} // namespace vo
