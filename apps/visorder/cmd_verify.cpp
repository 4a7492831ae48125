// visorder verify MESH --view V [--sorter S | --order FILE]: an order checked against the oracle.
#ifdef VISORDER_WITH_ORACLE
#include "common.h"
#include "core/error.h"
#include "core/timer.h"
#include "format.h"
#include "image_out.h"
#include "junit.h"
#include "mesh/topology.h"
#include "oracle/verification.h"
#include "order_file.h"
#include "report.h"
#include "sort/sorter.h"
#include "tf_arg.h"
#include "view_arg.h"

#include <filesystem>
#include <future>
#include <memory>
#include <ostream>
#include <sstream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder verify MESH --view V [--sorter S | --order FILE] [--tf TF] [--threads N]
                      [--size WxH] [--images DIR] [--no-images] [--no-resolve]
                      [--check | --no-check] [--junit FILE] [--json]

Checks a visibility order for one view against the exact ray-per-pixel oracle: the order
violations (pixels where a cell met nearer along the pixel's ray is composited before a farther
one; the first few listed by pixel and cells), the image error of the software renderer in that
order against the oracle's reference image (max abs, RMSE, pixels over 1e-5), the cycles the
sorter found, and the time of each stage. The order is a sorter's (default sxmpvo) or a user's
order file (one file cell id per line, back to front): verify your own renderer's sort with
--order.

An image-space correct order of convex cells gives an image bit-identical to the oracle's
(README, "Guarantees").

options:
  --sorter S | --order FILE   the order to check (default: --sorter sxmpvo)
  --tf TF          transfer function file, inline JSON or preset (default: default)
  --images DIR     write DIR/render.png, DIR/oracle.png, DIR/diff.png (differences in white over
                   the dimmed image, as the paper's Fig. 8c) and DIR/render.npy, DIR/oracle.npy
  --no-images      check the order only (no rendering)
  --no-resolve     no exact compositing of cyclic components and non-convex cells
  --check          the exact test of every cell pair for overlaps (visorder info --check),
                   whatever the mesh's size; by default it runs on meshes of at most 200,000
                   cells (about 1-6 s per million cells), as the oracle's rays see only the
                   overlaps some pixel ray passes through
  --no-check       never run that test
  --junit FILE     a JUnit XML report (one test case)
  --threads N      threads for the topology, sorting, tracing and rendering (default 1; 0:
                   all); with two or more the oracle's tables are built while the order is
                   sorted (times: oracle_build is then the build's own time, not added to the
                   wall time)

PASS needs all of: no order violation, no overlapping cells (the oracle's rays inside two cells
at once, or the exact test of the mesh when it runs: an invalid mesh, for which no order is
right), the image within 1e-5 of the oracle's in every channel (--no-images skips that part), and
an acyclic view or one resolved: otherwise FAIL names each.

Cyclic views are resolved by default: SXMPVO orders the strongly connected components of its
relations back to front, and the renderer composites each cyclic one exactly per pixel (also
every non-convex cell), so the image is the oracle's; violations are checked between components
(the cells of one share their place). An order file gives a component as one line of several
ids. --no-resolve checks the plain order, cell by cell (a cyclic view then fails).

exit status: 0 PASS; 1 FAIL (violations, overlapping cells, the image off, a cyclic view); 2 bad
usage; 3 invalid input (also a malformed order file); 4 a resource limit.

examples:
  visorder verify helix.vtk --view auto:0,1,0.3 --sorter centroid --images out/
  visorder verify mesh.vtk --view view.json --order my_renderer_order.txt --junit verify.xml
)HELP";

struct VerifyRun {
    std::string mesh_path, order_label;
    View view;
    SortStats sort;
    double read_s = 0, topo_s = 0, sort_s = 0, build_s = 0;
    bool cyclic = false;
    bool cyclic_unresolved = false; // cyclic, and not composited exactly by components
    std::vector<Cycle> cycles;
    std::vector<OrderUnit> units;  // the order's cyclic components (a unit file line, or resolved)
    int64_t order_skipped_ids = 0; // ids of skipped lower-dimensional cells in --order, ignored
};

