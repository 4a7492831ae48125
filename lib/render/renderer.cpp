#include "render/renderer.h"

#include "core/check.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "predicates/error_bounds.h"
#include "predicates/exact.h"
#include "raster/coverage.h"
#include "raster/face_scan.h"
#include "raster/line_crossing.h"
#include "raster/plane_hits.h"
#include "raster/ray_hit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vo {

const char* to_string(RenderMode m) {
    switch (m) {
    case RenderMode::emission_absorption:
        return "emission-absorption";
    case RenderMode::xray:
        return "xray";
    case RenderMode::mip:
        return "mip";
    }
    return "?";
}

RenderMode parse_render_mode(const std::string& s) {
    if (s == "ea" || s == "emission-absorption") return RenderMode::emission_absorption;
    if (s == "xray") return RenderMode::xray;
    if (s == "mip") return RenderMode::mip;
    throw UsageError("unknown render mode '" + s + "' (known: emission-absorption, xray, mip)");
}

namespace {

// Per-pixel accumulators of one image, shared by the band threads (bands are disjoint).
struct Accum {
    int w = 0;
    std::vector<double> ea;   // premultiplied r, g, b, a (emission-absorption)
    std::vector<double> xray; // emission r, g, b, optical depth
    std::vector<double> maxs; // maximum scalar (mip), -inf where nothing
    std::vector<double> exit_t, exit_s;
    std::vector<uint8_t> exit_strict; // the exit crossing has no edge function exactly zero
    std::vector<int32_t> exit_tri;    // the exit's index in the cell's triangle list
    std::vector<int32_t> stamp;       // cell whose exit is stored at the pixel
    std::vector<double> front;        // emission-absorption: t_in of the last segment composited
    std::size_t px(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
               static_cast<std::size_t>(i);
    }
};

struct CellTri {
    Vec3 v[3]; // outward for the cell
    Sign facing;
    int32_t canon[3]; // vertex ids ascending: the order of the shared hit evaluation
};

// The shared hit evaluation of one triangle for the pixels of one scan: prepared once for the
// eye (perspective), per pixel for orthographic rays (their origins differ).
struct TriHitter {
    bool perspective;
    const PixelGrid* grid;
    Vec3 a, b, c;
    double sa, sb, sc;
    PreparedHit prep;
    RayHit operator()(int i, int j) const {
        if (perspective) return prep.eval(grid->ray(i, j).dir);
        return ray_triangle_hit(grid->ray(i, j), a, b, c, sa, sb, sc);
    }
};

// One thread's band of the image.
class BandRenderer {
  public:
    BandRenderer(const Topology& topo, const PixelGrid& grid, const TransferFunction& tf,
                 const RenderOptions& opt, const std::vector<int8_t>& int_facing,
                 const std::vector<int8_t>& ext_facing, const PixelRect& band, Accum& acc)
        : topo_(topo), grid_(grid), tf_(tf), opt_(opt), int_facing_(int_facing),
          ext_facing_(ext_facing), band_(band), acc_(acc), ctx_{opt.arith, {}, opt.filters} {
        const Mesh& m = topo.mesh();
        constant_ = m.point_scalars.empty() ? 0.5 * (tf.smin() + tf.smax()) : 0.0;
    }

    void draw(int32_t cell);
    // Every cell in `order` (identity when null), back to front: the units and the cells the
    // exact compositor claims exactly, the rest by cell projection.
    void draw_all(const std::vector<int32_t>* order);
    void draw_exact(std::span<const int32_t> cells);
    RenderStats& stats() { return stats_; }
    ExactContext& ctx() { return ctx_; }

