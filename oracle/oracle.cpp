#include "oracle/oracle.h"

#include "core/check.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "oracle/cell_clip.h"
#include "oracle/cell_table.h"
#include "oracle/embree_scene.h"
#include "oracle/tet_links.h"
#include "oracle/walk.h"
#include "raster/pixel_grid.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <limits>
#include <mutex>

namespace vo {

using oracle_detail::ClipCounters;
using oracle_detail::EndGeometry;
using oracle_detail::RawSegment;
using oracle_detail::RayFrame;

namespace {

// Overlap evidence kept per trace (the first pixels, in pixel order).
constexpr std::size_t kMaxOverlapExamples = 10;

// Scenes are prebuilt for eyes up to 2^10 mesh sizes away; farther views build a wider one.
constexpr double kPrebuiltReach = 0x1p10;

RayFrame frame_of(const Camera& cam, int i, int j) {
    return {cam.pixel_ray(i, j), cam.perspective(), cam.right(), cam.up(), cam.forward()};
}

// The rows of one task and what they produced.
struct Block {
    std::vector<int64_t> counts;
    std::vector<CellSegment> segments;
    std::vector<SegmentEnds> ends;
};

struct Worker {
    ExactContext ctx;
    oracle_detail::EdgeSignCache cache;
    ClipCounters clip;
    oracle_detail::WalkCounters walk;
    oracle_detail::WalkScratch walk_scratch;
    OracleStats stats;
    std::vector<int32_t> candidates;
    std::vector<RawSegment> raw;
};

// What one trace needs besides the worker: the scenes (the cell scene only where the walk falls
// back), the cells around the eye, the options.
struct TraceScenes {
    const EmbreeScene* exterior;
    std::function<const EmbreeScene&()> cells; // built on first use
    const std::vector<int32_t>* eye_cells;
    bool walk, force_general;
};

// t_out(a) <= t_in(b), exactly.
bool precedes(const EndGeometry& g, const RawSegment& a, const RawSegment& b, const RayFrame& f,
              ExactContext& ctx) {
    return g.compare(a.out, Sign::positive, b.in, Sign::negative, f, ctx) != Sign::positive;
}

bool exact_less(const EndGeometry& g, const RawSegment& a, const RawSegment& b, const RayFrame& f,
                ExactContext& ctx) {
    Sign s = g.compare(a.in, Sign::negative, b.in, Sign::negative, f, ctx);
    if (s == Sign::zero) s = g.compare(a.out, Sign::positive, b.out, Sign::positive, f, ctx);
    return s == Sign::negative || (s == Sign::zero && a.cell < b.cell);
}

// Sorts one pixel's segments by exact depth: a double sort, verified pair by pair exactly
// (consecutive segments must be disjoint), repaired by an exact insertion sort when not (counted
// in st). disjoint[k] tells whether segment k - 1 ends before k (false: overlapping cells).
// Segments the walk joined through one triangle need no comparison.
void sort_segments(const EndGeometry& g, const RayFrame& f, int px, int py, bool presorted,
                   std::vector<RawSegment>& s, std::vector<bool>& disjoint, ExactContext& ctx,
                   OracleStats& st) {
    if (!presorted)
        std::sort(s.begin(), s.end(), [](const RawSegment& a, const RawSegment& b) {
            return a.t_in < b.t_in || (a.t_in == b.t_in && a.cell < b.cell);
        });
    disjoint.assign(s.size(), true);
    bool sorted = true;
    for (std::size_t k = 1; k < s.size() && sorted; ++k)
        sorted = s[k].joined || precedes(g, s[k - 1], s[k], f, ctx);
    if (sorted) return;
    ++st.depth_fixes;
    for (std::size_t i = 1; i < s.size(); ++i)
        for (std::size_t j = i; j > 0 && exact_less(g, s[j], s[j - 1], f, ctx); --j)
            std::swap(s[j], s[j - 1]);
    for (std::size_t k = 1; k < s.size(); ++k) {
        disjoint[k] = precedes(g, s[k - 1], s[k], f, ctx);
        if (disjoint[k]) continue;
        ++st.overlapping_pairs;
        if (st.first_overlaps.size() < kMaxOverlapExamples)
            st.first_overlaps.push_back({s[k - 1].cell, s[k].cell, px, py});
    }
}

// The exact depth order of one pixel's segments, then the repair of rounding: far to near, a
// segment ends no later than the farther one begins, and begins no later than it ends. The
// renderer, compositing back to front, replays exactly this.
void order_pixel(const EndGeometry& g, const RayFrame& f, int px, int py, bool presorted,
                 std::vector<RawSegment>& s, ExactContext& ctx, OracleStats& st) {
    std::vector<bool> disjoint;
    sort_segments(g, f, px, py, presorted, s, disjoint, ctx, st);
    double front = std::numeric_limits<double>::infinity();
    for (std::size_t k = s.size(); k-- > 0;) {
        if (k + 1 < s.size() && disjoint[k + 1] && s[k].t_out > front) {
            s[k].t_out = front;
            ++st.rounding_clamps;
        }
        if (s[k].t_in > s[k].t_out) {
            s[k].t_in = s[k].t_out;
            ++st.rounding_clamps;
        }
        front = s[k].t_in;
    }
}

// The candidate test: every cell whose box the ray meets, each tested exactly (cell_clip.h).
void candidate_cells(const EmbreeScene& scene, const EndGeometry& g, const RayFrame& f,
                     bool force_general, Worker& w) {
    w.candidates.clear();
    if (!scene.candidates(f.ray, w.candidates)) ++w.stats.rays_culled;
    w.stats.candidates += w.candidates.size();
    std::sort(w.candidates.begin(), w.candidates.end());
    auto last = std::unique(w.candidates.begin(), w.candidates.end());
    w.stats.dedups += static_cast<std::uint64_t>(w.candidates.end() - last);
    w.candidates.erase(last, w.candidates.end());
    for (int32_t c : w.candidates) clip_cell(g, c, f, force_general, w.ctx, w.clip, w.raw);
}

// Traces one pixel into w.raw: exact coverage and order, approximate values.
void trace_pixel(const TraceScenes& sc, const EndGeometry& g, RayFrame f, int i, int j, Worker& w) {
    w.cache.next_ray();
    f.cache = &w.cache;
    w.raw.clear();
    bool walked = false;
    if (sc.walk) {
        walked = walk_ray(*sc.exterior, g, f, *sc.eye_cells, sc.force_general, w.walk_scratch,
                          w.ctx, w.clip, w.walk, w.raw);
        if (!walked) ++w.walk.fallbacks, w.raw.clear();
    }
    if (!walked) candidate_cells(sc.cells(), g, f, sc.force_general, w);
    order_pixel(g, f, i, j, walked, w.raw, w.ctx, w.stats);
}

void append(const std::vector<RawSegment>& raw, Block& out) {
    out.counts.push_back(static_cast<int64_t>(raw.size()));
    for (const RawSegment& r : raw) {
        out.segments.push_back({r.cell, r.t_in, r.t_out, r.s_in, r.s_out});
        out.ends.push_back({r.in, r.out});
    }
}

void merge_counters(OracleStats& st, const Worker& w) {
    st.rays_culled += w.stats.rays_culled;
    st.candidates += w.stats.candidates;
    st.dedups += w.stats.dedups;
    st.depth_fixes += w.stats.depth_fixes;
    st.rounding_clamps += w.stats.rounding_clamps;
    st.overlapping_pairs += w.stats.overlapping_pairs;
    st.first_overlaps.insert(st.first_overlaps.end(), w.stats.first_overlaps.begin(),
                             w.stats.first_overlaps.end());
    st.edge_vertex += w.clip.edge_vertex;
    st.grazes += w.clip.grazes;
    st.coplanar += w.clip.coplanar;
    st.eye_clipped += w.clip.eye_clipped;
    st.general_tests += w.clip.general_tests;
    st.winding_inconsistent += w.clip.winding_inconsistent;
    st.walk_steps += w.walk.steps;
    st.exterior_candidates += w.walk.exterior_candidates;
    st.walk_fallbacks += w.walk.fallbacks;
    st.exact += w.ctx.stats;
}

PixelLists merge_blocks(int width, int height, std::vector<Block>& blocks) {
    PixelLists out;
    out.width = width, out.height = height;
    std::size_t total = 0;
    for (const Block& b : blocks) total += b.segments.size();
    out.offsets.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) + 1);
    out.segments.reserve(total);
    out.ends.reserve(total);
    for (Block& b : blocks) {
        for (int64_t n : b.counts) out.offsets.push_back(out.offsets.back() + n);
        out.segments.insert(out.segments.end(), b.segments.begin(), b.segments.end());
        out.ends.insert(out.ends.end(), b.ends.begin(), b.ends.end());
        b = Block{};
    }
    return out;
}

} // namespace

