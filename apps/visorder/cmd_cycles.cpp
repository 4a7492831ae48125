// visorder cycles MESH: the cycle-detection report over one view or a sphere of views.
#include "common.h"
#include "core/error.h"
#include "core/timer.h"
#include "format.h"
#include "mesh/io/mesh_io.h"
#include "mesh/topology.h"
#include "progress.h"
#include "report.h"
#include "sort/sorter.h"
#include "submesh.h"
#include "view_arg.h"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder cycles MESH [--view V | --views N] [--size WxH] [--sorter S] [--threads N]
                      [--max-cycles K] [--top T] [--out-vtk FILE] [--progress]
                      [--scalar NAME] [--json]

Looks for visibility cycles: for each view, the sorter's relations (MPVO arrows across shared
faces and PN relations across ray-gaps) are searched for strongly connected components, and a
shortest witness cycle of each is reported with its evidence, re-checked with exact predicates:
an MPVO step names the shared triangle's point ids; a PN step names the pixel whose ray crosses
the gap and the two exterior triangles it leaves and enters. The topology and the sorter (its
face planes) are built once and reused for every view.

With --views N (default 8) the views are N directions spread evenly on a sphere around the mesh
(eye in that direction from the centre, framing the bounds), each once in perspective and once
orthographic: 2N views. A summary lists which cells take part in cycles in how many views.

options:
  --view V         one view instead: a JSON file, inline JSON '{...}', or auto[:X,Y,Z]
  --views N        N sphere directions, perspective and orthographic (default 8; 1..10000)
  --size WxH       image size of the generated views (default 512x512)
  --sorter S       sxmpvo (default) or mpvo
  --threads N      threads per sort (default 1; 0: every hardware thread)
  --max-cycles K   witness cycles reported per view (default 16; more components are counted)
  --top T          cells listed in the summary table (default 10)
  --out-vtk FILE   write the cells in any cycle (VTK BINARY) with the cell arrays cycle_views
                   (views in which the cell is in a reported cycle) and file_cell_id (its id in
                   MESH); with no cyclic cell the file holds no cells
  --progress       a progress line on standard error even when it is not a terminal
  --scalar NAME    the point field carried into --out-vtk (default: the first point scalar)
  --json           print a JSON report instead of text

exit status: 0 no view is cyclic; 1 some view is cyclic (a fault found); 2 bad usage;
3 invalid input.

examples:
  visorder cycles mesh.vtk
  visorder cycles mesh.vtk --views 32 --size 256x256 --out-vtk cyclic.vtk
  visorder cycles mesh.vtk --view auto:0,0,1 --json
)HELP";

struct ViewCase {
    std::string label; // "perspective 3/8", or the --view label
    Vec3 eye_dir{};    // zero for a given view
    View view;
};

struct ViewOutcome {
    SortResult result; // order dropped
    double seconds = 0;
};

std::vector<ViewCase> make_views(const Args& args, const Bounds3& bounds,
                                 std::optional<std::pair<int, int>> size,
                                 const std::optional<ViewArg>& given) {
    if (given) return {ViewCase{given->label(), {}, given->resolve(bounds, size)}};
    int n = static_cast<int>(args.integer("views", 8, 1, 10000));
    auto [w, h] = size.value_or(std::pair<int, int>{512, 512});
    std::vector<Vec3> dirs = sphere_directions(n);
    std::vector<ViewCase> out;
    for (Projection p : {Projection::perspective, Projection::orthographic})
        for (int k = 0; k < n; ++k)
            out.push_back(
                {std::string(to_string(p)) + " " + std::to_string(k + 1) + "/" + std::to_string(n),
                 dirs[static_cast<std::size_t>(k)],
                 framed_from(bounds, dirs[static_cast<std::size_t>(k)], w, h, p)});
    return out;
}

// cycle_views[c]: number of views in which cell c is in a reported witness cycle.
std::vector<int32_t> count_cycle_views(std::size_t cells, const std::vector<ViewOutcome>& outs) {
    std::vector<int32_t> count(cells, 0), stamp(cells, -1);
    for (std::size_t v = 0; v < outs.size(); ++v)
        for (const Cycle& cy : outs[v].result.cycles)
            for (int32_t c : cy.cells) {
                auto i = static_cast<std::size_t>(c);
                if (stamp[i] == static_cast<int32_t>(v)) continue;
                stamp[i] = static_cast<int32_t>(v), ++count[i];
            }
    return count;
}

