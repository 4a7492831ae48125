// SXMPVO performance (issue "sorter", paper Tables 1, 3 and Figs. 9, 11): per-phase times and
// cells per second at 1024x1024 for the 1.5M-cell slabs (50 gaps) and the ~1M-cell helix, on
// one and two threads; growth with n (helix 0.45M, 1M, 1.5M) and with a (slabs 0..95 gaps).
// Counters are per sort; wall time is the benchmark's own.
#include "mesh/io/mesh_io.h"
#include "scenes.h"
#include "sort/exterior_pass.h"
#include "sort/relation_graph.h"
#include "sort/sxmpvo.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace vo;

void report(benchmark::State& state, const SortResult& r) {
    const SortStats& s = r.stats;
    state.counters["n"] = static_cast<double>(s.n);
    state.counters["b"] = static_cast<double>(s.b);
    state.counters["a"] = static_cast<double>(s.a);
    state.counters["wh"] = static_cast<double>(s.wh);
    state.counters["pn"] = static_cast<double>(s.pn_relations);
    state.counters["head_pct"] =
        s.a ? 100.0 * static_cast<double>(s.head_insertions) / static_cast<double>(s.a) : 100.0;
    state.counters["I_ms"] = 1e3 * s.times.arrows;
    state.counters["II_ms"] = 1e3 * s.times.exterior;
    state.counters["III_ms"] = 1e3 * s.times.abuffer;
    state.counters["IV_ms"] = 1e3 * s.times.dfs;
    state.counters["peak_MB"] = static_cast<double>(s.peak_bytes) / 1e6;
    state.counters["exact"] = static_cast<double>(s.exact.total());
    state.counters["cells_per_s"] =
        benchmark::Counter(static_cast<double>(s.n), benchmark::Counter::kIsIterationInvariantRate);
}

void run(benchmark::State& state, const bench::Scene& scene, int size, unsigned threads) {
    SxmpvoSorter sorter(*scene.topo);
    Camera cam(bench::scene_view(scene.mesh, size));
    SortOptions opt;
    opt.threads = threads;
    SortResult r;
    for (auto _ : state) {
        r = sorter.sort(cam, opt);
        benchmark::DoNotOptimize(r.order.data());
    }
    report(state, r);
    state.counters["mesh_MB"] =
        static_cast<double>(scene.mesh.memory_bytes() + scene.topo->memory_bytes()) / 1e6;
}

// A mesh file (--mesh FILE) seen from --dir X,Y,Z (default 1,1,1, as `visorder sort --view
// auto`) at --size N (default 1024), on --threads T (default 1): the measurement.
struct FileArgs {
    std::string mesh;
    Vec3 dir{1, 1, 1};
    int size = 1024;
    unsigned threads = 1;
    int tile = SortOptions{}.tile;
};

// The --mesh file and its topology, read on first use and shared by BM_File, BM_FileDfs and
// BM_FileTiles (the process times one mesh).
const bench::Scene& file_scene(const FileArgs& args) {
    static bench::Scene scene;
    if (!scene.topo) {
        scene.mesh = read_mesh(args.mesh);
        scene.topo = std::make_unique<Topology>(scene.mesh);
    }
    return scene;
}

// The view of --dir and --size on it (perspective).
View file_view(const bench::Scene& scene, const FileArgs& args) {
    return framed_view(scene.mesh.bounds(), -args.dir, args.size, args.size,
                       Projection::perspective);
}

void BM_File(benchmark::State& state, const FileArgs& args) {
    const bench::Scene& scene = file_scene(args);
    SxmpvoSorter sorter(*scene.topo);
    Camera cam(file_view(scene, args));
    SortOptions opt;
    opt.threads = args.threads;
    opt.tile = args.tile;
    SortResult r;
    for (auto _ : state) {
        r = sorter.sort(cam, opt);
        benchmark::DoNotOptimize(r.order.data());
    }
    report(state, r);
    state.counters["mesh_MB"] = static_cast<double>(scene.mesh.memory_bytes()) / 1e6;
}

// Phase IV alone on the same view (arrows computed once, no PN relations): the relation graph
// and the depth-first search, for profiling.
void BM_FileDfs(benchmark::State& state, const FileArgs& args) {
    const bench::Scene& scene = file_scene(args);
    FacePlanes planes(*scene.topo);
    Camera cam(file_view(scene, args));
    ExactContext ctx;
    std::vector<int8_t> arrows;
    std::vector<uint8_t> has_front;
    compute_arrows(*scene.topo, planes, cam, 1, arrows, has_front, ctx);
    PnGraph pn;
    for (auto _ : state) {
        RelationGraph g(*scene.topo, arrows, pn);
        DfsResult r = depth_first_order(g, has_front, 64);
        benchmark::DoNotOptimize(r.order.data());
    }
}