Oracle::Oracle(const Mesh& mesh, const Topology& topology, OracleOptions options)
    : mesh_(&mesh), topology_(&topology), options_(options) {
    Stopwatch sw;
    cells_ = std::make_unique<CellTable>(mesh, topology);
    if (options_.walk) links_ = std::make_unique<oracle_detail::TetLinks>(mesh, *cells_);
    SceneFrame frame = SceneFrame::of(mesh);
    frame_centre_ = frame.centre;
    frame_scale_ = frame.scale;
    // The Embree scenes are built on first use (a renderer that composites a few cells exactly
    // needs the cell table only); build_seconds covers what has been built.
    build_seconds_ = sw.seconds();
}

const EmbreeScene& Oracle::exterior_scene() const {
    std::call_once(exterior_scene_once_, [&] {
        Stopwatch sw;
        SceneFrame frame{frame_centre_, frame_scale_};
        double margin = EmbreeScene::kBaseMargin + 0x1p-46 * kPrebuiltReach;
        exterior_scene_ = std::make_unique<EmbreeScene>(
            BoxedPrimitives::exterior_triangles(*mesh_, *cells_), frame, margin);
        build_seconds_ += sw.seconds();
    });
    return *exterior_scene_;
}

// The prebuilt scene of cell boxes for the candidate test: built on first use (the walk needs it
// only where it falls back), once, by whichever worker asks first.
const EmbreeScene& Oracle::cell_scene() const {
    std::call_once(cell_scene_once_, [&] {
        Stopwatch sw;
        SceneFrame frame{frame_centre_, frame_scale_};
        double margin = EmbreeScene::kBaseMargin + 0x1p-46 * kPrebuiltReach;
        scene_ =
            std::make_unique<EmbreeScene>(BoxedPrimitives::cells(*mesh_, *cells_), frame, margin);
        build_seconds_ += sw.seconds();
    });
    return *scene_;
}

