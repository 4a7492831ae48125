// Centroid sorts (paper section 3.3, the heuristics SXMPVO is compared with).
#include "core/parallel.h"
#include "core/timer.h"
#include "sort/baselines.h"

namespace vo {

namespace {

// Back-to-front keys of cell points (larger = farther), approximate: perspective distance
// sorts use |p - eye|^2 (the same order as |p - eye|), depth sorts (p - eye) . f.
std::vector<double> far_keys(const std::vector<Vec3>& pts, const Camera& cam, bool distance,
                             unsigned threads) {
    std::vector<double> keys(pts.size());
    const Vec3 e = cam.eye(), f = cam.forward();
    parallel_for(pts.size(), threads, [&](std::size_t b, std::size_t end, unsigned) {
        if (distance) {
            for (std::size_t c = b; c < end; ++c) {
                Vec3 d = pts[c] - e;
                keys[c] = dot(d, d);
            }
        } else {
            for (std::size_t c = b; c < end; ++c) keys[c] = dot(pts[c] - e, f);
        }
    });
    return keys;
}

} // namespace

CentroidSorter::CentroidSorter(const Topology& topo, Metric metric)
    : topo_(topo), metric_(metric), centroids_(cell_centroids(topo.mesh())) {}

std::string CentroidSorter::guarantee() const {
    return metric_ == Metric::distance
               ? "heuristic: cells by decreasing distance of their vertex centroid to the eye "
                 "(orthographic: depth along the view direction); no visibility guarantee"
               : "heuristic (VTK vtkCellCenterDepthSort): cells by decreasing depth of their "
                 "vertex centroid along the view direction; no visibility guarantee";
}

SortResult CentroidSorter::sort(const Camera& cam, const SortOptions& opt) const {
    SortResult res;
    Stopwatch clock;
    const bool distance = metric_ == Metric::distance && cam.perspective();
    std::vector<double> keys = far_keys(centroids_, cam, distance, opt.threads);
    std::size_t scratch = 0;
    res.order = order_by_decreasing(keys, &scratch);
    res.stats.times.dfs = clock.lap();
    res.stats.n = static_cast<int64_t>(topo_.num_cells());
    res.stats.peak_bytes =
        keys.capacity() * sizeof(double) + scratch + res.order.capacity() * sizeof(int32_t);
    return res;
}

} // namespace vo