  private:
    double scalar(int32_t v) const {
        const auto& s = topo_.mesh().point_scalars;
        return s.empty() ? constant_ : s[static_cast<std::size_t>(v)];
    }
    TriHitter hitter(const CellTri& t) const {
        const auto& p = topo_.mesh().points;
        TriHitter h{grid_.perspective(),
                    &grid_,
                    p[static_cast<std::size_t>(t.canon[0])],
                    p[static_cast<std::size_t>(t.canon[1])],
                    p[static_cast<std::size_t>(t.canon[2])],
                    scalar(t.canon[0]),
                    scalar(t.canon[1]),
                    scalar(t.canon[2]),
                    {}};
        if (h.perspective)
            h.prep = PreparedHit(grid_.camera().eye(), h.a, h.b, h.c, h.sa, h.sb, h.sc);
        return h;
    }
    RayHit hit(const CellTri& t, int i, int j) const { return hitter(t)(i, j); }
    // Filtered exact: fn(i, j, strict) for the pixel centres of `rect` that triangle t covers
    // (the same pixels and strictness either way). Within a cell's exact rectangle FaceScan's
    // set-up of a few dozen operations; otherwise TriangleScan clips the rectangle first.
    template <typename Fn>
    void scan_triangle(const CellTri& t, const PixelRect& rect, bool exact_rect, Fn&& fn) {
        if (exact_rect) {
            face_.setup(grid_, t.v[0], t.v[1], t.v[2], t.facing, false);
            face_.scan_strict(rect, ctx_, fn);
        } else if (scan_.setup(grid_, t.v[0], t.v[1], t.v[2], rect, t.facing, nullptr, ctx_,
                               false)) {
            scan_.scan_strict(ctx_, fn);
        }
    }
    void gather(int32_t cell);
    void segment(int32_t cell, int i, int j, double t_in, double s_in, double t_out, double s_out);
    void eye_segments(int32_t cell, const std::vector<std::pair<int, int>>& exits);
    struct EyeEntry {
        const CellTri* tri = nullptr;
        bool at_eye = false;
    };
    EyeEntry entry_behind_eye(const Ray& r);
    Sign compare_crossings(const CellTri& a, bool a_at_eye, const CellTri& b, bool b_at_eye,
                           const Ray& r);
    bool strictly_ordered(const CellTri& entry, bool strict, std::size_t p, int i, int j);
    void composite(std::size_t p, double dir_len, double t_in, double t_out, double s_in,
                   double s_out);

