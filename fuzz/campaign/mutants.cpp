#include "campaign/mutants.h"

#include "predicates/exact.h"
#include "raster/coverage.h"
#include "raster/pixel_grid.h"
#include "raster/ray_hit.h"
#include "sort/pn_relations.h"
#include "sort/relation_graph.h"
#include "sort/sxmpvo.h"

#include <algorithm>
#include <cmath>

namespace vo::campaign {

namespace {

const char* const kNames[] = {"mutant-none", "mutant-arrows", "mutant-pn-offset", "mutant-topleft"};

// An exterior triangle that is not edge-on.
struct Face {
    Vec3 a, b, c;
    int32_t cell, id;
    Sign facing;
};

// A face's hit on one pixel ray: approximate t with an error bound (+inf: unknown).
struct Hit {
    double t, err;
    int32_t face; // index into the Face list
};

// Mutation arrows_flip_x: reverse the arrow of every interior triangle whose normal (from its
// inner cell into its outer cell) has a positive x component (float: a mutant needs no more).
void flip_arrows(const Topology& topo, std::vector<int8_t>& arrows) {
    const auto& pts = topo.mesh().points;
    const auto& tris = topo.interior_tris();
    for (std::size_t k = 0; k < tris.size(); ++k) {
        const InteriorTri& t = tris[k];
        const Vec3& a = pts[static_cast<std::size_t>(t.v[0])];
        Vec3 n = cross(pts[static_cast<std::size_t>(t.v[1])] - a,
                       pts[static_cast<std::size_t>(t.v[2])] - a);
        if (n.x > 0) arrows[k] = static_cast<int8_t>(-arrows[k]);
    }
}

std::vector<uint8_t> cells_with_front(const Topology& topo, const std::vector<int8_t>& arrows,
                                      const PnGraph& pn) {
    std::vector<uint8_t> has_front(topo.num_cells(), 0);
    const auto& tris = topo.interior_tris();
    for (std::size_t k = 0; k < tris.size(); ++k)
        if (arrows[k] != 0)
            has_front[static_cast<std::size_t>(arrows[k] > 0 ? tris[k].inner : tris[k].outer)] = 1;
    for (std::size_t r = 0; r < pn.relations(); ++r)
        has_front[static_cast<std::size_t>(pn.occluded(static_cast<int64_t>(r)))] = 1;
    return has_front;
}

// Mutation topleft_inclusive: the pixel ray meets the closed triangle (every edge function has
// the sign -facing or is zero, not all zero): a centre on an edge counts for every face there.
bool covers_closed(const Face& f, const Ray& ray, ExactContext& ctx) {
    const Vec3* v[3] = {&f.a, &f.b, &f.c};
    const Sign sigma = -f.facing;
    int zeros = 0;
    for (int k = 0; k < 3; ++k) {
        Sign s = ray_side(*v[k], *v[(k + 1) % 3], ray.origin, ray.dir, ctx);
        if (s == Sign::zero)
            ++zeros;
        else if (s != sigma)
            return false;
    }
    return zeros < 3;
}

class ReferenceAbuffer {
  public:
    ReferenceAbuffer(const Topology& topo, const Camera& cam, Mutation m)
        : topo_(topo), cam_(cam), grid_(cam), mutation_(m),
          lists_(static_cast<std::size_t>(cam.width()) * static_cast<std::size_t>(cam.height())) {}

    // Phase III (section 4.1) on the whole screen: the PIX lists, then the PN pairs.
    PnGraph run(ExactContext& ctx) {
        collect_faces(ctx);
        for (std::size_t f = 0; f < faces_.size(); ++f) scan_face(static_cast<int32_t>(f), ctx);
        PnCollector pn(topo_.num_cells());
        for (std::size_t p = 0; p < lists_.size(); ++p) walk(p, pn, ctx);
        return PnGraph(topo_.num_cells(), std::vector<PnCollector>{pn});
    }

  private:
    void collect_faces(ExactContext& ctx) {
        const auto& pts = topo_.mesh().points;
        const auto& ext = topo_.exterior_tris();
        for (std::size_t k = 0; k < ext.size(); ++k) {
            const ExteriorTri& t = ext[k];
            Face f{pts[static_cast<std::size_t>(t.v[0])],
                   pts[static_cast<std::size_t>(t.v[1])],
                   pts[static_cast<std::size_t>(t.v[2])],
                   t.cell,
                   static_cast<int32_t>(k),
                   Sign::zero};
            f.facing = cam_.facing(f.a, f.b, f.c, ctx);
            if (f.facing != Sign::zero) faces_.push_back(f);
        }
    }

    void scan_face(int32_t fi, ExactContext& ctx) {
        const Face& f = faces_[static_cast<std::size_t>(fi)];
        const Vec3 tri[3] = {f.a, f.b, f.c};
        bool exact_rect = false;
        PixelRect rect = projected_rect(cam_, tri, 3, exact_rect);
        if (rect.empty()) return;
        TriangleScan scan;
        bool any = scan.setup(grid_, f.a, f.b, f.c, grid_.screen(), f.facing,
                              exact_rect ? &rect : nullptr, ctx);
        if (any)
            scan.scan(ctx, [&](int i, int j, const PixelHit& h) {
                lists_[index(i, j)].push_back({h.t, h.t_err, fi});
            });
        if (mutation_ != Mutation::topleft_inclusive) return;
        PixelRect r = exact_rect ? rect.intersect(grid_.screen()) : grid_.screen();
        for (int j = r.y0; j <= r.y1; ++j)
            for (int i = r.x0; i <= r.x1; ++i) {
                if (any && scan.covers(i, j, ctx)) continue;
                Ray ray = cam_.pixel_ray(i, j);
                if (!covers_closed(f, ray, ctx)) continue;
                double t = ray_triangle_hit(ray, f.a, f.b, f.c, 0, 0, 0).t;
                lists_[index(i, j)].push_back({t, std::numeric_limits<double>::infinity(), fi});
            }
    }