Oracle::~Oracle() = default;

OracleStats Oracle::run(const Camera& camera, unsigned threads, const RowSink& sink) const {
    Stopwatch sw;
    const double cpu0 = process_cpu_seconds();
    threads = std::max(1u, threads);
    int width = camera.width(), height = camera.height();
    if (static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) >
        default_limits().max_pixels)
        throw ResourceError("oracle: image of " + std::to_string(width) + "x" +
                            std::to_string(height) + " pixels exceeds the pixel limit");
    SceneFrame frame{frame_centre_, frame_scale_};
    const double need = EmbreeScene::required_margin(camera, frame);
    const double prebuilt = EmbreeScene::kBaseMargin + 0x1p-46 * kPrebuiltReach;
    // Views farther than the prebuilt scenes allow get scenes of their own (README.md).
    std::unique_ptr<EmbreeScene> wide_exterior, wide_cells;
    std::once_flag wide_once;
    const bool wide = need > prebuilt;
    if (wide && options_.walk)
        wide_exterior = std::make_unique<EmbreeScene>(
            BoxedPrimitives::exterior_triangles(*mesh_, *cells_), frame, need);
    std::vector<int32_t> eye_cells;
    if (camera.perspective() && options_.walk)
        eye_cells = oracle_detail::cells_around_eye(*mesh_, *cells_, camera.eye());
    const EmbreeScene* exterior = nullptr;
    if (options_.walk) exterior = wide ? wide_exterior.get() : &exterior_scene();
    if (!options_.walk && !wide) cell_scene(); // built before the workers start
    TraceScenes sc{exterior,
                   [&]() -> const EmbreeScene& {
                       if (!wide) return cell_scene();
                       std::call_once(wide_once, [&] {
                           wide_cells = std::make_unique<EmbreeScene>(
                               BoxedPrimitives::cells(*mesh_, *cells_), frame, need);
                       });
                       return *wide_cells;
                   },
                   &eye_cells, options_.walk, options_.force_general};
    EndGeometry geo(*mesh_, *cells_, std::fmax(1.0, frame_scale_), links_.get());
    const int rows = std::max(1, options_.rows_per_task);
    const auto tasks = static_cast<std::size_t>((height + rows - 1) / rows);
    std::vector<Worker> workers(threads);
    for (Worker& w : workers) w.ctx.policy = options_.filters;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    parallel_for(threads, threads, [&](std::size_t b, std::size_t e, unsigned) {
        for (std::size_t t = b; t < e; ++t) {
            for (std::size_t k; !stop && (k = next.fetch_add(1)) < tasks;) {
                int j0 = static_cast<int>(k) * rows, j1 = std::min(height, j0 + rows);
                for (int j = j0; j < j1; ++j)
                    for (int i = 0; i < width; ++i) {
                        trace_pixel(sc, geo, frame_of(camera, i, j), i, j, workers[t]);
                        sink(static_cast<unsigned>(t), k, i, j, workers[t].raw);
                    }
                if (!sink(static_cast<unsigned>(t), k, -1, -1, workers[t].raw)) stop = true;
            }
        }
    });
    OracleStats st;
    st.threads = threads;
    st.rays = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    for (const Worker& w : workers) merge_counters(st, w);
    // Each worker kept its first few; the first few of the image are among them.
    std::sort(st.first_overlaps.begin(), st.first_overlaps.end(),
              [](const OverlapEvidence& x, const OverlapEvidence& y) {
                  return x.j < y.j || (x.j == y.j && x.i < y.i);
              });
    if (st.first_overlaps.size() > kMaxOverlapExamples)
        st.first_overlaps.resize(kMaxOverlapExamples);
    st.margin = wide ? need : prebuilt;
    st.scene_rebuilt = wide;
    st.trace_seconds = sw.seconds();
    st.trace_cpu_seconds = process_cpu_seconds() - cpu0;
    return st;
}

