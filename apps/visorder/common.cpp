#include "common.h"

#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "mesh/io/mesh_io.h"
#include "sort/sorter.h"

#include <ostream>

namespace vo::cli {

Mesh load_mesh(const std::string& path, const std::string& scalar, Io& io, double& seconds) {
    Stopwatch clock;
    ReadOptions opt;
    opt.scalar = scalar;
    Mesh m = read_mesh(path, opt);
    seconds = clock.seconds();
    for (const std::string& n : m.notices) io.err << "visorder: " << path << ": " << n << "\n";
    return m;
}

std::optional<std::pair<int, int>> size_option(const Args& args) {
    auto s = args.value("size");
    if (!s) return std::nullopt;
    auto size = parse_size(*s, args.command() + ": --size");
    auto pixels = static_cast<uint64_t>(size.first) * static_cast<uint64_t>(size.second);
    if (pixels > default_limits().max_pixels)
        throw ResourceError(args.command() + ": --size " + *s + ": " + std::to_string(pixels) +
                            " pixels exceed the limit of " +
                            std::to_string(default_limits().max_pixels));
    return size;
}

unsigned threads_option(const Args& args) {
    auto n = static_cast<unsigned>(args.integer("threads", 1, 0, 1024));
    return n == 0 ? hardware_threads() : n;
}

std::string checked_sorter_name(const Args& args) {
    std::string name = args.value("sorter").value_or("sxmpvo");
    std::string known;
    for (const std::string& n : sorter_names()) {
        if (n == name) return name;
        known += (known.empty() ? "" : ", ") + n;
    }
    throw UsageError(args.command() + ": --sorter: unknown sorter '" + name + "' (known: " + known +
                     ")");
}

void emit_json(Io& io, const JsonWriter& w) {
    io.out << w.str() << "\n";
}

void write_vec3_json(JsonWriter& w, const Vec3& v) {
    w.begin_array().value(v.x).value(v.y).value(v.z).end_array();
}

} // namespace vo::cli