    // Sign of t(x) - t(y) on the ray of pixel p: the filter, then the exact comparison with the
    // top-left perturbation (as the A-buffer and the cycle checks use).
    Sign compare(const Hit& x, const Hit& y, const Ray& ray) const {
        double d = x.t - y.t, bound = (x.err + y.err) * (1 + 1e-12);
        if (std::isfinite(bound) && std::fabs(d) > bound + std::fabs(d) * 0x1p-50)
            return sign_of(d);
        const Face &fx = faces_[static_cast<std::size_t>(x.face)],
                   &fy = faces_[static_cast<std::size_t>(y.face)];
        return exact::compare_hits({fx.a, fx.b, fx.c}, {fy.a, fy.b, fy.c}, ray.origin, ray.dir,
                                   cam_.right(), -cam_.up(), !cam_.perspective());
    }

    // Sorts pixel p's list far to near (equal depths: front faces first, so that touching
    // components alternate), then pairs each front face with the back face just nearer.
    void walk(std::size_t p, PnCollector& pn, ExactContext&) {
        std::vector<Hit>& l = lists_[p];
        if (l.size() < 3) return;
        const int i = static_cast<int>(p % static_cast<std::size_t>(cam_.width()));
        const int j = static_cast<int>(p / static_cast<std::size_t>(cam_.width()));
        const Ray ray = cam_.pixel_ray(i, j);
        std::sort(l.begin(), l.end(), [&](const Hit& x, const Hit& y) {
            Sign s = compare(x, y, ray);
            if (s != Sign::zero) return s == Sign::positive;
            Sign fx = faces_[static_cast<std::size_t>(x.face)].facing,
                 fy = faces_[static_cast<std::size_t>(y.face)].facing;
            return fx != fy ? fx == Sign::positive : x.face < y.face;
        });
        for (std::size_t k = 1; k + 1 < l.size(); k += 2) {
            const Face& front = faces_[static_cast<std::size_t>(l[k].face)];
            const Face& back = faces_[static_cast<std::size_t>(l[k + 1].face)];
            if (front.facing != Sign::positive || back.facing != Sign::negative) continue;
            const Face& occluded = mutation_ == Mutation::pn_off_by_one
                                       ? faces_[static_cast<std::size_t>(l[k - 1].face)]
                                       : front;
            pn.add(PnFound{back.cell, occluded.cell, back.id, occluded.id, i, j});
        }
    }

    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(cam_.width()) +
               static_cast<std::size_t>(i);
    }

    const Topology& topo_;
    const Camera& cam_;
    PixelGrid grid_;
    Mutation mutation_;
    std::vector<Face> faces_;
    std::vector<std::vector<Hit>> lists_;
};

} // namespace

MutantSorter::MutantSorter(const Topology& topo, Mutation m)
    : topo_(topo), planes_(topo), mutation_(m) {}

std::string MutantSorter::name() const {
    return kNames[static_cast<int>(mutation_)];
}

std::string MutantSorter::guarantee() const {
    return mutation_ == Mutation::none
               ? "SXMPVO reimplemented from lib/'s pieces (the mutants' control)"
               : "none: a deliberately broken SXMPVO for testing campaigns";
}

SortResult MutantSorter::sort(const Camera& cam, const SortOptions& opt) const {
    SortResult res;
    SortStats& st = res.stats;
    st.n = static_cast<int64_t>(topo_.num_cells());
    ExactContext ctx{opt.arith, {}};
    std::vector<int8_t> arrows;
    std::vector<uint8_t> unused;
    st.arrows = compute_arrows(topo_, planes_, cam, 1, arrows, unused, ctx);
    if (mutation_ == Mutation::arrows_flip_x) flip_arrows(topo_, arrows);
    PnGraph pn = ReferenceAbuffer(topo_, cam, mutation_).run(ctx);
    st.pn_relations = static_cast<int64_t>(pn.relations());
    std::vector<uint8_t> has_front = cells_with_front(topo_, arrows, pn);
    RelationGraph graph(topo_, arrows, pn);
    DfsResult dfs = depth_first_order(graph, has_front, 64);
    res.order = std::move(dfs.order);
    res.broken = std::move(dfs.broken);
    st.broken_relations = dfs.broken_count, st.sinks = dfs.sinks;
    if (dfs.broken_count > 0 && opt.find_cycles) {
        res.cycles = find_verified_cycles(graph, opt.max_cycles, st.cyclic_components, topo_, cam);
    }
    st.exact = ctx.stats;
    return res;
}

std::vector<std::string> mutant_names() {
    return {std::begin(kNames), std::end(kNames)};
}

bool is_mutant(const std::string& name) {
    return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

std::unique_ptr<Sorter> make_mutant(const std::string& name, const Topology& topo) {
    for (int k = 0; k < 4; ++k)
        if (name == kNames[k])
            return std::make_unique<MutantSorter>(topo, static_cast<Mutation>(k));
    return nullptr;
}

} // namespace vo::campaign