    const Topology& topo_;
    const PixelGrid& grid_;
    const TransferFunction& tf_;
    const RenderOptions& opt_;
    const std::vector<int8_t>& int_facing_;
    const std::vector<int8_t>& ext_facing_;
    PixelRect band_;
    Accum& acc_;
    ExactContext ctx_;
    RenderStats stats_;
    double constant_;
    std::vector<CellTri> tris_;
    std::vector<std::pair<int, int>> exits_;
    TriangleScan scan_;
    FaceScan face_;
};

CellTri make_tri(const Vec3* p, const int32_t ids[3], Sign facing) {
    CellTri t{{p[ids[0]], p[ids[1]], p[ids[2]]}, facing, {ids[0], ids[1], ids[2]}};
    std::sort(t.canon, t.canon + 3);
    return t;
}

// The cell's outward triangles with their facing for this view.
void BandRenderer::gather(int32_t cell) {
    tris_.clear();
    const auto c = static_cast<std::size_t>(cell);
    const Vec3* p = topo_.mesh().points.data();
    for (const CellLink* l = topo_.links_begin(c); l != topo_.links_end(c); ++l) {
        const InteriorTri& t = topo_.interior_tris()[static_cast<std::size_t>(l->tri())];
        Sign f = sign_of(int_facing_[static_cast<std::size_t>(l->tri())]);
        if (l->inner())
            tris_.push_back(make_tri(p, t.v, f));
        else {
            const int32_t rev[3] = {t.v[0], t.v[2], t.v[1]};
            tris_.push_back(make_tri(p, rev, -f));
        }
    }
    for (const int32_t* e = topo_.exterior_begin(c); e != topo_.exterior_end(c); ++e)
        tris_.push_back(make_tri(p, topo_.exterior_tris()[static_cast<std::size_t>(*e)].v,
                                 sign_of(ext_facing_[static_cast<std::size_t>(*e)])));
}

// Filtered exact: whether the triangle's points are collinear (all three coordinate projections).
bool degenerate_triangle(const CellTri& t, ExactContext& ctx) {
    auto zero = [&](int a, int b) {
        return orient2d({t.v[0][a], t.v[0][b]}, {t.v[1][a], t.v[1][b]}, {t.v[2][a], t.v[2][b]},
                        ctx) == Sign::zero;
    };
    return zero(0, 1) && zero(1, 2) && zero(2, 0);
}

void BandRenderer::segment(int32_t, int i, int j, double t_in, double s_in, double t_out,
                           double s_out) {
    Ray r = grid_.ray(i, j);
    std::size_t p = acc_.px(i, j);
    if (opt_.mode == RenderMode::emission_absorption)
        return composite(p, length(r.dir), t_in, t_out, s_in, s_out);
    double len = (t_out - t_in) * length(r.dir);
    if (!(len > 0)) return; // a graze: zero contribution
    ++stats_.fragments;
    if (opt_.mode == RenderMode::xray) {
        XraySegment x = xray_segment(tf_, s_in, s_out, len);
        double* a = &acc_.xray[4 * p];
        a[0] += x.r, a[1] += x.g, a[2] += x.b, a[3] += x.depth;
    } else {
        acc_.maxs[p] = std::fmax(acc_.maxs[p], max_scalar_on_segment(s_in, s_out));
    }
}

// The oracle's repair of rounding (oracle/oracle.cpp, order_pixel), replayed back to front: a
// segment ends no later than the farther segment composited before it begins, and begins no
// later than it ends. Where a ray passes exactly through an edge whose triangle is nearly
// parallel to the ray, rounding can put a hit far out of order (fuzz campaign seed 21: 0.38
// along the ray); without the repair the renderer integrated the overlap. Bit-identical to the
// oracle's image for a correct order.
void BandRenderer::composite(std::size_t p, double dir_len, double t_in, double t_out, double s_in,
                             double s_out) {
    t_out = std::min(t_out, acc_.front[p]);
    t_in = std::min(t_in, t_out);
    acc_.front[p] = t_in;
    double len = (t_out - t_in) * dir_len;
    if (!(len > 0)) return; // a graze: zero contribution
    ++stats_.fragments;
    SegmentRGBA seg = opt_.integrator(tf_, s_in, s_out, len);
    double* a = &acc_.ea[4 * p];
    SegmentRGBA dst = over(seg, {a[0], a[1], a[2], a[3]}); // back to front
    a[0] = dst.r, a[1] = dst.g, a[2] = dst.b, a[3] = dst.a;
}

// Cells around the eye (no front-facing triangle): each exit pairs with the eye at t = 0. The
// scalar there comes from the triangle the perturbed line enters the cell through at t <= 0
// (raster/line_crossing.h), decided exactly as the oracle decides it.
void BandRenderer::eye_segments(int32_t cell, const std::vector<std::pair<int, int>>& exits) {
    const auto& pts = topo_.mesh().points;
    for (auto [i, j] : exits) {
        ++stats_.eye_segments;
        Ray r = grid_.ray(i, j);
        std::size_t p = acc_.px(i, j);
        double t_out = acc_.exit_t[p], s_out = acc_.exit_s[p];
        double s_in = s_out;
        EyeEntry e = entry_behind_eye(r);
        if (e.tri) {
            const int32_t* v = e.tri->canon;
            s_in = scalar_entering_at_eye(r, pts[static_cast<std::size_t>(v[0])],
                                          pts[static_cast<std::size_t>(v[1])],
                                          pts[static_cast<std::size_t>(v[2])], scalar(v[0]),
                                          scalar(v[1]), scalar(v[2]), e.at_eye, t_out, s_out);
        }
        segment(cell, i, j, 0.0, s_in, t_out, s_out);
    }
}

// Filtered exact: the triangle of the cell whose crossing by the perturbed line (eye, d) is an
// entry (front, sigma < 0) with the largest ray parameter; ties keep the smaller canonical
// vertex ids. The oracle's rule (oracle/cell_clip.cpp, keep_extreme).
BandRenderer::EyeEntry BandRenderer::entry_behind_eye(const Ray& r) {
    const Camera& cam = grid_.camera();
    EyeEntry best;
    for (const CellTri& t : tris_) {
        if (degenerate_triangle(t, ctx_)) continue;
        Sign s[3];
        for (int k = 0; k < 3; ++k)
            s[k] = ray_side(t.v[k], t.v[(k + 1) % 3], r.origin, r.dir, ctx_);
        LineCrossing cl = classify_crossing(s, true, [&](int k) {
            const Vec3 &a = t.v[k], &b = t.v[(k + 1) % 3];
            Sign q = ray_side(a, b, r.origin, cam.right(), ctx_);
            return q != Sign::zero ? q : -ray_side(a, b, r.origin, cam.up(), ctx_);
        });
        if (!cl.crossed || cl.sigma != Sign::negative) continue;
        if (best.tri) {
            Sign c = compare_crossings(t, cl.at_eye, *best.tri, best.at_eye, r);
            if (c == Sign::negative ||
                (c == Sign::zero &&
                 !std::lexicographical_compare(t.canon, t.canon + 3, best.tri->canon,
                                               best.tri->canon + 3)))
                continue;
        }
        best = {&t, cl.at_eye};
    }
    return best;
}

// Exact: sign(t_a - t_b) of two entering crossings of the ray (a crossing at the eye is t = 0).
Sign BandRenderer::compare_crossings(const CellTri& a, bool a_at_eye, const CellTri& b,
                                     bool b_at_eye, const Ray& r) {
    // For an entering (front) crossing, N.d < 0, so sign(t) = sign(N.(a - o)) * -1 =
    // orient3d(a, b, c, o).
    auto sign_t = [&](const CellTri& t) {
        return orient3d(t.v[0], t.v[1], t.v[2], r.origin, ctx_);
    };
    if (a_at_eye && b_at_eye) return Sign::zero;
    if (a_at_eye) return -sign_t(b);
    if (b_at_eye) return sign_t(a);
    ++ctx_.stats[PredicateKind::hit_depth];
    if (!ctx_.exact()) {
        RayHit ha = ray_triangle_hit(r, a.v[0], a.v[1], a.v[2], 0, 0, 0),
               hb = ray_triangle_hit(r, b.v[0], b.v[1], b.v[2], 0, 0, 0);
        return sign_of(ha.t - hb.t);
    }
    const Vec3 zero{0, 0, 0};
    return exact::compare_hits({a.v[0], a.v[1], a.v[2]}, {b.v[0], b.v[1], b.v[2]}, r.origin, r.dir,
                               zero, zero, false);
}

// Filtered exact: whether the pixel's ray (unperturbed) meets the entry triangle's plane strictly
// before the exit's (SPEC §2: a ray through an edge or a vertex of a convex cell whose entry and
// exit hits coincide only touches it; the oracle's rule "ties are grazes"). When both crossings
// are strict (no edge function exactly zero), they are two distinct boundary points of a convex
// cell, so the entry comes first (the oracle's shortcut); otherwise the filtered exact comparison
// of the two plane parameters (raster/plane_hits.h, by cross-multiplication, no perturbation).
// Without this the renderer integrated rounding-length segments there, or, where an exit plane is
// nearly parallel to the ray, a wrong one (fuzz campaign seed 21: rays through a vertex, up to
// 0.097 off).
bool BandRenderer::strictly_ordered(const CellTri& entry, bool strict, std::size_t p, int i,
                                    int j) {
    if (strict && acc_.exit_strict[p]) return true;
    const CellTri& exit = tris_[static_cast<std::size_t>(acc_.exit_tri[p])];
    const Ray r = grid_.ray(i, j);
    return compare_plane_hits(entry.v[0], entry.v[1], entry.v[2], Sign::negative, exit.v[0],
                              exit.v[1], exit.v[2], Sign::positive, r.origin, r.dir, 1.0,
                              ctx_) == Sign::negative;
}

void BandRenderer::draw(int32_t cell) {
    if (topo_.status(static_cast<std::size_t>(cell)) == CellStatus::degenerate) return;
    Vec3 verts[8];
    auto ids = topo_.mesh().cell(static_cast<std::size_t>(cell));
    int nv = 0;
    for (int32_t v : ids) verts[nv++] = topo_.mesh().points[static_cast<std::size_t>(v)];
    // A conservative rectangle of the pixel centres the cell may cover: most cells of a mesh
    // finer than the image cover none, and cost no more than this.
    bool exact_rect;
    PixelRect rect = projected_rect(grid_.camera(), verts, nv, exact_rect).intersect(band_);
    if (rect.empty()) return;
    gather(cell);
    bool any_front = false;
    for (const CellTri& t : tris_) any_front = any_front || t.facing == Sign::positive;
    // Exits first (back-facing triangles), then entries (front-facing) pair with them.
    exits_.clear();
    for (std::size_t k = 0; k < tris_.size(); ++k) {
        const CellTri& t = tris_[k];
        if (t.facing != Sign::negative) continue;
        TriHitter th = hitter(t);
        scan_triangle(t, rect, exact_rect, [&](int i, int j, bool strict) {
            RayHit h = th(i, j);
            std::size_t p = acc_.px(i, j);
            acc_.stamp[p] = cell, acc_.exit_t[p] = h.t, acc_.exit_s[p] = h.s;
            acc_.exit_strict[p] = strict, acc_.exit_tri[p] = static_cast<int32_t>(k);
            exits_.push_back({i, j});
        });
    }
    if (exits_.empty()) return;
    if (!any_front && grid_.perspective()) return eye_segments(cell, exits_);
    for (const CellTri& t : tris_) {
        if (t.facing != Sign::positive) continue;
        TriHitter th = hitter(t);
        scan_triangle(t, rect, exact_rect, [&](int i, int j, bool strict) {
            std::size_t p = acc_.px(i, j);
            if (acc_.stamp[p] != cell) return void(++stats_.unpaired);
            if (!strictly_ordered(t, strict, p, i, j)) return; // a graze at an edge or a vertex
            RayHit h = th(i, j);
            segment(cell, i, j, h.t, h.s, acc_.exit_t[p], acc_.exit_s[p]);
        });
    }
}

void BandRenderer::draw_all(const std::vector<int32_t>* order) {
    const auto n = static_cast<int64_t>(topo_.num_cells());
    auto cell_at = [&](int64_t k) {
        return order ? (*order)[static_cast<std::size_t>(k)] : static_cast<int32_t>(k);
    };
    const std::vector<OrderUnit>* units = opt_.exact && order ? opt_.units : nullptr;
    std::size_t u = 0;
    for (int64_t k = 0; k < n;) {
        if (units && u < units->size() && (*units)[u].begin == k) {
            const OrderUnit& run = (*units)[u++];
            draw_exact({order->data() + run.begin, static_cast<std::size_t>(run.end - run.begin)});
            k = run.end;
            continue;
        }
        const int32_t c = cell_at(k++);
        if (opt_.exact && opt_.exact->claims(c))
            draw_exact({&c, 1});
        else
            draw(c);
    }
}

// The segments of `cells` along every pixel ray of the band, each pixel's far to near, composited
// as the renderer composites any segment (the same repair of rounding, the same integrator).
void BandRenderer::draw_exact(std::span<const int32_t> cells) {
    stats_.exact_cells += static_cast<int64_t>(cells.size());
    int last_i = -1, last_j = -1;
    opt_.exact->composite(cells, grid_.camera(), band_,
                          [&](int i, int j, double t_in, double t_out, double s_in, double s_out) {
                              ++stats_.exact_segments;
                              if (i != last_i || j != last_j) ++stats_.exact_pixels;
                              last_i = i, last_j = j;
                              segment(-1, i, j, t_in, s_in, t_out, s_out);
                          });
}

// Per-view facing of every triangle: filtered exact (Camera::facing on the triangle's own
// vertices; one predicate per triangle is cheaper than precomputing planes for one view), in
// parallel, each thread its own predicate counters.
void facings(const Topology& topo, const Camera& cam, unsigned threads, ExactContext& ctx,
             std::vector<int8_t>& in, std::vector<int8_t>& ex) {
    const auto& p = topo.mesh().points;
    auto P = [&](int32_t v) -> const Vec3& { return p[static_cast<std::size_t>(v)]; };
    in.resize(topo.interior_tris().size());
    ex.resize(topo.exterior_tris().size());
    const std::size_t ni = in.size(), total = ni + ex.size();
    std::vector<ExactContext> ctxs(std::max(threads, 1u), ctx.fresh());
    parallel_for(total, threads, [&](std::size_t b, std::size_t e, unsigned t) {
        for (std::size_t k = b; k < e; ++k) {
            const int32_t* v = k < ni ? topo.interior_tris()[k].v : topo.exterior_tris()[k - ni].v;
            auto f = static_cast<int8_t>(to_int(cam.facing(P(v[0]), P(v[1]), P(v[2]), ctxs[t])));
            (k < ni ? in[k] : ex[k - ni]) = f;
        }
    });
    for (const ExactContext& c : ctxs) ctx.stats += c.stats;
}

Image finish(const Accum& acc, const TransferFunction& tf, RenderMode mode, int w, int h) {
    Image img(w, h);
    for (std::size_t p = 0; p < static_cast<std::size_t>(w) * static_cast<std::size_t>(h); ++p) {
        float* out = img.rgba.data() + 4 * p;
        if (mode == RenderMode::emission_absorption) {
            for (int k = 0; k < 4; ++k)
                out[k] = static_cast<float>(acc.ea[4 * p + static_cast<std::size_t>(k)]);
        } else if (mode == RenderMode::xray) {
            const double* x = &acc.xray[4 * p];
            double alpha = -std::expm1(-x[3]);
            for (int k = 0; k < 3; ++k)
                out[k] = x[3] > 0 ? static_cast<float>(x[k] / x[3] * alpha) : 0.0f;
            out[3] = static_cast<float>(alpha);
        } else if (acc.maxs[p] > -1e300) {
            Rgb c = tf.color(acc.maxs[p]);
            out[0] = static_cast<float>(c.r), out[1] = static_cast<float>(c.g),
            out[2] = static_cast<float>(c.b), out[3] = 1.0f;
        }
    }
    return img;
}

} // namespace