std::string violation_text(const Mesh& mesh, const OrderCheck& c) {
    std::ostringstream s;
    for (const OrderViolation& v : c.first)
        s << "    pixel (" << v.i << ", " << v.j << "): cell "
          << mesh.file_id(static_cast<std::size_t>(v.near_cell)) << " is nearer than cell "
          << mesh.file_id(static_cast<std::size_t>(v.far_cell)) << " but composited before it\n";
    return s.str();
}

// The oracle's evidence of overlapping cells, in the file's cell ids.
std::string overlap_text(const Mesh& mesh, const OracleStats& st) {
    if (st.overlapping_pairs == 0) return "none";
    std::string s = group(static_cast<int64_t>(st.overlapping_pairs)) +
                    " overlapping segment pairs: the mesh's cells overlap (no order is right)";
    for (std::size_t k = 0; k < st.first_overlaps.size() && k < 3; ++k) {
        const OverlapEvidence& e = st.first_overlaps[k];
        s += "\n    pixel (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
             "): its ray runs inside both cell " +
             std::to_string(mesh.file_id(static_cast<std::size_t>(e.a))) + " and cell " +
             std::to_string(mesh.file_id(static_cast<std::size_t>(e.b)));
    }
    if (st.overlapping_pairs > 3) s += "\n    ... (visorder info MESH --check: the exact test)";
    return s;
}

std::string verdict(const VerifyResult& r, bool cyclic) {
    std::vector<std::string> f = r.failures(cyclic);
    if (f.empty()) return "PASS";
    std::string s = "FAIL:";
    for (std::size_t k = 0; k < f.size(); ++k) s += (k ? ", " : " ") + f[k];
    return s;
}

void write_images(const VerifyResult& r, const std::string& dir) {
    std::filesystem::create_directories(dir);
    float bg[3] = {0, 0, 0};
    write_image(r.rendered, dir + "/render.png", bg);
    write_image(r.reference, dir + "/oracle.png", bg);
    write_npy(r.rendered, dir + "/render.npy");
    write_npy(r.reference, dir + "/oracle.npy");
    write_png_rgb8(difference_rgb8(r.rendered, r.reference, r.reference), r.rendered.width,
                   r.rendered.height, dir + "/diff.png");
}

void report_json(Io& io, const VerifyRun& run, const Topology& topo, const VerifyResult& r) {
    JsonWriter w;
    w.begin_object()
        .field("mesh", run.mesh_path)
        .field("order", run.order_label)
        .field("ok", r.passed(run.cyclic_unresolved))
        .field("order_skipped_ids", run.order_skipped_ids);
    w.key("failed").begin_array();
    for (const std::string& f : r.failures(run.cyclic_unresolved)) w.value(f);
    w.end_array();
    w.key("overlaps").begin_object().field("segment_pairs", r.oracle.overlapping_pairs);
    w.key("examples").begin_array();
    for (const OverlapEvidence& e : r.oracle.first_overlaps) {
        w.begin_object().key("cells").begin_array();
        w.value(topo.mesh().file_id(static_cast<std::size_t>(e.a)));
        w.value(topo.mesh().file_id(static_cast<std::size_t>(e.b)));
        w.end_array().key("pixel").begin_array().value(e.i).value(e.j).end_array().end_object();
    }
    w.end_array().key("mesh_check");
    if (r.mesh_check)
        write_overlaps_json(w, topo.mesh(), *r.mesh_check);
    else
        w.null();
    w.end_object();
    w.key("view");
    write_view(w, run.view);
    w.key("violations");
    write_json(w, r.order);
    if (r.images) {
        w.key("image_error")
            .begin_object()
            .field("max_abs", r.image.max_abs)
            .field("rmse", r.image.rmse);
        w.field("pixels_over_1e-5", r.image.over_1e5)
            .field("pixels_differing", r.image.differing)
            .end_object();
    }
    w.field("cyclic", run.cyclic)
        .field("resolved_components", static_cast<int64_t>(run.units.size()));
    w.field("exact_cells", r.render.exact_cells);
    w.key("cycles").begin_array();
    for (const Cycle& c : run.cycles) {
        w.begin_object().field("verified", c.verified).field("component_size", c.component_size);
        w.key("cells").begin_array();
        for (int32_t cell : c.cells) w.value(topo.mesh().file_id(static_cast<std::size_t>(cell)));
        w.end_array().end_object();
    }
    w.end_array();
    w.key("oracle");
    write_json(w, r.oracle);
    w.key("times_s")
        .begin_object()
        .field("read", run.read_s)
        .field("topology", run.topo_s)
        .field("mesh_check", r.times.mesh_check)
        .field("sort", run.sort_s);
    w.field("oracle_build", run.build_s)
        .field("trace", r.times.trace)
        .field("check", r.times.check);
    w.field("render", r.times.render).field("reference_image", r.times.reference).end_object();
    w.end_object();
    emit_json(io, w);
}

