#pragma once
// The ray-per-pixel oracle (ARCHITECTURE.md: oracle/): for every pixel, the exact list of cells
// the pixel's ray (Camera::pixel_ray, in double) meets, with entry and exit parameters and
// scalars, sorted by depth. It is the reference the sorter and the renderer are checked against.
//
// Exactness contract: which cells a pixel covers (SPEC §2: the perturbed ray meets the cell's
// interior in a segment of positive length; grazing an edge or vertex does not count, a ray in
// a face plane meets the cells its perturbed ray enters), how many
// segments a non-convex cell contributes, and the depth order of the segments are EXACT for the
// ray of doubles, decided by filtered exact predicates with counted fallbacks. The t and s
// values stored are approximate: ray_triangle_hit (raster/ray_hit.h) on the entry and exit
// triangle, the same call the software renderer makes. Embree (float) is used only as a
// conservative culling structure; it decides nothing. See oracle/README.md for the design and
// the argument why no cell can be missed or invented.
#include "core/json.h"
#include "core/limits.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "predicates/predicates.h"
#include "raster/pixel_grid.h"
#include "view/view.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

namespace vo {

// One segment of a pixel ray inside a cell: t in ray parameters (point = origin + t * dir),
// s the scalar there. t_in <= t_out (approximate values; the exact ones are strictly ordered).
struct CellSegment {
    int32_t cell;
    double t_in, t_out;
    double s_in, s_out;
};

// Where a segment end lies, exactly: the plane of one of the oracle's cell triangles, or the eye
// (t = 0, a perspective ray starting inside a cell or on its boundary). Encoded in one int32
// (EndCode).
struct SegmentEnd {
    enum class Kind : uint8_t { plane, eye };
    Kind kind;
    int32_t tri; // oracle triangle index (plane)
};
using EndCode = int32_t;
inline constexpr EndCode kEyeEnd = -1;
inline EndCode plane_end(int32_t tri) {
    return tri;
}
inline SegmentEnd decode_end(EndCode c) {
    if (c >= 0) return {SegmentEnd::Kind::plane, c};
    return {SegmentEnd::Kind::eye, -1};
}
struct SegmentEnds {
    EndCode in, out;
};

// Evidence of overlapping cells (an invalid mesh): the ray of pixel (i, j) lies inside both
// cells along a stretch of positive length (exactly).
struct OverlapEvidence {
    int32_t a, b; // cells (mesh indices)
    int i, j;     // the pixel
};

struct OracleStats {
    unsigned threads = 0;
    std::uint64_t rays = 0;
    std::uint64_t rays_culled = 0;       // line provably misses the mesh's bounding box
    std::uint64_t candidates = 0;        // cells Embree reported (boxes the float ray met)
    std::uint64_t dedups = 0;            // repeated reports of one cell on one ray, removed
    std::uint64_t segments = 0;          // cell segments found
    std::uint64_t edge_vertex = 0;       // cell tests where the ray met a triangle edge or vertex
    std::uint64_t grazes = 0;            // cells touched but not entered (zero length), rejected
    std::uint64_t coplanar = 0;          // cell tests where the ray lies in a face plane
    std::uint64_t eye_clipped = 0;       // segments starting at the eye (t = 0)
    std::uint64_t general_tests = 0;     // cell tests by the general (non-convex) algorithm
    std::uint64_t depth_fixes = 0;       // pixels whose double sort the exact order corrected
    std::uint64_t rounding_clamps = 0;   // approximate t lowered to keep the list monotone
    std::uint64_t overlapping_pairs = 0; // exactly overlapping segments (invalid mesh)
    std::vector<OverlapEvidence> first_overlaps; // the first few, in pixel order
    std::uint64_t winding_inconsistent = 0;      // general algorithm: open cell surface seen
    std::uint64_t walk_steps = 0;                // cells the mesh walks went through
    std::uint64_t exterior_candidates = 0;       // exterior triangles proposed to the walk
    std::uint64_t walk_fallbacks = 0;            // rays the walk left to the candidate test
    ExactStats exact;           // predicate adjudications (filter failures) per kind
    double margin = 0;          // box enlargement used, in the oracle's scaled units
    bool scene_rebuilt = false; // the view needed a larger margin than the prebuilt scene
    double trace_seconds = 0;
    double trace_cpu_seconds = 0; // process CPU time of the trace (every thread)
};
void write_json(JsonWriter& w, const OracleStats& s);

// Per pixel (row-major, pixel (i, j) at j * width + i) a CSR list of segments, nearest first.
struct PixelLists {
    int width = 0, height = 0;
    std::vector<int64_t> offsets{0}; // width * height + 1
    std::vector<CellSegment> segments;
    std::vector<SegmentEnds> ends; // parallel to segments
    bool constant_field = false;   // the mesh has no point scalars (s values are 0)
    OracleStats stats;

