#pragma once
// A brute-force image-space check for small meshes (tests only): every pixel ray clipped in
// double against every (convex) cell's face planes. Segments and depth gaps too close to call in
// double are left out, and counted, so that exactness stays with the oracle; everything clearly
// decided is checked against the order.
#include "mesh/topology.h"
#include "view/view.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vo::test {

struct BruteSegment {
    int32_t cell;
    double t0, t1;
};

struct BruteCheck {
    int64_t violations = 0; // pixels with a cell composited after a cell in front of it
    int64_t checked_pairs = 0;
    int64_t uncertain = 0; // segments or gaps too close to call
    int64_t covered_pixels = 0;
    std::vector<std::array<int, 4>> first; // i, j, nearer cell, farther cell
};

// The ray's parameter interval inside a convex cell (t > 0 for perspective), or empty.
inline bool clip_cell(const Topology& topo, std::size_t c, const Ray& r, bool perspective,
                      std::vector<std::array<int32_t, 3>>& tris, double& t0, double& t1, bool& sure,
                      int* enter = nullptr, int* leave = nullptr) {
    topo.cell_triangles(c, tris);
    const auto& p = topo.mesh().points;
    t0 = perspective ? 0.0 : -1e300, t1 = 1e300;
    sure = true;
    if (enter) *enter = -1;
    if (leave) *leave = -1;
    for (std::size_t k = 0; k < tris.size(); ++k) {
        const auto& t = tris[k];
        const Vec3 &a = p[static_cast<std::size_t>(t[0])], &b = p[static_cast<std::size_t>(t[1])],
                   &cc = p[static_cast<std::size_t>(t[2])];
        Vec3 n = cross(b - a, cc - a);
        double num = dot(n, a - r.origin), den = dot(n, r.dir); // inside: num - t den >= 0
        double mag = length(n) * (length(a - r.origin) + length(r.dir));
        if (std::fabs(den) < 1e-12 * mag) {
            if (std::fabs(num) < 1e-9 * mag) sure = false;
            if (num < 0) return false;
            continue;
        }
        double th = num / den;
        if (den > 0 && th < t1) {
            t1 = th;
            if (leave) *leave = static_cast<int>(k);
        } else if (den < 0 && th > t0) {
            t0 = th;
            if (enter) *enter = static_cast<int>(k);
        }
    }
    double len = t1 - t0;
    double tol = 1e-9 * (std::fabs(t0) + std::fabs(t1) + 1e-300);
    if (std::fabs(len) <= tol) sure = false;
    return len > tol;
}

inline BruteCheck brute_force_check(const Topology& topo, const Camera& cam,
                                    const std::vector<int32_t>& order) {
    BruteCheck res;
    std::vector<int32_t> pos(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        pos[static_cast<std::size_t>(order[k])] = static_cast<int32_t>(k);
    std::vector<std::array<int32_t, 3>> tris;
    std::vector<BruteSegment> segs;
    // Bounding spheres: a ray farther than a cell's radius (+ slack) from its centre misses it.
    const auto& pts = topo.mesh().points;
    std::vector<Vec3> centre(topo.num_cells());
    std::vector<double> radius(topo.num_cells(), 0.0);
    for (std::size_t c = 0; c < topo.num_cells(); ++c) {
        auto ids = topo.mesh().cell(c);
        for (int32_t v : ids) centre[c] += pts[static_cast<std::size_t>(v)] / double(ids.size());
        for (int32_t v : ids)
            radius[c] = std::max(radius[c], length(pts[static_cast<std::size_t>(v)] - centre[c]));
        radius[c] = radius[c] * (1 + 1e-6) + 1e-12 * max_abs(centre[c]);
    }
    for (int j = 0; j < cam.height(); ++j)
        for (int i = 0; i < cam.width(); ++i) {
            Ray r = cam.pixel_ray(i, j);
            segs.clear();
            for (std::size_t c = 0; c < topo.num_cells(); ++c) {
                if (topo.status(c) == CellStatus::degenerate) continue;
                Vec3 q = centre[c] - r.origin;
                double t = dot(q, r.dir) / dot(r.dir, r.dir);
                if (length(q - t * r.dir) > radius[c]) continue;
                if (cam.perspective() && t < 0 && length(q) > radius[c]) continue;
                double t0, t1;
                bool sure;
                bool met = clip_cell(topo, c, r, cam.perspective(), tris, t0, t1, sure);
                if (!sure) ++res.uncertain;
                if (met && sure) segs.push_back({static_cast<int32_t>(c), t0, t1});
            }
            if (!segs.empty()) ++res.covered_pixels;
            std::sort(segs.begin(), segs.end(),
                      [](const BruteSegment& x, const BruteSegment& y) { return x.t0 < y.t0; });
            bool bad = false;
            for (std::size_t a = 0; a < segs.size(); ++a)
                for (std::size_t b = a + 1; b < segs.size(); ++b) {
                    // a is nearer: it must come after b in the order.
                    double gap = segs[b].t0 - segs[a].t1;
                    if (gap < -1e-9 * (std::fabs(segs[b].t0) + 1)) {
                        ++res.uncertain;
                        continue;
                    }
                    ++res.checked_pairs;
                    if (pos[static_cast<std::size_t>(segs[a].cell)] <
                        pos[static_cast<std::size_t>(segs[b].cell)]) {
                        if (!bad && res.first.size() < 8)
                            res.first.push_back({i, j, segs[a].cell, segs[b].cell});
                        bad = true;
                    }
                }
            res.violations += bad;
        }
    return res;
}

} // namespace vo::test