void report_text(Io& io, const VerifyRun& run, const Topology& topo, const VerifyResult& r) {
    const View& v = run.view;
    io.out << "verify " << run.mesh_path << ": " << run.order_label << ", " << v.width << "x"
           << v.height << " " << to_string(v.projection) << "\n";
    io.out << row("pixels covered", group(r.order.covered_pixels) + " of " + group(r.order.pixels));
    io.out << row("order violations", group(r.order.violating_pixels) + " pixels (" +
                                          group(r.order.violating_pairs) + " segment pairs)");
    io.out << violation_text(topo.mesh(), r.order);
    if (r.images) {
        io.out << row("image error", "max " + format_real(r.image.max_abs) + ", RMSE " +
                                         format_real(r.image.rmse) + ", " +
                                         group(r.image.over_1e5) + " pixels over 1e-5");
        io.out << row("bit-identical pixels",
                      group(r.order.pixels - r.image.differing) + " of " + group(r.order.pixels));
    }
    io.out << row("overlaps on rays", overlap_text(topo.mesh(), r.oracle));
    if (r.mesh_check)
        io.out << overlaps_text(topo.mesh(), *r.mesh_check, "mesh check");
    else
        io.out << row("mesh check", "not run (--check: the exact test of every cell pair)");
    std::string cyc = "none";
    if (run.cyclic) cyc = std::to_string(run.cycles.size()) + " reported (see visorder cycles)";
    if (!run.units.empty())
        cyc += (run.cyclic ? "; " : "") +
               plural(static_cast<int64_t>(run.units.size()), "component", "components") +
               " composited exactly per pixel (" + group(r.render.exact_cells) +
               " cells composited exactly in all, non-convex ones included)";
    io.out << row("cycles", cyc);
    const std::string check_time =
        r.mesh_check ? "mesh check " + format_seconds(r.times.mesh_check) + ", " : "";
    io.out << row("times", check_time + "sort " + format_seconds(run.sort_s) + ", oracle " +
                               format_seconds(run.build_s + r.times.trace) + ", check " +
                               format_seconds(r.times.check) + ", render " +
                               format_seconds(r.times.render) + ", reference " +
                               format_seconds(r.times.reference));
    io.out << row("exact adjudications",
                  group(static_cast<int64_t>(r.oracle.exact.total())) + " (oracle)");
    io.out << "  " << verdict(r, run.cyclic_unresolved) << "\n";
}

