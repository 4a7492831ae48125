// visorder sort MESH --view V: one back-to-front order, its statistics and its cycles.
#include "common.h"
#include "core/error.h"
#include "core/timer.h"
#include "format.h"
#include "mesh/topology.h"
#include "order_file.h"
#include "report.h"
#include "sort/sorter.h"
#include "view_arg.h"

#include <ctime>
#include <ostream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder sort MESH --view V [--sorter sxmpvo|mpvo] [--order FILE] [--threads N]
                    [--size WxH] [--allow-cycles] [--resolve] [--float-only] [--scalar NAME]
                    [--json]

Computes a back-to-front visibility order of all cells for one view and prints the figures of
the paper's Tables 1 and 3 for the run: n, b (exterior triangles scanned), a (pixel fragments),
w*h (A-buffer pixels), PN relations (and pairs before removing duplicates), insertions at the
head of their PIX list, the time of each of the four phases (and of the cycle search), the peak
memory of the sorter's own data, and the exact predicate fallbacks. A visibility cycle is
reported with its evidence (each relation's shared triangle or pixel and exterior triangles),
whether it was re-checked exactly, and the relations broken to complete the order.

options:
  --view V         a view JSON file, inline JSON ('{...}'), or auto[:X,Y,Z] (a framed
                   perspective view with the eye in direction X,Y,Z from the centre; default
                   auto:1,1,1)
  --size WxH       image size of an auto view (default 512x512); overrides a JSON view's size
  --sorter S       sxmpvo (default: exact in image space) or mpvo (MPVO arrows only)
  --order FILE     write the order: one 0-based cell id per line, back to front, in the mesh
                   file's own cell ids (written to a temporary file, then renamed)
  --threads N      threads for the topology and phases I and III (default 1; 0: every
                   hardware thread)
  --allow-cycles   exit 0 even when the view is cyclic (the order is written either way)
  --resolve        sxmpvo, cyclic views: the order by strongly connected components, back to
                   front, each cyclic component on one line of the order file (a unit, which
                   visorder render and verify composite exactly per pixel; docs/cli.md)
  --float-only     plain floating point instead of filtered exact predicates (for stability
                   studies only: the order is no longer guaranteed)
  --scalar NAME    the field to read (no influence on the order)
  --json           print a JSON report instead of text

exit status: 0 done; 1 the view is cyclic (unless --allow-cycles); 2 bad usage; 3 invalid input.

examples:
  visorder sort mesh.vtk --view auto --order order.txt
  visorder sort mesh.vtk --view view.json --threads 2 --json
  visorder sort sticks.vtk --view auto:0,0,1 --allow-cycles
)HELP";

struct SortRun {
    std::string view_label;
    View view;
    std::string sorter, order_path;
    unsigned threads = 1;
    bool float_only = false;
    double read_s = 0, topology_s = 0, setup_s = 0;
    std::size_t order_ids = 0; // lines written (file cells once each with --cell-ids parent)
    // Process CPU seconds (every thread) of reading, the topology, the sorter's set-up (face
    // planes) and the sort: on a shared machine less sensitive to other load than wall time.
    double read_cpu = 0, topology_cpu = 0, setup_cpu = 0, sort_cpu = 0;
};

double cpu_seconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

void write_json(Io& io, const SortRun& run, const Topology& topo, const SortResult& r) {
    JsonWriter w;
    w.begin_object().field("mesh", topo.mesh().source).field("view_source", run.view_label);
    w.key("view");
    write_view(w, run.view);
    w.field("sorter", run.sorter).field("threads", run.threads);
    w.field("arith", run.float_only ? "float_only" : "exact");
    if (!run.order_path.empty()) w.field("order_file", run.order_path);
    w.key("stats");
    write_sort_stats_json(w, r.stats);
    w.key("times_s").begin_object().field("read", run.read_s).field("topology", run.topology_s);
    w.field("setup", run.setup_s).end_object();
    w.key("cpu_times_s").begin_object().field("read", run.read_cpu);
    w.field("topology", run.topology_cpu).field("setup", run.setup_cpu);
    w.field("sort", run.sort_cpu).end_object();
    write_cycles_members(w, topo, r);
    w.end_object();
    emit_json(io, w);
}

