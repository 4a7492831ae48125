#include "sort/exterior_pass.h"

#include "core/parallel.h"
#include "raster/coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vo {

namespace {

// Per exterior point: its depth and its conservative pixel bounds, exactly those of
// projected_rect (raster/pixel_grid.h) for one point. centre_lo and centre_hi are monotone, so
// the bounds of a triangle are the minima and maxima of its points' bounds.
struct ProjectedPoint {
    float depth;
    int16_t x0, x1, y0, y1;
    uint8_t state; // kFront | kBehind | kWild
};
constexpr uint8_t kFront = 1, kBehind = 2, kWild = 4;

int16_t clamp16(double v) {
    return static_cast<int16_t>(std::clamp(v, -1.0, 32767.0));
}

// The scan-order key of a centroid depth: 0..65535 over [zmin, zmax]. Only the order of the
// A-buffer's scan (its speed) depends on it, not its result; depths that do not fit a float
// (inf, NaN from inf - inf) take 0 rather than an undefined conversion (libFuzzer, fuzz_mesh_sort).
uint16_t quantized_depth(float z, float zmin, float zscale) {
    const float k = (z - zmin) * zscale;
    if (!(k > 0.0f)) return 0; // also NaN
    return k < 65535.0f ? static_cast<uint16_t>(k) : uint16_t{65535};
}

ProjectedPoint project_point(const Camera& cam, const Vec3& p) {
    ProjectedPoint q{static_cast<float>(cam.depth(p)), 0, -1, 0, -1, kFront};
    if (cam.perspective()) {
        double z = cam.depth(p), margin = 1e-6 * max_abs(p - cam.eye());
        q.state = z > margin ? kFront : (z < -margin ? kBehind : 0);
        if (q.state != kFront) return q;
    }
    Vec2 v = cam.project(p);
    if (!(std::fabs(v.x) < 1e8 && std::fabs(v.y) < 1e8)) { // also NaN
        q.state |= kWild;
        return q;
    }
    q.x0 = clamp16(centre_lo(v.x)), q.x1 = clamp16(centre_hi(v.x)), q.y0 = clamp16(centre_lo(v.y)),
    q.y1 = clamp16(centre_hi(v.y));
    return q;
}

// The rectangle of a triangle from its points' projections; near the eye plane (or far off
// screen) the image-plane clipping of TriangleScan.
PixelRect face_rect(const PixelGrid& grid, const ProjectedPoint* q[3], const Vec3* v[3], Sign s,
                    ExactContext& ctx) {
    const uint8_t all = q[0]->state & q[1]->state & q[2]->state;
    const uint8_t any = q[0]->state | q[1]->state | q[2]->state;
    if (all & kBehind) return {};
    if ((all & kFront) && !(any & kWild)) {
        PixelRect r{
            std::min({q[0]->x0, q[1]->x0, q[2]->x0}), std::min({q[0]->y0, q[1]->y0, q[2]->y0}),
            std::max({q[0]->x1, q[1]->x1, q[2]->x1}), std::max({q[0]->y1, q[1]->y1, q[2]->y1})};
        return r.intersect(grid.screen());
    }
    TriangleScan scan;
    if (!scan.setup(grid, *v[0], *v[1], *v[2], grid.screen(), s, nullptr, ctx, false)) return {};
    return scan.rect();
}

// Every point of the exterior triangles projected once, in parallel; [zmin, zmax] their depths.
std::vector<ProjectedPoint> project_points(const Camera& cam, const std::vector<Vec3>& pts,
                                           const std::vector<int32_t>& ids, unsigned threads,
                                           float& zmin, float& zmax) {
    std::vector<ProjectedPoint> proj(pts.size());
    std::vector<float> lo(std::max(threads, 1u), std::numeric_limits<float>::max());
    std::vector<float> hi(lo.size(), -std::numeric_limits<float>::max());
    parallel_for(ids.size(), threads, [&](std::size_t b, std::size_t e, unsigned t) {
        float l = lo[t], h = hi[t];
        for (std::size_t k = b; k < e; ++k) {
            const auto p = static_cast<std::size_t>(ids[k]);
            proj[p] = project_point(cam, pts[p]);
            l = std::min(l, proj[p].depth), h = std::max(h, proj[p].depth);
        }
        lo[t] = l, hi[t] = h;
    });
    zmin = *std::min_element(lo.begin(), lo.end());
    zmax = *std::max_element(hi.begin(), hi.end());
    return proj;
}

template <typename Fn>
void for_tiles(const PixFace& f, int shift, int tiles_x, Fn&& fn) {
    for (int y = f.y0 >> shift; y <= f.y1 >> shift; ++y)
        for (int x = f.x0 >> shift; x <= f.x1 >> shift; ++x)
            fn(static_cast<std::size_t>(y) * static_cast<std::size_t>(tiles_x) +
               static_cast<std::size_t>(x));
}

// One thread's share of the pass: faces [b, e), their per-tile counts (a cache line of its own).
struct alignas(64) Share {
    std::vector<uint32_t> count;
    PixelRect covered;
    int64_t scanned = 0;
    ExactContext ctx;
};

} // namespace

