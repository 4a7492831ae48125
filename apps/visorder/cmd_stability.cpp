// visorder stability [--json] [--quick] [--out-dir DIR]: the numerical-stability sweeps.
#ifdef VISORDER_WITH_STABILITY
#include "common.h"
#include "core/error.h"
#include "core/timer.h"
#include "stability/report.h"
#include "stability/stability.h"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder stability [--json] [--quick] [--out-dir DIR] [--sweep LIST] [--size N]
                         [--threads N] [--no-isolate]

Numerical stability on stiff and extreme cases (docs/stability.md). Each case runs the SXMPVO
sorter and the software renderer twice: with the exact predicates (the product) and with
float-only arithmetic (the same code with the exact fallback disabled), both checked against
the exact oracle: order violations, image error against the oracle's image, how often the
predicates' float filters failed (decided exactly, or by the float sign in float-only mode), the
verdict and the time. Sweeps:
  geometry     scale 1e-8 .. 1e8 (powers of ten and of two), offsets up to 1e6, slivers and
               needles down to 1e-4 degrees, near-coplanar faces 0 .. 64 ulps apart, tiny cells
  views        eye on a face plane, an edge, a vertex, inside a cell, 1e6 diameters away;
               orthographic along the grid axes (rays through edges); fov 1e-3 .. 179 degrees;
               cyclic views (must be reported as verified cycles)
  integration  the segment integrator and the naive textbook formulas against a 50-digit
               reference: optical depth 1e-12 .. 1e4, scalars equal or one ulp apart, jumps,
               zero-length segments
Float-only variants run in a child process, so that a crash is reported as an error.

options:
  --quick          fewer parameters and 32x32 images (the test suite's size, a few seconds)
  --sweep LIST     comma-separated subset of geometry,views,integration (default: all)
  --size N         image side in pixels (default 48; --quick: 32)
  --out-dir DIR    also write DIR/report.txt, DIR/stability.json and one CSV per sweep
  --json           the report as JSON on standard output
  --threads N      oracle threads (default 1)
  --no-isolate     run float-only variants in this process (a crash ends the command)

exit status: 0 every required property holds (exact: no violation, images bit-identical,
cycles verified, offsets and power-of-two scales change nothing; integrator within 1e-9);
1 otherwise; 2 bad usage.

examples:
  visorder stability --quick
  visorder stability --out-dir out/stability --json > stability.json
)HELP";

struct SweepChoice {
    bool geometry = true, views = true, integration = true;
};

SweepChoice parse_sweeps(const std::string& list) {
    SweepChoice c{false, false, false};
    std::stringstream s(list);
    std::string name;
    while (std::getline(s, name, ',')) {
        if (name == "geometry")
            c.geometry = true;
        else if (name == "views")
            c.views = true;
        else if (name == "integration")
            c.integration = true;
        else
            throw UsageError("stability: --sweep: unknown sweep '" + name +
                             "' (known: geometry, views, integration)");
    }
    return c;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
    if (!f) throw ResourceError("stability: cannot write " + path.string());
}

void write_out_dir(const std::string& dir, const stability::Report& r,
                   const std::vector<stability::Check>& c) {
    std::filesystem::create_directories(dir);
    const std::filesystem::path d(dir);
    write_file(d / "report.txt", stability::format_text(r, c));
    JsonWriter w;
    stability::write_json(w, r, c);
    write_file(d / "stability.json", w.str() + "\n");
    if (!r.geometry.empty()) write_file(d / "geometry.csv", stability::format_csv(r.geometry));
    if (!r.views.empty()) write_file(d / "views.csv", stability::format_csv(r.views));
    if (!r.integration.empty())
        write_file(d / "integration.csv", stability::format_csv(r.integration));
}

stability::Report run_sweeps(const stability::Options& opt, const SweepChoice& which, Io& io) {
    stability::Report r;
    r.options = opt;
    Stopwatch clock;
    auto note = [&](const char* what) {
        if (io.err_is_terminal) io.err << "stability: " << what << " ...\n";
    };
    if (which.geometry) note("geometry"), r.geometry = stability::geometry_sweep(opt);
    if (which.views) note("views"), r.views = stability::view_sweep(opt);
    if (which.integration) note("integration"), r.integration = stability::integration_sweep(opt);
    r.seconds = clock.seconds();
    return r;
}

int run_stability(const std::vector<std::string>& argv, Io& io) {
    Args args("stability", argv,
              {{"json", false},
               {"quick", false},
               {"out-dir", true},
               {"sweep", true},
               {"size", true},
               {"threads", true},
               {"no-isolate", false}});
    args.expect_positionals(0);
    stability::Options opt;
    opt.quick = args.flag("quick");
    opt.threads = threads_option(args);
    opt.isolate = !args.flag("no-isolate");
    opt.image = static_cast<int>(args.integer("size", 48, 8, 512));
    SweepChoice which = args.value("sweep") ? parse_sweeps(*args.value("sweep")) : SweepChoice{};
    stability::Report r = run_sweeps(opt, which, io);
    std::vector<stability::Check> checks = stability::checks(r);
    if (auto dir = args.value("out-dir")) write_out_dir(*dir, r, checks);
    if (args.flag("json")) {
        JsonWriter w;
        stability::write_json(w, r, checks);
        emit_json(io, w);
    } else {
        io.out << stability::format_text(r, checks);
    }
    return stability::all_required_ok(checks) ? 0 : 1;
}

const CommandRegistrar kStability(
    {"stability", "numerical stability sweeps: exact vs float-only on stiff and extreme cases",
     kHelp, 70, run_stability});

} // namespace

} // namespace vo::cli
#endif
