#include "render/renderer.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "raster/coverage.h"
#include "raster/ray_hit.h"

namespace vo {

const char* to_string(RenderMode m) {
    switch (m) {
    case RenderMode::emission_absorption: return "emission-absorption";
    case RenderMode::xray: return "xray";
    case RenderMode::mip: return "mip";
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
    std::vector<double> ea;      // premultiplied r, g, b, a (emission-absorption)
    std::vector<double> xray;    // emission r, g, b, optical depth
    std::vector<double> maxs;    // maximum scalar (mip), -inf where nothing
    std::vector<double> exit_t, exit_s;
    std::vector<int32_t> stamp;  // cell whose exit is stored at the pixel
    std::size_t px(int i, int j) const { return static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i); }
};

struct CellTri {
    Vec3 v[3];  // outward for the cell
    Sign facing;
    int32_t canon[3];  // vertex ids ascending: the order of the shared hit evaluation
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
        : topo_(topo), grid_(grid), tf_(tf), opt_(opt), int_facing_(int_facing), ext_facing_(ext_facing),
          band_(band), acc_(acc), ctx_{opt.arith, {}} {
        const Mesh& m = topo.mesh();
        constant_ = m.point_scalars.empty() ? 0.5 * (tf.smin() + tf.smax()) : 0.0;
    }

    void draw(int32_t cell);
    RenderStats& stats() { return stats_; }
    ExactContext& ctx() { return ctx_; }

private:
    double scalar(int32_t v) const {
        const auto& s = topo_.mesh().point_scalars;
        return s.empty() ? constant_ : s[static_cast<std::size_t>(v)];
    }
    TriHitter hitter(const CellTri& t) const {
        const auto& p = topo_.mesh().points;
        TriHitter h{grid_.perspective(), &grid_, p[static_cast<std::size_t>(t.canon[0])],
                    p[static_cast<std::size_t>(t.canon[1])], p[static_cast<std::size_t>(t.canon[2])],
                    scalar(t.canon[0]), scalar(t.canon[1]), scalar(t.canon[2]), {}};
        if (h.perspective) h.prep = PreparedHit(grid_.camera().eye(), h.a, h.b, h.c, h.sa, h.sb, h.sc);
        return h;
    }
    RayHit hit(const CellTri& t, int i, int j) const { return hitter(t)(i, j); }
    void gather(int32_t cell);
    void segment(int32_t cell, int i, int j, double t_in, double s_in, double t_out, double s_out);
    void eye_segments(int32_t cell, const std::vector<std::pair<int, int>>& exits);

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
        if (l->inner()) tris_.push_back(make_tri(p, t.v, f));
        else {
            const int32_t rev[3] = {t.v[0], t.v[2], t.v[1]};
            tris_.push_back(make_tri(p, rev, -f));
        }
    }
    for (const int32_t* e = topo_.exterior_begin(c); e != topo_.exterior_end(c); ++e)
        tris_.push_back(make_tri(p, topo_.exterior_tris()[static_cast<std::size_t>(*e)].v,
                                 sign_of(ext_facing_[static_cast<std::size_t>(*e)])));
}

void BandRenderer::segment(int32_t, int i, int j, double t_in, double s_in, double t_out, double s_out) {
    Ray r = grid_.ray(i, j);
    double len = (t_out - t_in) * length(r.dir);
    if (!(len > 0)) return;  // a graze: zero contribution
    ++stats_.fragments;
    std::size_t p = acc_.px(i, j);
    switch (opt_.mode) {
    case RenderMode::emission_absorption: {
        SegmentRGBA seg = opt_.integrator(tf_, s_in, s_out, len);
        double* a = &acc_.ea[4 * p];
        SegmentRGBA dst = over(seg, {a[0], a[1], a[2], a[3]});  // back to front
        a[0] = dst.r, a[1] = dst.g, a[2] = dst.b, a[3] = dst.a;
        break;
    }
    case RenderMode::xray: {
        XraySegment x = xray_segment(tf_, s_in, s_out, len);
        double* a = &acc_.xray[4 * p];
        a[0] += x.r, a[1] += x.g, a[2] += x.b, a[3] += x.depth;
        break;
    }
    case RenderMode::mip:
        acc_.maxs[p] = std::fmax(acc_.maxs[p], max_scalar_on_segment(s_in, s_out));
        break;
    }
}