// Cells with a non-zero count, most views first (ties: smaller id first).
std::vector<int32_t> cyclic_cells(const std::vector<int32_t>& count) {
    std::vector<int32_t> cells;
    for (std::size_t c = 0; c < count.size(); ++c)
        if (count[c] > 0) cells.push_back(static_cast<int32_t>(c));
    std::stable_sort(cells.begin(), cells.end(), [&](int32_t a, int32_t b) {
        return count[static_cast<std::size_t>(a)] > count[static_cast<std::size_t>(b)];
    });
    return cells;
}

std::string dir_text(Vec3 d) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", d.x, d.y, d.z);
    return buf;
}

struct CyclesRun {
    std::string sorter;
    std::vector<ViewCase> views;
    std::vector<ViewOutcome> outcomes;
    std::vector<int32_t> count;  // per cell
    std::vector<int32_t> ranked; // cells in cycles, most views first
    int64_t cyclic_views = 0;
    std::size_t top = 10;
    std::string out_vtk;
    double read_s = 0, topology_s = 0, setup_s = 0, views_s = 0;
};

void write_text(Io& io, const CyclesRun& run, const Topology& topo) {
    const Mesh& m = topo.mesh();
    io.out << "cycles " << m.source << ": "
           << plural(static_cast<int64_t>(run.views.size()), "view", "views") << ", sorter "
           << run.sorter << ", " << group(static_cast<int64_t>(m.num_cells())) << " cells\n";
    for (std::size_t v = 0; v < run.views.size(); ++v) {
        const SortResult& r = run.outcomes[v].result;
        const ViewCase& vc = run.views[v];
        io.out << "  view " << v + 1 << ": " << vc.label
               << (max_abs(vc.eye_dir) > 0 ? ", eye direction " + dir_text(vc.eye_dir) : "") << ": "
               << (r.cyclic() ? "CYCLIC, " + plural(r.stats.cyclic_components, "cyclic component",
                                                    "cyclic components")
                              : std::string("acyclic"))
               << " (" << format_seconds(run.outcomes[v].seconds) << ")\n";
    }
    for (std::size_t v = 0; v < run.views.size(); ++v) {
        const SortResult& r = run.outcomes[v].result;
        if (!r.cyclic()) continue;
        io.out << "\nview " << v + 1 << " (" << run.views[v].label
               << "): " << view_to_json(run.views[v].view) << "\n";
        io.out << cycles_text(topo, r);
    }
    io.out << "\n"
           << row("cyclic views",
                  group(run.cyclic_views) + " of " + group(static_cast<int64_t>(run.views.size())));
    io.out << row("cells in cycles", group(static_cast<int64_t>(run.ranked.size())));
    if (!run.ranked.empty()) {
        io.out << "  top cells (most views first):\n      file id   views  type\n";
        for (std::size_t k = 0; k < std::min(run.top, run.ranked.size()); ++k) {
            auto c = static_cast<std::size_t>(run.ranked[k]);
            char buf[128];
            std::snprintf(buf, sizeof buf, "  %11lld  %6d  %s\n",
                          static_cast<long long>(m.file_id(c)), run.count[c],
                          to_string(m.cell_types[c]));
            io.out << buf;
        }
    }
    io.out << row("time", "read " + format_seconds(run.read_s) + ", topology " +
                              format_seconds(run.topology_s) + ", sorter setup " +
                              format_seconds(run.setup_s) + ", views " +
                              format_seconds(run.views_s));
    if (!run.out_vtk.empty()) io.out << row("cyclic cells written to", run.out_vtk);
}

void write_view_json(JsonWriter& w, const ViewCase& vc, const ViewOutcome& o,
                     const Topology& topo) {
    w.begin_object().field("label", vc.label);
    if (max_abs(vc.eye_dir) > 0) {
        w.key("eye_direction");
        write_vec3_json(w, vc.eye_dir);
    }
    w.key("view");
    write_view(w, vc.view);
    write_cycles_members(w, topo, o.result);
    w.field("pn_relations", o.result.stats.pn_relations).field("time_s", o.seconds).end_object();
}

void write_json(Io& io, const CyclesRun& run, const Topology& topo) {
    const Mesh& m = topo.mesh();
    JsonWriter w;
    w.begin_object().field("mesh", m.source).field("sorter", run.sorter);
    w.field("cells", static_cast<uint64_t>(m.num_cells()));
    w.field("views_total", static_cast<uint64_t>(run.views.size()))
        .field("cyclic_views", run.cyclic_views);
    w.key("views").begin_array();
    for (std::size_t v = 0; v < run.views.size(); ++v)
        write_view_json(w, run.views[v], run.outcomes[v], topo);
    w.end_array().field("cells_in_cycles", static_cast<uint64_t>(run.ranked.size()));
    w.key("top_cells").begin_array();
    for (std::size_t k = 0; k < std::min(run.top, run.ranked.size()); ++k) {
        auto c = static_cast<std::size_t>(run.ranked[k]);
        w.begin_object().field("file_id", m.file_id(c)).field("views", run.count[c]);
        w.field("type", to_string(m.cell_types[c])).end_object();
    }
    w.end_array();
    if (!run.out_vtk.empty()) w.field("out_vtk", run.out_vtk);
    w.key("times_s").begin_object().field("read", run.read_s).field("topology", run.topology_s);
    w.field("sorter_setup", run.setup_s).field("views", run.views_s).end_object().end_object();
    emit_json(io, w);
}

