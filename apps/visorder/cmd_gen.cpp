// visorder gen FAMILY: the fuzzer's deterministic mesh families (fuzz/families) to a VTK file.
#include "common.h"
#include "core/error.h"
#include "core/timer.h"
#include "families/registry.h"
#include "format.h"
#include "mesh/io/mesh_io.h"

#include <map>
#include <ostream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder gen FAMILY [--seed N] [--PARAM VALUE ...] --out MESH.vtk [--json]
       visorder gen --list [--json]
       visorder gen FAMILY --help

Generates a mesh of one of the families used by the tests, the benchmarks and the fuzzer, and
writes it as VTK legacy BINARY (readable by ParaView and by every visorder command). The same
family, seed and parameters give bit-identical files on every platform. Parameters not given
take their defaults; `visorder gen FAMILY --help` lists them with their ranges.

options:
  --seed N        the seed (an integer in [0, 2^64); default 0)
  --PARAM VALUE   a parameter of the family (see `visorder gen FAMILY --help`)
  --out MESH.vtk  the file to write (written to a temporary file, then renamed)
  --list          list the families
  --json          print a JSON summary instead of one line of text

examples:
  visorder gen --list
  visorder gen sticks --help
  visorder gen sticks --seed 3 --count 5 --out sticks.vtk
  visorder gen slabs --nx 50 --ny 50 --nz 100 --gaps 5 --out slabs.vtk
)HELP";

int list_families(Io& io, bool json) {
    if (!json) {
        io.out << families::families_overview();
        return 0;
    }
    JsonWriter w;
    w.begin_object().key("families").begin_array();
    for (const families::FamilyInfo& f : families::registry()) {
        w.begin_object().field("name", f.name).field("summary", f.summary);
        w.key("parameters").begin_array();
        for (const families::ParamSpec& p : f.params) {
            w.begin_object().field("name", p.name).field("default", p.default_text);
            w.field("range", p.range_text()).field("doc", p.doc).end_object();
        }
        w.end_array().end_object();
    }
    w.end_array().end_object();
    emit_json(io, w);
    return 0;
}

const families::FamilyInfo& family_or_throw(const std::string& name) {
    if (const families::FamilyInfo* f = families::find_family(name)) return *f;
    std::string list;
    for (const std::string& n : families::family_names()) list += (list.empty() ? "" : ", ") + n;
    throw UsageError("gen: unknown family '" + name + "' (families: " + list + ")");
}

std::map<std::string, std::string> family_params(const Args& args) {
    std::map<std::string, std::string> params;
    for (const auto& [name, value] : args.extra())
        if (!params.emplace(name, value).second)
            throw UsageError("gen: parameter --" + name + " given twice");
    return params;
}

std::string title(const std::string& family, uint64_t seed,
                  const std::map<std::string, std::string>& params) {
    std::string t = "visorder gen " + family + " --seed " + std::to_string(seed);
    for (const auto& [name, value] : params) t += " --" + name + " " + value;
    return t.size() > 200 ? t.substr(0, 200) : t;
}

struct GenRun {
    std::string family, out;
    uint64_t seed = 0;
    std::map<std::string, std::string> params;
    std::size_t cells = 0, points = 0;
    double generate_s = 0, write_s = 0;
};

void report(Io& io, const GenRun& r, bool json) {
    if (!json) {
        io.out << "wrote " << r.out << ": " << group(static_cast<int64_t>(r.cells)) << " cells, "
               << group(static_cast<int64_t>(r.points)) << " points (" << r.family << ", seed "
               << r.seed << ") in " << format_seconds(r.generate_s + r.write_s) << " (generate "
               << format_seconds(r.generate_s) << ", write " << format_seconds(r.write_s) << ")\n";
        return;
    }
    JsonWriter w;
    w.begin_object().field("family", r.family).field("seed", r.seed).key("params").begin_object();
    for (const auto& [name, value] : r.params) w.field(name, value);
    w.end_object().field("out", r.out).field("cells", static_cast<uint64_t>(r.cells));
    w.field("points", static_cast<uint64_t>(r.points));
    w.key("times_s").begin_object().field("generate", r.generate_s).field("write", r.write_s);
    w.end_object().end_object();
    emit_json(io, w);
}

int run_gen(const std::vector<std::string>& argv, Io& io) {
    Args args("gen", argv,
              {{"seed", true}, {"out", true}, {"json", false}, {"list", false}, {"help", false}},
              true);
    bool json = args.flag("json");
    if (args.flag("list")) return list_families(io, json);
    if (args.positionals().empty() && args.flag("help")) {
        io.out << kHelp << "\n" << families::families_overview();
        return 0;
    }
    GenRun r;
    r.family = family_or_throw(args.positional(0, "FAMILY (see visorder gen --list)")).name;
    args.expect_positionals(1);
    io.hint = "visorder gen " + r.family + " --help";
    if (args.flag("help")) {
        io.out << families::family_help(*families::find_family(r.family));
        return 0;
    }
    if (auto s = args.value("seed")) r.seed = parse_unsigned(*s, "gen: --seed");
    r.params = family_params(args);
    r.out = args.value("out").value_or("");
    if (r.out.empty()) throw UsageError("gen: missing --out MESH.vtk");
    Stopwatch clock;
    Mesh mesh = families::generate(r.family, r.params, r.seed);
    r.generate_s = clock.lap();
    VtkWriteOptions opt;
    opt.title = title(r.family, r.seed, r.params);
    write_vtk(mesh, r.out, opt);
    r.write_s = clock.lap();
    r.cells = mesh.num_cells(), r.points = mesh.num_points();
    report(io, r, json);
    return 0;
}

const CommandRegistrar kGen({"gen", "generate a mesh of a test family (sticks, slabs, ...)", kHelp,
                             20, run_gen});

} // namespace

} // namespace vo::cli
