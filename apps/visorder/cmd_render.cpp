// visorder render MESH --view V --out IMG: the software cell-projection volume renderer.
#include "common.h"
#include "core/error.h"
#include "core/timer.h"
#include "format.h"
#include "image_out.h"
#include "mesh/topology.h"
#include "order_file.h"
#include "render/renderer.h"
#ifdef VISORDER_WITH_ORACLE
#include "oracle/exact_compositor.h"
#endif
#include "report.h"
#include "sort/sorter.h"
#include "tf_arg.h"
#include "view_arg.h"

#include <memory>
#include <optional>
#include <ostream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder render MESH --view V --out IMG [--tf TF] [--mode ea|xray|mip]
                      [--integrator I] [--sorter S | --order FILE] [--threads N] [--size WxH]
                      [--background R,G,B] [--scalar NAME] [--check] [--json]

Renders the mesh with the software cell-projection renderer: cells composited back to front in
the order of a sorter (default sxmpvo) or of an order file, each cell's projection scanned at
pixel centres with the exact coverage and top-left rule of the sorter's A-buffer, each ray
segment integrated exactly (SPEC §4). The X-ray and maximum-intensity modes need no order and
run no sort.

A mesh whose cells overlap has no right order. The sort's A-buffer notices some overlaps (pixel
lists that do not alternate entering and leaving faces) and says so with a pixel; --check runs
the exact test of every cell pair first (visorder info --check) and reports the overlapping
cells as a fault of the mesh.

options:
  --view V         a view JSON file, inline JSON, or auto[:X,Y,Z] (see visorder sort --help)
  --out IMG        .png (8-bit over the background), .npy (float32 premultiplied RGBA, for
                   comparisons) or .pfm
  --tf TF          a transfer function JSON file, inline JSON ({"points": [[s,r,g,b,tau],...]}),
                   or a preset: default, grey, helix (default: default)
  --mode M         ea (emission-absorption, default), xray (order-independent), mip
  --integrator I   exact (default), piecewise_constant, riemann:N
  --sorter S       the order's sorter (default sxmpvo); see visorder sort --help
  --order FILE     composite in this order instead (one file cell id per line, back to front)
  --threads N      threads (bands of rows) for sorting and rendering (default 1; 0: all)
  --background RGB the PNG background, components in [0, 1] (default 0,0,0)
  --check          the exact overlap test of the mesh (exit 1 when cells overlap)
  --no-resolve     composite every cell by cell projection: no exact compositing of cyclic
                   components and non-convex cells (a cyclic view then exits 1)
  --json           print a JSON report

A cyclic view (see visorder cycles) has no image-space correct order, but it has an exact image:
the cells of each strongly connected component of SXMPVO's relations appear along every pixel
ray as one contiguous run, so the sort orders the components back to front and the renderer
composites each cyclic one, at its place, per pixel from its cells' exact segments (the
oracle's); non-convex cells (warped quads) are composited that way too. The image is then
bit-identical to the oracle's (a notice says how many cells and segments).

exit status: 0 done (also a cyclic view resolved); 1 a cyclic view not resolved (--no-resolve,
or a sorter other than sxmpvo), or --check found overlapping cells (the image is still
written); 2 bad usage; 3 invalid input; 4 a resource limit.

examples:
  visorder render helix.vtk --view auto:0,1,0.3 --tf helix --out helix.png
  visorder render mesh.vtk --view view.json --order my_order.txt --out mine.npy
  visorder render mesh.vtk --view auto --mode xray --out xray.png
)HELP";

float parse_component(const std::string& s) {
    return static_cast<float>(parse_real(s, "render: --background", 0, 1));
}