PixelLists Oracle::trace(const Camera& camera, unsigned threads) const {
    const int rows = std::max(1, options_.rows_per_task);
    std::vector<Block> blocks(static_cast<std::size_t>((camera.height() + rows - 1) / rows));
    std::atomic<std::uint64_t> bytes{0};
    bool over_limit = false;
    const std::uint64_t per_segment = sizeof(CellSegment) + sizeof(SegmentEnds);
    OracleStats st =
        run(camera, threads,
            [&](unsigned, std::size_t task, int i, int, const std::vector<RawSegment>& raw) {
                Block& b = blocks[task];
                if (i >= 0) return append(raw, b), true;
                // A task is done. Workers stop at the limit; the error is thrown
                // after they have joined.
                std::uint64_t mine = b.segments.size() * per_segment;
                if (bytes.fetch_add(mine) + mine > options_.max_list_bytes)
                    return over_limit = true, false;
                return true;
            });
    if (over_limit)
        throw ResourceError("oracle: the pixel lists exceed " +
                            std::to_string(options_.max_list_bytes) + " bytes");
    PixelLists out = merge_blocks(camera.width(), camera.height(), blocks);
    out.constant_field = mesh_->point_scalars.empty();
    st.segments = out.segments.size();
    out.stats = st;
    return out;
}

OracleStats Oracle::trace_pixels(const Camera& camera, unsigned threads,
                                 const PixelSink& sink) const {
    std::vector<CellSegment> segs;
    std::vector<SegmentEnds> ends;
    std::atomic<std::uint64_t> count{0};
    std::vector<std::vector<CellSegment>> seg_of(std::max(1u, threads));
    std::vector<std::vector<SegmentEnds>> end_of(std::max(1u, threads));
    OracleStats st =
        run(camera, threads,
            [&](unsigned w, std::size_t, int i, int j, const std::vector<RawSegment>& raw) {
                if (i < 0) return true;
                auto& sg = seg_of[w];
                auto& en = end_of[w];
                sg.clear(), en.clear();
                for (const RawSegment& r : raw) {
                    sg.push_back({r.cell, r.t_in, r.t_out, r.s_in, r.s_out});
                    en.push_back({r.in, r.out});
                }
                count.fetch_add(raw.size(), std::memory_order_relaxed);
                sink(w, i, j, sg, en);
                return true;
            });
    st.segments = count.load();
    return st;
}

