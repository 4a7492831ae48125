#pragma once
// The exact ray-cell test of the oracle (internal): which segments of one pixel ray lie in one
// cell's interior, for the perturbed pixel ray of SPEC §2. See oracle/README.md for the method:
//  - a triangle is crossed by the perturbed line when its three perturbed edge signs agree
//    (raster/line_crossing.h: det(a - o, b - o, d), zeros resolved by moving the sample point
//    infinitesimally right, then down, which is the top-left rule of SPEC §2 and picks exactly
//    one of the triangles around an edge or vertex); a triangle whose plane holds the ray is
//    never crossed (orthographic) or crossed at the eye (perspective);
//  - a convex cell is met iff it has a crossed front triangle and a crossed back triangle whose
//    plane parameters are strictly ordered (ties are grazes); perspective rays keep t > 0;
//  - any cell (non-convex ones always) can be traced by the general algorithm: the winding
//    number along the perturbed line from its crossings.
#include "mesh/mesh.h"
#include "oracle/cell_table.h"
#include "oracle/oracle.h"
#include "predicates/predicates.h"
#include "raster/ray_hit.h"
#include "view/view.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace vo::oracle_detail {

struct TetLinks;

// The exact fallbacks of edge signs on the current ray, keyed by the edge's global vertex ids
// (smaller first), so that the cells sharing an edge evaluate it exactly once per ray. A small
// open-addressing table, invalidated per ray by a generation counter; when a probe finds no
// room the result is simply not cached.
class EdgeSignCache {
  public:
    static constexpr int8_t kNone = 2;
    struct Entry {
        uint64_t key = 0;
        uint32_t gen = 0;
        int8_t s0 = kNone, sp = kNone; // unperturbed sign, perturbed sign
    };
    void next_ray() {
        if (++gen_ == 0) {
            std::fill(table_.begin(), table_.end(), Entry{});
            gen_ = 1;
        }
    }
    // The entry of edge (a, b), created empty if absent; nullptr when there is no room.
    Entry* entry(int32_t a, int32_t b) {
        uint64_t key =
            (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
        std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 52);
        for (std::size_t k = 0; k < 8; ++k) {
            Entry& e = table_[(h + k) & (table_.size() - 1)];
            if (e.gen != gen_) {
                e = {key, gen_, kNone, kNone};
                return &e;
            }
            if (e.key == key) return &e;
        }
        return nullptr;
    }

  private:
    std::vector<Entry> table_ = std::vector<Entry>(4096);
    uint32_t gen_ = 1;
};

// One pixel ray with the camera vectors of its perturbation.
struct RayFrame {
    Ray ray;
    bool perspective = true;
    Vec3 right, up, forward;
    EdgeSignCache* cache = nullptr; // optional
};

struct RawSegment {
    int32_t cell;
    EndCode in, out;
    double t_in, t_out, s_in, s_out;
    // The walk entered this cell through the twin of the previous segment's exit (pushed just
    // before it): the two ends are one triangle, so they meet exactly, known by construction.
    bool joined = false;
};

// Thread-local counters of the ray-cell tests (merged into OracleStats).
struct ClipCounters {
    std::uint64_t edge_vertex = 0, grazes = 0, coplanar = 0, eye_clipped = 0, general_tests = 0;
    std::uint64_t winding_inconsistent = 0;
};

// Exact comparisons and approximate values of segment ends on one ray. A plane end carries the
// sign of N.d of its triangle: entering ends (t_in) are front-facing (-), exiting ends (+).
class EndGeometry {
  public:
    EndGeometry(const Mesh& mesh, const CellTable& cells, double filter_scale,
                const TetLinks* links = nullptr)
        : mesh_(mesh), cells_(cells), scale_(filter_scale), links_(links) {}

    // Exact: sign(t(a) - t(b)).
    Sign compare(EndCode a, Sign sigma_a, EndCode b, Sign sigma_b, const RayFrame& f,
                 ExactContext& ctx) const;
    // Exact: sign(t) of a plane end with N.d sign sigma.
    Sign plane_sign(EndCode a, Sign sigma, const RayFrame& f, ExactContext& ctx) const;
    // Approximate ray_triangle_hit values (t, s) of a plane end, in canonical vertex order.
    RayHit plane_hit(int32_t tri, const RayFrame& f) const;
    // Approximate: the scalar where a segment entering through `tri` at t <= 0 starts at the
    // eye (render/ray_hit.h scalar_entering_at_eye, the renderer's call).
    double scalar_entering_at_eye(int32_t tri, bool at_eye, const RayFrame& f,
                                  const RayHit& out) const;
    // The tie-break of equal crossings: canonical (ascending) vertex ids, lexicographically.
    bool canonical_less(int32_t a, int32_t b) const;

    const Mesh& mesh() const { return mesh_; }
    const CellTable& cells() const { return cells_; }
    // The walk's tetrahedron records (nullptr: the walk reads CellTable only).
    const TetLinks* links() const { return links_; }
    const Vec3& point(int32_t tri, int corner) const;
    double scalar(int32_t vertex) const {
        return mesh_.point_scalars.empty() ? 0.0
                                           : mesh_.point_scalars[static_cast<std::size_t>(vertex)];
    }

  private:
    const Mesh& mesh_;
    const CellTable& cells_;
    double scale_;
    const TetLinks* links_;
};

// Appends the segments of ray `f` in cell `c` (none, one, or several for a non-convex cell),
// unordered across cells. Exact coverage; approximate values.
void clip_cell(const EndGeometry& g, int32_t c, const RayFrame& f, bool force_general,
               ExactContext& ctx, ClipCounters& counters, std::vector<RawSegment>& out);

} // namespace vo::oracle_detail