void write_cyclic_vtk(const CyclesRun& run, const Mesh& mesh) {
    std::vector<int32_t> cells = run.ranked;
    std::sort(cells.begin(), cells.end()); // file order
    Mesh sub = submesh(mesh, cells);
    VtkWriteOptions opt;
    opt.title = "visorder cycles: cells in visibility cycles of " + mesh.source;
    NamedArray views{"cycle_views", {}}, ids{"file_cell_id", {}};
    for (int32_t c : cells) {
        views.values.push_back(run.count[static_cast<std::size_t>(c)]);
        ids.values.push_back(static_cast<double>(mesh.file_id(static_cast<std::size_t>(c))));
    }
    opt.cell_data = {std::move(views), std::move(ids)};
    write_vtk(sub, run.out_vtk, opt);
}

void sort_views(CyclesRun& run, const Sorter& sorter, const SortOptions& opt, Progress& progress) {
    Stopwatch total;
    for (std::size_t v = 0; v < run.views.size(); ++v) {
        progress.update("cycles: view " + std::to_string(v + 1) + "/" +
                        std::to_string(run.views.size()) + " (" + run.views[v].label + "), " +
                        std::to_string(run.cyclic_views) + " cyclic so far");
        Camera cam(run.views[v].view, run.views[v].label);
        Stopwatch clock;
        ViewOutcome o{sorter.sort(cam, opt), 0};
        o.seconds = clock.seconds();
        validate_order(o.result.order, static_cast<std::size_t>(o.result.stats.n));
        o.result.order = {};
        run.cyclic_views += o.result.cyclic() ? 1 : 0;
        run.outcomes.push_back(std::move(o));
    }
    progress.update("cycles: " + std::to_string(run.views.size()) + " views, " +
                    std::to_string(run.cyclic_views) + " cyclic");
    progress.finish();
    run.views_s = total.seconds();
}

int run_cycles(const std::vector<std::string>& argv, Io& io) {
    Args args("cycles", argv,
              {{"view", true},
               {"views", true},
               {"size", true},
               {"sorter", true},
               {"threads", true},
               {"max-cycles", true},
               {"top", true},
               {"out-vtk", true},
               {"progress", false},
               {"scalar", true},
               {"json", false},
               kTetrahedralizeOption,
               kCellIdsOption});
    const std::string& path = args.positional(0, "MESH (the mesh to examine)");
    args.expect_positionals(1);
    args.exclusive("view", "views");
    CyclesRun run;
    run.sorter = checked_sorter_name(args);
    run.top = static_cast<std::size_t>(args.integer("top", 10, 0, 1000000));
    run.out_vtk = args.value("out-vtk").value_or("");
    SortOptions opt;
    opt.threads = threads_option(args);
    opt.max_cycles = static_cast<int>(args.integer("max-cycles", 16, 1, 100000));
    auto size = size_option(args);
    args.integer("views", 8, 1, 10000); // check the value before reading the mesh
    std::optional<ViewArg> given;
    if (auto v = args.value("view")) given.emplace(*v, "cycles");
    Mesh mesh = load_mesh(args, path, io, run.read_s);
    run.views = make_views(args, mesh.bounds(), size, given);
    Stopwatch clock;
    Topology topo(mesh, nullptr, opt.threads);
    run.topology_s = clock.lap();
    auto sorter = make_sorter(run.sorter, topo, opt.threads);
    run.setup_s = clock.lap();
    Progress progress(io, io.err_is_terminal || args.flag("progress"));
    sort_views(run, *sorter, opt, progress);
    run.count = count_cycle_views(mesh.num_cells(), run.outcomes);
    run.ranked = cyclic_cells(run.count);
    if (!run.out_vtk.empty()) write_cyclic_vtk(run, mesh);
    if (args.flag("json"))
        write_json(io, run, topo);
    else
        write_text(io, run, topo);
    return run.cyclic_views > 0 ? 1 : 0;
}

const CommandRegistrar kCycles({"cycles",
                                "cycle-detection report over one view or a sphere of views",
                                with_split_help(kHelp), 40, run_cycles});

} // namespace

} // namespace vo::cli