void Oracle::segments_of(std::span<const int32_t> cells, const Camera& camera,
                         const PixelRect& band, const SegmentFn& segment, ExactStats* exact) const {
    PixelRect rect;
    const auto& pts = mesh_->points;
    std::vector<PixelRect> cell_rect(cells.size()); // a pixel tests the cells whose rect holds it
    for (std::size_t k = 0; k < cells.size(); ++k) {
        Vec3 v[8];
        int n = 0;
        for (int32_t id : mesh_->cell(static_cast<std::size_t>(cells[k])))
            v[n++] = pts[static_cast<std::size_t>(id)];
        bool exact_rect;
        cell_rect[k] = projected_rect(camera, v, n, exact_rect).intersect(band);
        rect.extend(cell_rect[k]);
    }
    if (rect.empty()) return;
    EndGeometry geo(*mesh_, *cells_, std::fmax(1.0, frame_scale_));
    Worker w;
    w.ctx.policy = options_.filters;
    std::vector<bool> disjoint;
    for (int j = rect.y0; j <= rect.y1; ++j)
        for (int i = rect.x0; i <= rect.x1; ++i) {
            RayFrame f = frame_of(camera, i, j);
            w.cache.next_ray();
            f.cache = &w.cache;
            w.raw.clear();
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const PixelRect& r = cell_rect[k];
                if (i < r.x0 || i > r.x1 || j < r.y0 || j > r.y1) continue;
                oracle_detail::clip_cell(geo, cells[k], f, options_.force_general, w.ctx, w.clip,
                                         w.raw);
            }
            if (w.raw.empty()) continue;
            sort_segments(geo, f, i, j, false, w.raw, disjoint, w.ctx, w.stats);
            for (std::size_t k = w.raw.size(); k-- > 0;) {
                const RawSegment& r = w.raw[k];
                segment(i, j, r.t_in, r.t_out, r.s_in, r.s_out);
            }
        }
    if (exact) *exact += w.ctx.stats;
}

bool Oracle::cell_convex(int32_t cell) const {
    return cells_->cells[static_cast<std::size_t>(cell)].convex != 0;
}

std::int64_t Oracle::validate_exact(const PixelLists& lists, const Camera& camera) const {
    VO_CHECK(lists.width == camera.width() && lists.height == camera.height());
    EndGeometry geo(*mesh_, *cells_, std::fmax(1.0, frame_scale_));
    ExactContext ctx;
    std::int64_t bad = 0;
    for (int j = 0; j < lists.height; ++j) {
        for (int i = 0; i < lists.width; ++i) {
            RayFrame f = frame_of(camera, i, j);
            auto ends = lists.ends_at(lists.pixel_index(i, j));
            for (std::size_t k = 0; k < ends.size(); ++k) {
                if (geo.compare(ends[k].in, Sign::negative, ends[k].out, Sign::positive, f, ctx) !=
                    Sign::negative)
                    ++bad;
                else if (k > 0 && geo.compare(ends[k - 1].out, Sign::positive, ends[k].in,
                                              Sign::negative, f, ctx) == Sign::positive)
                    ++bad;
            }
        }
    }
    return bad;
}

std::size_t Oracle::num_triangles() const {
    return cells_->tris.size();
}
std::array<int32_t, 3> Oracle::triangle(int32_t tri) const {
    return cells_->vertex_ids(*mesh_, tri);
}
int32_t Oracle::triangle_cell(int32_t tri) const {
    return cells_->tri_cell[static_cast<std::size_t>(tri)];
}
std::int64_t Oracle::nonconvex_cells() const {
    return cells_->nonconvex;
}

} // namespace vo