int run_verify(const std::vector<std::string>& argv, Io& io) {
    Args args("verify", argv,
              {{"view", true},
               {"sorter", true},
               {"order", true},
               {"tf", true},
               {"threads", true},
               {"size", true},
               {"images", true},
               {"no-images", false},
               {"no-resolve", false},
               {"check", false},
               {"no-check", false},
               {"junit", true},
               {"scalar", true},
               {"json", false},
               kTetrahedralizeOption,
               kCellIdsOption});
    VerifyRun run;
    run.mesh_path = args.positional(0, "MESH");
    args.expect_positionals(1);
    if (!args.value("view")) throw UsageError("verify: missing --view V");
    args.exclusive("sorter", "order");
    if (args.value("order") && parent_cell_ids(args))
        throw UsageError("verify: --order names tetrahedra by their own ids: --cell-ids parent "
                         "cannot say which tetrahedron of a file cell a line means");
    args.exclusive("images", "no-images");
    args.exclusive("check", "no-check");
    std::string sorter_name = args.value("order") ? "" : checked_sorter_name(args);
    run.order_label =
        args.value("order") ? "order " + *args.value("order") : "sorter " + sorter_name;
    unsigned threads = threads_option(args);
    ViewArg view_arg(*args.value("view"), "verify");
    Mesh mesh = load_mesh(args, run.mesh_path, io, run.read_s);
    TransferFunction tf = resolve_tf(args.value("tf").value_or("default"), mesh, "verify");
    run.view = view_arg.resolve(mesh.bounds(), size_option(args));
    Camera cam(run.view, view_arg.label());
    Stopwatch clock;
    Topology topo(mesh, nullptr, threads);
    run.topo_s = clock.lap();
    // The oracle's tables need the mesh and the topology only: on two threads or more they are
    // built while the order is read or sorted (oracle_build then reports the build's own time).
    std::future<std::unique_ptr<Oracle>> oracle_build;
    if (threads > 1)
        oracle_build =
            std::async(std::launch::async, [&] { return std::make_unique<Oracle>(mesh, topo); });
    std::vector<int32_t> order;
    const bool resolve = !args.flag("no-resolve");
    if (args.value("order")) {
        OrderRead read = read_order_file(*args.value("order"), mesh);
        if (read.skipped_ids > 0)
            io.err << "visorder: " << skipped_ids_notice(read, *args.value("order")) << "\n";
        order = std::move(read.order), run.order_skipped_ids = read.skipped_ids;
        run.units = std::move(read.units);
    } else {
        SortOptions so;
        so.threads = threads;
        so.resolve = resolve;
        SortResult sr = make_sorter(sorter_name, topo, threads)->sort(cam, so);
        order = std::move(sr.order), run.cyclic = sr.cyclic(), run.cycles = std::move(sr.cycles);
        run.units = std::move(sr.units);
    }
    // A cyclic view whose components are resolved (composited exactly as units) is exact.
    run.cyclic_unresolved = run.cyclic && (run.units.empty() || !resolve);
    run.sort_s = clock.lap();
    std::unique_ptr<Oracle> oracle_ptr =
        oracle_build.valid() ? oracle_build.get() : std::make_unique<Oracle>(mesh, topo);
    const Oracle& oracle = *oracle_ptr;
    Renderer renderer(topo);
    run.build_s = clock.lap();
    if (threads > 1) run.build_s = oracle.build_seconds();
    VerifyOptions vo_opt;
    vo_opt.threads = threads, vo_opt.images = !args.flag("no-images"),
    vo_opt.keep_images = args.value("images").has_value();
    vo_opt.resolve = resolve, vo_opt.units = resolve ? &run.units : nullptr;
    using MeshCheck = VerifyOptions::MeshCheck;
    vo_opt.mesh_check = args.flag("check")      ? MeshCheck::always
                        : args.flag("no-check") ? MeshCheck::never
                                                : MeshCheck::small_meshes;
    VerifyResult r = verify_order(oracle, renderer, cam, order, tf, vo_opt);
    if (args.value("images")) write_images(r, *args.value("images"));
    if (args.flag("json"))
        report_json(io, run, topo, r);
    else
        report_text(io, run, topo, r);
    bool ok = r.passed(run.cyclic_unresolved);
    if (auto junit = args.value("junit")) {
        JunitCase c{"verify " + run.order_label + " " + view_arg.label(),
                    "visorder.verify",
                    clock.seconds(),
                    !ok,
                    "",
                    "",
                    false};
        if (!ok) {
            c.message = verdict(r, run.cyclic_unresolved) + " (" + group(r.order.violating_pixels) +
                        " violating pixels)";
            c.details = violation_text(mesh, r.order);
        }
        write_junit(*junit, "visorder verify", {c});
    }
    return ok ? 0 : 1;
}

const CommandRegistrar kVerify({"verify",
                                "check an order against the exact oracle: violations, image error",
                                with_split_help(kHelp), 50, run_verify});

} // namespace

} // namespace vo::cli
#endif