PixelRect ExteriorPass::tile_rect(std::size_t t, const PixelRect& screen) const {
    const int T = 1 << shift, x = static_cast<int>(t % static_cast<std::size_t>(tiles_x)),
              y = static_cast<int>(t / static_cast<std::size_t>(tiles_x));
    return PixelRect{x * T, y * T, x * T + T - 1, y * T + T - 1}.intersect(screen);
}

std::vector<int32_t> exterior_points(const Topology& topo) {
    std::vector<uint8_t> used(topo.mesh().points.size(), 0);
    for (const ExteriorTri& t : topo.exterior_tris())
        for (int32_t v : t.v) used[static_cast<std::size_t>(v)] = 1;
    std::vector<int32_t> ids;
    for (std::size_t p = 0; p < used.size(); ++p)
        if (used[p]) ids.push_back(static_cast<int32_t>(p));
    return ids;
}

// Each thread takes a contiguous range of triangles: faces[t] written at t, its tile counts its
// own; the bins are then filled with each range's triangles after the previous range's, so
// every bin lists its triangles in increasing index whatever the number of threads.
ExteriorPass exterior_pass(const Topology& topo, const FacePlanes& planes,
                           const std::vector<int32_t>& ext_points, const PixelGrid& grid, int shift,
                           unsigned threads, ExactContext& ctx) {
    const Camera& cam = grid.camera();
    const auto& ext = topo.exterior_tris();
    const auto& pts = topo.mesh().points;
    threads = std::max(1u, std::min<unsigned>(threads, ext.size() > 65536 ? threads : 1));
    float zmin, zmax;
    std::vector<ProjectedPoint> proj = project_points(cam, pts, ext_points, threads, zmin, zmax);
    const float zscale = zmax > zmin ? 65535.0f / (zmax - zmin) : 0.0f;
    ExteriorPass pass;
    pass.shift = shift;
    const int tile = 1 << shift;
    pass.tiles_x = (cam.width() + tile - 1) >> shift;
    const std::size_t ntiles = static_cast<std::size_t>(pass.tiles_x) *
                               static_cast<std::size_t>((cam.height() + tile - 1) >> shift);
    pass.faces.resize(ext.size());
    FacingTest facing(cam, planes.reference());
    std::vector<Share> share(threads);
    parallel_for(ext.size(), threads, [&](std::size_t b, std::size_t e, unsigned th) {
        Share& sh = share[th];
        sh.count.assign(ntiles, 0);
        sh.ctx = ctx.fresh();
        for (std::size_t k = b; k < e; ++k) {
            const ExteriorTri& t = ext[k];
            PixFace& pf = pass.faces[k];
            pf.facing = 0;
            const Vec3* v[3];
            const ProjectedPoint* q[3];
            for (int m = 0; m < 3; ++m)
                v[m] = &pts[static_cast<std::size_t>(t.v[m])],
                q[m] = &proj[static_cast<std::size_t>(t.v[m])];
            Sign s = facing(planes.exterior()[k], *v[0], *v[1], *v[2], sh.ctx);
            if (s == Sign::zero) continue;
            PixelRect r = face_rect(grid, q, v, s, sh.ctx);
            if (r.empty()) continue;
            float z = (q[0]->depth + q[1]->depth + q[2]->depth) / 3.0f;
            pf = {{t.v[0], t.v[1], t.v[2]},
                  t.cell,
                  static_cast<uint16_t>(r.x0),
                  static_cast<uint16_t>(r.y0),
                  static_cast<uint16_t>(r.x1),
                  static_cast<uint16_t>(r.y1),
                  quantized_depth(z, zmin, zscale),
                  static_cast<int8_t>(s == Sign::positive ? 1 : -1)};
            sh.covered.extend(r), ++sh.scanned;
            for_tiles(pf, shift, pass.tiles_x, [&](std::size_t x) { ++sh.count[x]; });
        }
    });
    // Bin starts, then each range's own starting slot in every bin.
    pass.bin_start.assign(ntiles + 1, 0);
    for (std::size_t x = 0; x < ntiles; ++x) {
        uint32_t sum = pass.bin_start[x];
        for (Share& sh : share) std::swap(sh.count[x], sum), sum += sh.count[x];
        pass.bin_start[x + 1] = sum;
    }
    pass.bins.resize(pass.bin_start.back());
    parallel_for(ext.size(), threads, [&](std::size_t b, std::size_t e, unsigned th) {
        std::vector<uint32_t>& slot = share[th].count;
        for (std::size_t k = b; k < e; ++k)
            if (pass.faces[k].facing != 0)
                for_tiles(pass.faces[k], shift, pass.tiles_x,
                          [&](std::size_t x) { pass.bins[slot[x]++] = static_cast<uint32_t>(k); });
    });
    for (const Share& sh : share)
        pass.covered.extend(sh.covered), pass.scanned += sh.scanned, ctx.stats += sh.ctx.stats;
    pass.bytes = pass.faces.capacity() * sizeof(PixFace) +
                 (pass.bin_start.capacity() + pass.bins.capacity()) * sizeof(uint32_t);
    pass.peak_bytes =
        pass.bytes + proj.capacity() * sizeof(ProjectedPoint) + threads * ntiles * sizeof(uint32_t);
    return pass;
}

} // namespace vo
