#pragma once
// The benchmark scenes, built once per process and shared by the benchmarks: the paper's
// stand-ins (section 5.2: slabs 50x50x100 with K gaps; Table 1: helix at 0.45M, 1M, 1.5M cells).
#include "families/helix.h"
#include "families/slabs.h"
#include "mesh/topology.h"
#include "view/view.h"

#include <map>
#include <memory>
#include <string>

namespace vo::bench {

struct Scene {
    Mesh mesh;
    std::unique_ptr<Topology> topo;
};

inline const Scene& slabs_scene(int gaps, int nx = 50, int ny = 50, int nz = 100) {
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    std::string key = std::to_string(gaps) + ":" + std::to_string(nx) + "x" + std::to_string(ny) +
                      "x" + std::to_string(nz);
    auto& s = cache[key];
    if (!s) {
        s = std::make_unique<Scene>();
        families::SlabsParams p;
        p.nx = nx, p.ny = ny, p.nz = nz, p.gaps = gaps;
        p.rx = 45, p.ry = 45; // the paper's Fig. 13 orientation
        s->mesh = families::make_slabs(p);
        s->topo = std::make_unique<Topology>(s->mesh);
    }
    return *s;
}

inline const Scene& helix_scene(int64_t cells) {
    static std::map<int64_t, std::unique_ptr<Scene>> cache;
    auto& s = cache[cells];
    if (!s) {
        s = std::make_unique<Scene>();
        families::HelixParams p;
        p.cells = cells;
        s->mesh = families::make_helix(p);
        s->topo = std::make_unique<Topology>(s->mesh);
    }
    return *s;
}

// The benchmark view: the mesh framed from a fixed oblique direction, perspective.
inline View scene_view(const Mesh& m, int size) {
    return framed_view(m.bounds(), {0.3, 0.5, -0.8}, size, size, Projection::perspective);
}

} // namespace vo::bench