// Phase III's tiles alone (Phase II done once), one thread, the pairs collected but not merged.
void BM_FileTiles(benchmark::State& state, const FileArgs& args) {
    const bench::Scene& scene = file_scene(args);
    FacePlanes planes(*scene.topo);
    Camera cam(file_view(scene, args));
    PixelGrid grid(cam);
    ExactContext ctx;
    int shift = 3;
    while (shift < 8 && (2 << shift) <= args.tile) ++shift;
    ExteriorPass pass =
        exterior_pass(*scene.topo, planes, exterior_points(*scene.topo), grid, shift, 1, ctx);
    PixTile tile;
    for (auto _ : state) {
        PnCollector pn;
        PixStats stats;
        for (std::size_t t = 0; t + 1 < pass.bin_start.size(); ++t) {
            const uint32_t b = pass.bin_start[t], e = pass.bin_start[t + 1];
            if (b == e) continue;
            tile.run(grid, *scene.topo, pass.tile_rect(t, grid.screen()), pass.faces.data(),
                     pass.bins.data() + b, e - b, ctx, stats, [&](const PnFound& p) { pn.add(p); });
        }
        benchmark::DoNotOptimize(pn.size());
    }
}

// Removes --mesh, --dir, --size, --threads, --tile from argv (the rest goes to Google Benchmark).
bool parse_file_args(int& argc, char** argv, FileArgs& a) {
    int out = 1;
    for (int k = 1; k < argc; ++k) {
        auto is = [&](const char* name) { return std::strcmp(argv[k], name) == 0 && k + 1 < argc; };
        if (is("--mesh")) {
            a.mesh = argv[++k];
        } else if (is("--dir")) {
            if (std::sscanf(argv[++k], "%lf,%lf,%lf", &a.dir.x, &a.dir.y, &a.dir.z) != 3) {
                std::fprintf(stderr, "bench_sort: --dir X,Y,Z\n");
                std::exit(2);
            }
        } else if (is("--size")) {
            a.size = std::atoi(argv[++k]);
        } else if (is("--tile")) {
            a.tile = std::atoi(argv[++k]);
        } else if (is("--threads")) {
            a.threads = static_cast<unsigned>(std::atoi(argv[++k]));
        } else {
            argv[out++] = argv[k];
        }
    }
    argc = out;
    return !a.mesh.empty();
}

void BM_SlabsGaps(benchmark::State& state) {
    run(state, bench::slabs_scene(static_cast<int>(state.range(0))),
        static_cast<int>(state.range(1)), static_cast<unsigned>(state.range(2)));
}
void BM_Helix(benchmark::State& state) {
    run(state, bench::helix_scene(state.range(0)), static_cast<int>(state.range(1)),
        static_cast<unsigned>(state.range(2)));
}

} // namespace

// The scenes at 1024x1024, one and two threads.
BENCHMARK(BM_SlabsGaps)
    ->Args({50, 1024, 1})
    ->Args({50, 1024, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Helix)
    ->Args({1000000, 1024, 1})
    ->Args({1000000, 1024, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Growth with n (Fig. 9) and with the exterior area a (Fig. 11, 375x450 in the paper).
BENCHMARK(BM_Helix)
    ->Args({450000, 1024, 1})
    ->Args({1500000, 1024, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SlabsGaps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Apply([](benchmark::internal::Benchmark* b) {
        for (int g = 0; g <= 95; g += 19) b->Args({g, 450, 1});
    });

// bench_sort [--mesh FILE [--dir X,Y,Z] [--size N] [--threads T]] [benchmark flags]: with
// --mesh, only that mesh is timed (e.g. `visorder gen slabs --nx 50 --ny 50 --nz 100 --gaps 50`).
int main(int argc, char** argv) {
    FileArgs file;
    if (parse_file_args(argc, argv, file)) {
        benchmark::ClearRegisteredBenchmarks();
        benchmark::RegisterBenchmark("BM_File", BM_File, file)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->ComputeStatistics("min", [](const std::vector<double>& v) {
                return *std::min_element(v.begin(), v.end());
            });
        benchmark::RegisterBenchmark("BM_FileTiles", BM_FileTiles, file)
            ->Unit(benchmark::kMillisecond)
            ->ComputeStatistics("min", [](const std::vector<double>& v) {
                return *std::min_element(v.begin(), v.end());
            });
        benchmark::RegisterBenchmark("BM_FileDfs", BM_FileDfs, file)
            ->Unit(benchmark::kMillisecond)
            ->ComputeStatistics("min", [](const std::vector<double>& v) {
                return *std::min_element(v.begin(), v.end());
            });
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