void write_text(Io& io, const SortRun& run, const Topology& topo, const SortResult& r) {
    const View& v = run.view;
    io.out << "sort " << topo.mesh().source << ": view " << run.view_label << " (" << v.width << "x"
           << v.height << " " << to_string(v.projection) << "), sorter " << run.sorter << ", "
           << plural(run.threads, "thread", "threads") << (run.float_only ? ", FLOAT ONLY" : "")
           << "\n";
    io.out << row("read, topology, set-up", format_seconds(run.read_s) + ", " +
                                                format_seconds(run.topology_s) + ", " +
                                                format_seconds(run.setup_s));
    io.out << sort_stats_text(r.stats) << cycles_text(topo, r);
    if (!run.order_path.empty())
        io.out << "  order written to " << run.order_path << " ("
               << group(static_cast<int64_t>(run.order_ids)) << " cell ids, back to front)\n";
}

int run_sort(const std::vector<std::string>& argv, Io& io) {
    Args args("sort", argv,
              {{"view", true},
               {"size", true},
               {"sorter", true},
               {"order", true},
               {"threads", true},
               {"allow-cycles", false},
               {"resolve", false},
               {"float-only", false},
               {"scalar", true},
               {"json", false},
               kTetrahedralizeOption,
               kCellIdsOption});
    const std::string& path = args.positional(0, "MESH (the mesh to sort)");
    args.expect_positionals(1);
    if (!args.value("view")) throw UsageError("sort: missing --view V (a file, '{...}' or auto)");
    SortRun run;
    run.threads = threads_option(args);
    run.sorter = checked_sorter_name(args);
    run.order_path = args.value("order").value_or("");
    run.float_only = args.flag("float-only");
    auto size = size_option(args);
    ViewArg view_arg(*args.value("view"), "sort");
    run.view_label = view_arg.label();
    double cpu = cpu_seconds();
    Mesh mesh = load_mesh(args, path, io, run.read_s);
    run.read_cpu = cpu_seconds() - cpu;
    run.view = view_arg.resolve(mesh.bounds(), size);
    Camera cam(run.view, view_arg.label());
    Stopwatch clock;
    cpu = cpu_seconds();
    Topology topo(mesh, nullptr, run.threads);
    run.topology_s = clock.lap();
    run.topology_cpu = cpu_seconds() - cpu;
    cpu = cpu_seconds();
    auto sorter = make_sorter(run.sorter, topo, run.threads);
    run.setup_s = clock.lap();
    run.setup_cpu = cpu_seconds() - cpu;
    SortOptions opt;
    opt.threads = run.threads;
    opt.arith = run.float_only ? Arith::float_only : Arith::exact;
    opt.resolve = args.flag("resolve");
    cpu = cpu_seconds();
    SortResult r = sorter->sort(cam, opt);
    run.sort_cpu = cpu_seconds() - cpu;
    validate_order(r.order, topo.num_cells());
    if (!run.order_path.empty())
        run.order_ids = write_order_file(mesh, r.order, run.order_path, r.units);
    if (args.flag("json"))
        write_json(io, run, topo, r);
    else
        write_text(io, run, topo, r);
    if (!r.cyclic() || args.flag("allow-cycles")) return 0;
    io.err << "visorder: sort: the view is cyclic ("
           << plural(r.stats.cyclic_components, "cyclic component", "cyclic components")
           << "); --allow-cycles accepts it\n";
    return 1;
}

const CommandRegistrar kSort({"sort", "a back-to-front order for one view, its timings and cycles",
                              with_split_help(kHelp), 30, run_sort});

} // namespace

} // namespace vo::cli