Renderer::Renderer(const Topology& topo) : topo_(topo) {}

Image Renderer::render(const Camera& cam, const TransferFunction& tf,
                       const std::vector<int32_t>* order, const RenderOptions& opt,
                       RenderStats* stats) const {
    Stopwatch clock;
    const double cpu0 = process_cpu_seconds();
    opt.integrator.validate();
    if (needs_order(opt.mode)) {
        VO_CHECK_MSG(order != nullptr, "emission-absorption rendering needs an order");
        VO_CHECK(order->size() == topo_.num_cells());
    }
    PixelGrid grid(cam);
    const int w = cam.width(), h = cam.height();
    ExactContext ctx{opt.arith, {}, opt.filters};
    std::vector<int8_t> in_facing, ex_facing;
    facings(topo_, cam, opt.threads, ctx, in_facing, ex_facing);
    Accum acc;
    acc.w = w;
    const auto npx = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    if (opt.mode == RenderMode::emission_absorption) {
        acc.ea.assign(4 * npx, 0.0);
        acc.front.assign(npx, std::numeric_limits<double>::infinity());
    }
    if (opt.mode == RenderMode::xray) acc.xray.assign(4 * npx, 0.0);
    if (opt.mode == RenderMode::mip) acc.maxs.assign(npx, -1e301);
    acc.exit_t.assign(npx, 0.0), acc.exit_s.assign(npx, 0.0), acc.stamp.assign(npx, -1);
    acc.exit_strict.assign(npx, 0), acc.exit_tri.assign(npx, -1);
    const unsigned threads =
        std::max(1u, std::min<unsigned>(opt.threads, static_cast<unsigned>(h)));
    std::vector<RenderStats> part(threads);
    std::vector<ExactContext> part_ctx(threads);
    // One band of rows per thread; each composites every cell in order over its rows.
    parallel_for(static_cast<std::size_t>(h), threads,
                 [&](std::size_t y0, std::size_t y1, unsigned t) {
                     if (y0 >= y1) return;
                     PixelRect band{0, static_cast<int>(y0), w - 1, static_cast<int>(y1) - 1};
                     BandRenderer br(topo_, grid, tf, opt, in_facing, ex_facing, band, acc);
                     br.draw_all(order);
                     part[t] = br.stats();
                     part_ctx[t].stats = br.ctx().stats;
                 });
    RenderStats st;
    for (unsigned t = 0; t < threads; ++t) {
        st.fragments += part[t].fragments, st.unpaired += part[t].unpaired,
            st.eye_segments += part[t].eye_segments;
        st.exact_segments += part[t].exact_segments, st.exact_pixels += part[t].exact_pixels;
        st.exact_cells = std::max(st.exact_cells, part[t].exact_cells); // every band sees all
        ctx.stats += part_ctx[t].stats;
    }
    Image img = finish(acc, tf, opt.mode, w, h);
    st.exact = ctx.stats;
    st.seconds = clock.seconds();
    st.cpu_seconds = process_cpu_seconds() - cpu0;
    if (stats) *stats = st;
    return img;
}

} // namespace vo
