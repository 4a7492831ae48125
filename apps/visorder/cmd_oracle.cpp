// visorder oracle MESH --view V --out IMG: the Embree ray-per-pixel reference image and the
// per-pixel cell lists.
#ifdef VISORDER_WITH_ORACLE
#include "common.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/timer.h"
#include "format.h"
#include "image_out.h"
#include "mesh/topology.h"
#include "oracle/oracle.h"
#include "oracle/oracle_image.h"
#include "tf_arg.h"
#include "view_arg.h"

#include <ostream>
#include <sstream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder oracle MESH --view V [--out IMG] [--lists FILE.csv] [--tf TF]
                      [--threads N] [--size WxH] [--scalar NAME] [--json]

The reference: one ray per pixel centre, every cell the ray meets (its interior, in a segment of
positive length) in exact depth order, decided with filtered exact predicates (Embree only
proposes candidate cells). Writes the reference image (each pixel's segments composited back to
front with the exact integrator) and, with --lists, every pixel's segments as CSV: i,j,cell,
t_in,t_out,s_in,s_out (cell in the file's own ids, t along the pixel ray, s the field).

examples:
  visorder oracle mesh.vtk --view auto --out reference.npy
  visorder oracle mesh.vtk --view view.json --lists lists.csv --json
)HELP";

void write_lists_csv(const PixelLists& lists, const Mesh& mesh, const std::string& path) {
    std::ostringstream out;
    out.precision(17);
    out << "i,j,cell,t_in,t_out,s_in,s_out\n";
    for (int j = 0; j < lists.height; ++j)
        for (int i = 0; i < lists.width; ++i)
            for (const CellSegment& s : lists.pixel(i, j))
                out << i << ',' << j << ',' << mesh.file_id(static_cast<std::size_t>(s.cell)) << ','
                    << s.t_in << ',' << s.t_out << ',' << s.s_in << ',' << s.s_out << '\n';
    write_file_atomically(path, out.str());
}

int run_oracle(const std::vector<std::string>& argv, Io& io) {
    Args args("oracle", argv,
              {{"view", true},
               {"out", true},
               {"lists", true},
               {"tf", true},
               {"threads", true},
               {"size", true},
               {"scalar", true},
               {"json", false},
               kTetrahedralizeOption,
               kCellIdsOption});
    const std::string& path = args.positional(0, "MESH");
    args.expect_positionals(1);
    if (!args.value("view")) throw UsageError("oracle: missing --view V");
    if (!args.value("out") && !args.value("lists"))
        throw UsageError("oracle: give --out IMG and/or --lists FILE");
    if (args.value("out")) check_image_path(*args.value("out"), "oracle");
    unsigned threads = threads_option(args);
    ViewArg view_arg(*args.value("view"), "oracle");
    double read_s = 0;
    Mesh mesh = load_mesh(args, path, io, read_s);
    TransferFunction tf = resolve_tf(args.value("tf").value_or("default"), mesh, "oracle");
    View view = view_arg.resolve(mesh.bounds(), size_option(args));
    Camera cam(view, view_arg.label());
    Stopwatch clock;
    Topology topo(mesh, nullptr, threads);
    double topo_s = clock.lap();
    Oracle oracle(mesh, topo);
    double build_s = clock.lap();
    PixelLists lists = oracle.trace(cam, threads);
    double trace_s = clock.lap();
    if (args.value("out")) {
        float bg[3] = {0, 0, 0};
        write_image(oracle_image(lists, cam, tf, {}, threads), *args.value("out"), bg);
    }
    if (args.value("lists")) write_lists_csv(lists, mesh, *args.value("lists"));
    double image_s = clock.lap();
    if (args.flag("json")) {
        JsonWriter w;
        w.begin_object().field("mesh", path);
        w.key("view");
        write_view(w, view);
        w.key("stats");
        write_json(w, lists.stats);
        w.key("times_s")
            .begin_object()
            .field("read", read_s)
            .field("topology", topo_s)
            .field("build", build_s);
        w.field("trace", trace_s).field("write", image_s).end_object();
        w.end_object();
        emit_json(io, w);
    } else {
        const OracleStats& s = lists.stats;
        io.out << "oracle " << path << ": " << view.width << "x" << view.height << " "
               << to_string(view.projection) << ", " << plural(threads, "thread", "threads")
               << "\n";
        io.out << row("rays", group(static_cast<int64_t>(s.rays)));
        io.out << row("segments", group(static_cast<int64_t>(s.segments)) + " (" +
                                      group(static_cast<int64_t>(s.candidates)) +
                                      " candidate cells)");
        io.out << row("edge/vertex rays", group(static_cast<int64_t>(s.edge_vertex)));
        io.out << row("grazes rejected", group(static_cast<int64_t>(s.grazes)));
        io.out << row("exact adjudications", group(static_cast<int64_t>(s.exact.total())));
        io.out << row("build, trace", format_seconds(build_s) + ", " + format_seconds(trace_s));
        if (args.value("out")) io.out << "  wrote " << *args.value("out") << "\n";
        if (args.value("lists")) io.out << "  wrote " << *args.value("lists") << "\n";
    }
    return 0;
}

const CommandRegistrar kOracle({"oracle", "the exact ray-per-pixel reference image and cell lists",
                                with_split_help(kHelp), 45, run_oracle});

} // namespace

} // namespace vo::cli
#endif