    std::size_t pixel_index(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(i);
    }
    std::span<const CellSegment> pixel(int i, int j) const { return at(pixel_index(i, j)); }
    std::span<const CellSegment> at(std::size_t p) const {
        return {segments.data() + offsets[p],
                static_cast<std::size_t>(offsets[p + 1] - offsets[p])};
    }
    std::span<const SegmentEnds> ends_at(std::size_t p) const {
        return {ends.data() + offsets[p], static_cast<std::size_t>(offsets[p + 1] - offsets[p])};
    }
    // Checks the CSR structure, finite values, cells in [0, num_cells) when num_cells >= 0,
    // t_in <= t_out and, per pixel, t_out <= next t_in (unless stats.overlapping_pairs > 0).
    // Aborts via VO_CHECK.
    void validate(int64_t num_cells = -1) const;
    std::size_t memory_bytes() const;
};

struct OracleOptions {
    // Walk the mesh cell to cell from the exterior triangles a ray crosses (README.md "The
    // walk"); false: test every cell whose box the ray meets (the candidate test, also the
    // walk's fallback where it finds the mesh invalid).
    bool walk = true;
    // Run the general (winding-number) algorithm on every cell, convex ones included. For
    // tests: it must agree with the convex fast path.
    bool force_general = false;
    int rows_per_task = 4; // work unit of the parallel trace
    // trace() throws ResourceError when the lists would exceed this many bytes.
    std::uint64_t max_list_bytes = default_limits().max_bytes;
    FilterPolicy filters; // audit and bound scales of the trace's predicate contexts
};

class EmbreeScene;
struct CellTable;
namespace oracle_detail {
struct RawSegment;
struct TetLinks;
} // namespace oracle_detail

class Oracle {
  public:
    // Builds the per-cell triangle and edge tables (exact convexity per cell) and the Embree
    // scene of conservative cell boxes. The mesh and topology must outlive the oracle.
    Oracle(const Mesh& mesh, const Topology& topology, OracleOptions options = {});
    ~Oracle();
    Oracle(const Oracle&) = delete;
    Oracle& operator=(const Oracle&) = delete;

    // Exact coverage and order (see the file comment), approximate t and s. Parallel over
    // pixel rows with `threads` workers, each with its own ExactContext. Throws ResourceError
    // when the image exceeds Limits::max_pixels or the lists OracleOptions::max_list_bytes.
    PixelLists trace(const Camera& camera, unsigned threads) const;

    // The same lists, handed to `sink` pixel by pixel instead of stored (no memory for the
    // lists): sink(worker, i, j, segments, ends) runs on the tracing threads (worker in
    // [0, threads)), each pixel once, in no particular order. Returns the statistics.
    using PixelSink = std::function<void(unsigned, int, int, std::span<const CellSegment>,
                                         std::span<const SegmentEnds>)>;
    OracleStats trace_pixels(const Camera& camera, unsigned threads, const PixelSink& sink) const;

    // The segments of the given cells alone along every pixel ray of `band` (pixels whose ray
    // meets them), each pixel's far to near: segment(i, j, t_in, t_out, s_in, s_out). Exact
    // coverage and depth order, the approximate values trace() stores (before its repair of
    // rounding, which a back-to-front compositor replays). What the renderer composites per
    // pixel for the cells it cannot project (render/renderer.h ExactCompositor). Thread-safe.
    using SegmentFn = std::function<void(int, int, double, double, double, double)>;
    void segments_of(std::span<const int32_t> cells, const Camera& camera, const PixelRect& band,
                     const SegmentFn& segment, ExactStats* exact = nullptr) const;
    // Exact: the cell is convex (no vertex strictly outside one of its triangles' planes).
    bool cell_convex(int32_t cell) const;

    // Re-checks, exactly from the segment ends, that every list is sorted and disjoint and
    // every segment has positive length (t_in < t_out exactly, t_out <= next t_in exactly).
    // Returns the number of offending segments (0 when valid).
    std::int64_t validate_exact(const PixelLists& lists, const Camera& camera) const;

    const Mesh& mesh() const { return *mesh_; }
    const Topology& topology() const { return *topology_; }
    // The oracle's triangles: every triangle of every cell, outward for its cell.
    std::size_t num_triangles() const;
    std::array<int32_t, 3> triangle(int32_t tri) const;
    int32_t triangle_cell(int32_t tri) const;
    std::int64_t nonconvex_cells() const;
    // Seconds spent building the tables and the scenes built so far.
    double build_seconds() const { return build_seconds_; }

  private:
    const Mesh* mesh_;
    const Topology* topology_;
    OracleOptions options_;
    const EmbreeScene& cell_scene() const;
    const EmbreeScene& exterior_scene() const;
    // The trace itself: sink(worker, task, i, j, raw) after each pixel, and (i = j = -1) after
    // each task of rows_per_task rows; it returns false to stop the trace.
    using RowSink = std::function<bool(unsigned, std::size_t, int, int,
                                       const std::vector<oracle_detail::RawSegment>&)>;
    OracleStats run(const Camera& camera, unsigned threads, const RowSink& sink) const;

    std::unique_ptr<CellTable> cells_;
    std::unique_ptr<oracle_detail::TetLinks> links_;      // the walk's tetrahedra (options_.walk)
    mutable std::unique_ptr<EmbreeScene> exterior_scene_; // exterior triangles, on first use
    mutable std::unique_ptr<EmbreeScene> scene_;          // cell boxes, on first use
    mutable std::once_flag cell_scene_once_, exterior_scene_once_;
    Vec3 frame_centre_;      // scaled units: scale * (p - centre), mesh in [-1/2, 1/2]^3
    double frame_scale_ = 1; // a power of two
    mutable double build_seconds_ = 0;
};

} // namespace vo