// Cells around the eye (no front-facing triangle): each exit pairs with the eye at t = 0; the
// entry scalar comes from the triangle the line enters through behind the eye: the one the
// reversed ray (eye, -d) crosses, decided exactly (its three edge signs agree with the cone's
// orientation, zeros allowed; the first such triangle in the cell's list), as the oracle does.
void BandRenderer::eye_segments(int32_t cell, const std::vector<std::pair<int, int>>& exits) {
    const Vec3& eye = grid_.camera().eye();
    for (auto [i, j] : exits) {
        ++stats_.eye_segments;
        Ray r = grid_.ray(i, j);
        Vec3 back = -r.dir;
        const CellTri* entry = nullptr;
        for (const CellTri& t : tris_) {
            Sign cone = -orient3d(t.v[0], t.v[1], t.v[2], eye, ctx_);  // sign det(a-e, b-e, c-e)
            if (cone == Sign::zero) continue;
            bool in = true;
            for (int k = 0; k < 3 && in; ++k) {
                Sign e = ray_side(t.v[k], t.v[(k + 1) % 3], eye, back, ctx_);
                in = e == Sign::zero || e == cone;
            }
            if (in) {
                entry = &t;
                break;
            }
        }
        std::size_t p = acc_.px(i, j);
        double t_out = acc_.exit_t[p], s_out = acc_.exit_s[p];
        double s_in = s_out;
        if (entry) {
            RayHit h = hit(*entry, i, j);
            s_in = eye_scalar(h.t, h.s, t_out, s_out);
        }
        segment(cell, i, j, 0.0, s_in, t_out, s_out);
    }
}

void BandRenderer::draw(int32_t cell) {
    if (topo_.status(static_cast<std::size_t>(cell)) == CellStatus::degenerate) return;
    gather(cell);
    Vec3 verts[8];
    auto ids = topo_.mesh().cell(static_cast<std::size_t>(cell));
    int nv = 0;
    for (int32_t v : ids) verts[nv++] = topo_.mesh().points[static_cast<std::size_t>(v)];
    bool any_front = false;
    for (const CellTri& t : tris_) any_front = any_front || t.facing == Sign::positive;
    bool exact_rect;
    PixelRect rect = projected_rect(grid_.camera(), verts, nv, exact_rect).intersect(band_);
    if (rect.empty()) return;
    const PixelRect* hint = exact_rect ? &rect : nullptr;
    // Exits first (back-facing triangles), then entries (front-facing) pair with them.
    exits_.clear();
    for (const CellTri& t : tris_) {
        if (t.facing != Sign::negative || !scan_.setup(grid_, t.v[0], t.v[1], t.v[2], rect, t.facing, hint, ctx_, false)) continue;
        TriHitter th = hitter(t);
        scan_.scan(ctx_, [&](int i, int j, const PixelHit&) {
            RayHit h = th(i, j);
            std::size_t p = acc_.px(i, j);
            acc_.stamp[p] = cell, acc_.exit_t[p] = h.t, acc_.exit_s[p] = h.s;
            exits_.push_back({i, j});
        });
    }
    if (exits_.empty()) return;
    if (!any_front && grid_.perspective()) return eye_segments(cell, exits_);
    for (const CellTri& t : tris_) {
        if (t.facing != Sign::positive || !scan_.setup(grid_, t.v[0], t.v[1], t.v[2], rect, t.facing, hint, ctx_, false)) continue;
        TriHitter th = hitter(t);
        scan_.scan(ctx_, [&](int i, int j, const PixelHit&) {
            std::size_t p = acc_.px(i, j);
            if (acc_.stamp[p] != cell) return void(++stats_.unpaired);
            RayHit h = th(i, j);
            segment(cell, i, j, h.t, h.s, acc_.exit_t[p], acc_.exit_s[p]);
        });
    }
}

// Per-view facing of every triangle (filtered exact, against the precomputed planes).
void facings(const Topology& topo, const FacePlanes& planes, const Camera& cam, ExactContext& ctx,
             std::vector<int8_t>& in, std::vector<int8_t>& ex) {
    FacingTest facing(cam, planes.reference());
    const auto& p = topo.mesh().points;
    auto P = [&](int32_t v) -> const Vec3& { return p[static_cast<std::size_t>(v)]; };
    in.resize(topo.interior_tris().size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        const auto& t = topo.interior_tris()[k];
        in[k] = static_cast<int8_t>(to_int(facing(planes.interior()[k], P(t.v[0]), P(t.v[1]), P(t.v[2]), ctx)));
    }
    ex.resize(topo.exterior_tris().size());
    for (std::size_t k = 0; k < ex.size(); ++k) {
        const auto& t = topo.exterior_tris()[k];
        ex[k] = static_cast<int8_t>(to_int(facing(planes.exterior()[k], P(t.v[0]), P(t.v[1]), P(t.v[2]), ctx)));
    }
}