int run_render(const std::vector<std::string>& argv, Io& io) {
    Args args("render", argv,
              {{"view", true},
               {"out", true},
               {"tf", true},
               {"mode", true},
               {"integrator", true},
               {"sorter", true},
               {"order", true},
               {"threads", true},
               {"size", true},
               {"background", true},
               {"scalar", true},
               {"check", false},
               {"no-resolve", false},
               {"json", false},
               kTetrahedralizeOption,
               kCellIdsOption});
    const std::string& path = args.positional(0, "MESH (the mesh to render)");
    args.expect_positionals(1);
    if (!args.value("view")) throw UsageError("render: missing --view V");
    if (!args.value("out")) throw UsageError("render: missing --out IMG");
    args.exclusive("sorter", "order");
    const std::string out = *args.value("out");
    check_image_path(out, "render");
    RenderOptions opt;
    opt.mode = parse_render_mode(args.value("mode").value_or("ea"));
    opt.threads = threads_option(args);
    opt.integrator = Integrator::parse(args.value("integrator").value_or("exact"), "--integrator");
    if (!needs_order(opt.mode) && (args.value("sorter") || args.value("order")))
        throw UsageError("render: --mode " + std::string(to_string(opt.mode)) +
                         " needs no order: drop --sorter/--order");
    std::string sorter_name =
        needs_order(opt.mode) && !args.value("order") ? checked_sorter_name(args) : "";
    float bg[3] = {0, 0, 0};
    if (auto b = args.value("background")) {
        Vec3 c = parse_vec3(*b, "render: --background");
        bg[0] = parse_component(std::to_string(c.x)), bg[1] = parse_component(std::to_string(c.y)),
        bg[2] = parse_component(std::to_string(c.z));
    }
    ViewArg view_arg(*args.value("view"), "render");
    double read_s = 0;
    Mesh mesh = load_mesh(args, path, io, read_s);
    if (mesh.point_scalars.empty())
        io.err << "visorder: " << path << ": no scalar field: rendering a constant field\n";
    TransferFunction tf = resolve_tf(args.value("tf").value_or("default"), mesh, "render");
    View view = view_arg.resolve(mesh.bounds(), size_option(args));
    Camera cam(view, view_arg.label());
    Stopwatch clock;
    Topology topo(mesh, nullptr, opt.threads);
    double topo_s = clock.lap();
    std::optional<OverlapReport> overlaps;
    if (args.flag("check")) overlaps = check_overlaps(topo, opt.threads);
    std::vector<int32_t> order;
    std::vector<OrderUnit> units; // cyclic components, composited exactly (SortResult::units)
    const bool resolve = !args.flag("no-resolve");
    int64_t order_skipped_ids = 0;
    bool cyclic = false;
    SortStats sort_stats;
    if (args.value("order")) {
        OrderRead read = read_order_file(*args.value("order"), mesh);
        if (read.skipped_ids > 0)
            io.err << "visorder: " << skipped_ids_notice(read, *args.value("order")) << "\n";
        order = std::move(read.order), order_skipped_ids = read.skipped_ids;
    } else if (needs_order(opt.mode)) {
        SortOptions so;
        so.threads = opt.threads;
        so.resolve = resolve;
        SortResult r = make_sorter(sorter_name, topo, opt.threads)->sort(cam, so);
        order = std::move(r.order), cyclic = r.cyclic(), sort_stats = r.stats;
        units = std::move(r.units);
    }
    double sort_s = clock.lap();
    RenderStats st;
#ifdef VISORDER_WITH_ORACLE
    // Cyclic components and non-convex cells composited exactly per pixel (issue 14).
    std::unique_ptr<Oracle> oracle;
    std::unique_ptr<OracleCompositor> exact;
    if (resolve && (!units.empty() || topo.report().nonconvex_cells > 0)) {
        oracle = std::make_unique<Oracle>(mesh, topo);
        exact = std::make_unique<OracleCompositor>(*oracle);
        opt.exact = exact.get(), opt.units = &units;
    }
#endif
    Image img = Renderer(topo).render(cam, tf, needs_order(opt.mode) ? &order : nullptr, opt, &st);
    double render_s = clock.lap();
    write_image(img, out, bg);
    if (args.flag("json")) {
        JsonWriter w;
        w.begin_object().field("mesh", path).field("out", out).field("mode", to_string(opt.mode));
        w.field("integrator", opt.integrator.name())
            .field("order", args.value("order").value_or(sorter_name));
        w.key("view");
        write_view(w, view);
        w.field("fragments", st.fragments)
            .field("eye_segments", st.eye_segments)
            .field("unpaired", st.unpaired);
        w.field("cyclic", cyclic).field("exact_fallbacks", st.exact.total());
        w.field("pix_anomalies", sort_stats.pix.anomalies);
        w.key("exact").begin_object().field("components", static_cast<int64_t>(units.size()));
        w.field("cells", st.exact_cells).field("segments", st.exact_segments);
        w.field("pixels", st.exact_pixels).end_object();
        w.field("order_skipped_ids", order_skipped_ids);
        if (overlaps) {
            w.key("overlaps");
            write_overlaps_json(w, mesh, *overlaps);
        }
        w.key("times_s")
            .begin_object()
            .field("read", read_s)
            .field("topology", topo_s)
            .field("sort", sort_s);
        w.field("render", render_s).end_object();
        w.field("render_cpu_s", st.cpu_seconds);
        w.field("fragments_per_s",
                render_s > 0 ? static_cast<double>(st.fragments) / render_s : 0.0);
        w.end_object();
        emit_json(io, w);
    } else {
        io.out << "render " << path << ": " << view.width << "x" << view.height << " "
               << to_string(view.projection) << ", " << to_string(opt.mode) << ", integrator "
               << opt.integrator.name() << "\n";
        io.out << row("order",
                      args.value("order")
                          ? *args.value("order")
                          : (needs_order(opt.mode) ? sorter_name : std::string("none needed")));
        io.out << row("read, topology", format_seconds(read_s) + ", " + format_seconds(topo_s));
        if (needs_order(opt.mode))
            io.out << row("sort", format_seconds(sort_s) + (cyclic ? " (CYCLIC view)" : ""));
        io.out << row("render",
                      format_seconds(render_s) + ", " + group(st.fragments) + " fragments (" +
                          format_real(render_s > 0
                                          ? static_cast<double>(st.fragments) / render_s / 1e6
                                          : 0.0) +
                          " M/s)");
        io.out << row("exact fallbacks", group(static_cast<int64_t>(st.exact.total())));
        if (overlaps) io.out << overlaps_text(mesh, *overlaps);
        io.out << "  wrote " << out << "\n";
    }
    if (sort_stats.pix.anomalies > 0)
        io.err << "visorder: render: " << group(sort_stats.pix.anomalies)
               << " A-buffer pixel lists do not alternate entering and leaving faces, the first "
                  "at pixel ("
               << sort_stats.pix.anomaly_i << ", " << sort_stats.pix.anomaly_j
               << "): the mesh's cells may overlap (visorder info --check tests it exactly)\n";
    if (overlaps && !overlaps->ok()) {
        io.err << "visorder: render: the mesh's cells overlap: no order is right for it\n";
        return 1;
    }
    if (st.exact_cells > 0) {
        int64_t in_units = 0;
        for (const OrderUnit& u : units) in_units += u.end - u.begin;
        io.err << "visorder: render: " << group(st.exact_cells)
               << " cells composited exactly per pixel (" << group(in_units) << " in "
               << group(static_cast<int64_t>(units.size()))
               << (units.size() == 1 ? " cyclic component, " : " cyclic components, ")
               << group(st.exact_cells - in_units)
               << " other non-convex): " << group(st.exact_segments)
               << " exact segments (--no-resolve: cell projection only)\n";
    }
    if (cyclic && units.empty()) {
        io.err << "visorder: render: the view is cyclic: no order is image-space correct; see "
                  "visorder cycles"
               << (resolve ? " (only --sorter sxmpvo resolves cycles)" : "") << "\n";
        return 1;
    }
    return 0;
}

const CommandRegistrar kRender({"render", "the software cell-projection volume renderer",
                                with_split_help(kHelp), 40, run_render});

} // namespace

} // namespace vo::cli