Image finish(const Accum& acc, const TransferFunction& tf, RenderMode mode, int w, int h) {
    Image img(w, h);
    for (std::size_t p = 0; p < static_cast<std::size_t>(w) * static_cast<std::size_t>(h); ++p) {
        float* out = img.rgba.data() + 4 * p;
        if (mode == RenderMode::emission_absorption) {
            for (int k = 0; k < 4; ++k) out[k] = static_cast<float>(acc.ea[4 * p + static_cast<std::size_t>(k)]);
        } else if (mode == RenderMode::xray) {
            const double* x = &acc.xray[4 * p];
            double alpha = -std::expm1(-x[3]);
            for (int k = 0; k < 3; ++k) out[k] = x[3] > 0 ? static_cast<float>(x[k] / x[3] * alpha) : 0.0f;
            out[3] = static_cast<float>(alpha);
        } else if (acc.maxs[p] > -1e300) {
            Rgb c = tf.color(acc.maxs[p]);
            out[0] = static_cast<float>(c.r), out[1] = static_cast<float>(c.g), out[2] = static_cast<float>(c.b), out[3] = 1.0f;
        }
    }
    return img;
}

}  // namespace

Renderer::Renderer(const Topology& topo) : topo_(topo), planes_(topo) {}

Image Renderer::render(const Camera& cam, const TransferFunction& tf, const std::vector<int32_t>* order,
                       const RenderOptions& opt, RenderStats* stats) const {
    Stopwatch clock;
    opt.integrator.validate();
    if (needs_order(opt.mode)) {
        VO_CHECK_MSG(order != nullptr, "emission-absorption rendering needs an order");
        VO_CHECK(order->size() == topo_.num_cells());
    }
    PixelGrid grid(cam);
    const int w = cam.width(), h = cam.height();
    ExactContext ctx{opt.arith, {}};
    std::vector<int8_t> in_facing, ex_facing;
    facings(topo_, planes_, cam, ctx, in_facing, ex_facing);
    Accum acc;
    acc.w = w;
    const auto npx = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    if (opt.mode == RenderMode::emission_absorption) acc.ea.assign(4 * npx, 0.0);
    if (opt.mode == RenderMode::xray) acc.xray.assign(4 * npx, 0.0);
    if (opt.mode == RenderMode::mip) acc.maxs.assign(npx, -1e301);
    acc.exit_t.assign(npx, 0.0), acc.exit_s.assign(npx, 0.0), acc.stamp.assign(npx, -1);
    const unsigned threads = std::max(1u, std::min<unsigned>(opt.threads, static_cast<unsigned>(h)));
    std::vector<RenderStats> part(threads);
    std::vector<ExactContext> part_ctx(threads);
    // One band of rows per thread; each composites every cell in order over its rows.
    parallel_for(static_cast<std::size_t>(h), threads, [&](std::size_t y0, std::size_t y1, unsigned t) {
        if (y0 >= y1) return;
        PixelRect band{0, static_cast<int>(y0), w - 1, static_cast<int>(y1) - 1};
        BandRenderer br(topo_, grid, tf, opt, in_facing, ex_facing, band, acc);
        const std::size_t n = topo_.num_cells();
        for (std::size_t k = 0; k < n; ++k) br.draw(order ? (*order)[k] : static_cast<int32_t>(k));
        part[t] = br.stats();
        part_ctx[t].stats = br.ctx().stats;
    });
    RenderStats st;
    for (unsigned t = 0; t < threads; ++t) {
        st.fragments += part[t].fragments, st.unpaired += part[t].unpaired, st.eye_segments += part[t].eye_segments;
        ctx.stats += part_ctx[t].stats;
    }
    Image img = finish(acc, tf, opt.mode, w, h);
    st.exact = ctx.stats;
    st.seconds = clock.seconds();
    if (stats) *stats = st;
    return img;
}

}  // namespace vo
