// Throughput of the oracle on a structured grid of tetrahedra (six Kuhn tets per cube, interior
// vertices jittered): rays/s and segments/s. Not a test (no timing assertions in unit tests).
//   oracle_throughput [nx ny nz] [width height] [threads] [perspective|orthographic|axis] [jitter]
// "axis": orthographic along -z with pixel centres on the grid lines every 16th pixel (many
// rays in face planes and through edges: exact adjudications at scale).
#include "core/timer.h"
#include "mesh/topology.h"
#include "oracle/oracle.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>

using namespace vo;

namespace {

Mesh kuhn_grid(int nx, int ny, int nz, double jitter, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    Mesh m;
    m.source = "kuhn_grid";
    for (int z = 0; z <= nz; ++z)
        for (int y = 0; y <= ny; ++y)
            for (int x = 0; x <= nx; ++x) {
                Vec3 p{double(x), double(y), double(z)};
                if (x > 0 && x < nx && y > 0 && y < ny && z > 0 && z < nz)
                    p += Vec3{u(rng), u(rng), u(rng)};
                m.points.push_back(p);
                m.point_scalars.push_back(p.x + 2 * p.y + 3 * p.z);
            }
    auto id = [&](int x, int y, int z) {
        return static_cast<int32_t>(x + (nx + 1) * (y + (ny + 1) * z));
    };
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx; ++x) {
                int32_t c[8];
                for (int b = 0; b < 8; ++b)
                    c[b] = id(x + (b & 1), y + ((b >> 1) & 1), z + ((b >> 2) & 1));
                for (const auto& p : perms) {
                    int b1 = 1 << p[0], b2 = b1 | (1 << p[1]);
                    m.add_cell(CellType::tetra, {c[0], c[b1], c[b2], c[7]});
                }
            }
    return m;
}

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace

int main(int argc, char** argv) {
    auto arg = [&](int k, int def) { return argc > k ? std::atoi(argv[k]) : def; };
    int nx = arg(1, 32), ny = arg(2, 32), nz = arg(3, 33), w = arg(4, 512), h = arg(5, 512);
    unsigned threads = static_cast<unsigned>(arg(6, 2));
    std::string mode = argc > 7 ? argv[7] : "perspective";
    Projection proj = mode == "perspective" ? Projection::perspective : Projection::orthographic;
    double jitter = argc > 8 ? std::atof(argv[8]) : 0.2;
    Stopwatch sw;
    Mesh mesh = kuhn_grid(nx, ny, nz, jitter, 1);
    Topology topo(mesh);
    double topo_s = sw.lap();
    Oracle oracle(mesh, topo);
    double build_s = sw.lap();
    View view = framed_view(mesh.bounds(), normalize(Vec3{-0.6, -0.5, -0.62}), w, h, proj);
    if (mode == "axis") { // pixel spacing 1/16 world units, centres at x = (i + 1) / 16
        Vec3 c{0.5 * w / 16.0 - 1.0 / 32, 0.5 * h / 16.0 - 1.0 / 32, nz + 10.0};
        view.eye = c, view.target = c - Vec3{0, 0, 1}, view.up = {0, 1, 0};
        view.ortho_height = h / 16.0;
    }
    Camera cam(view);
    double cpu0 = cpu_seconds();
    PixelLists lists = oracle.trace(cam, threads);
    double trace_s = sw.lap(), trace_cpu = cpu_seconds() - cpu0;
    JsonWriter jw;
    jw.begin_object();
    jw.field("cells", static_cast<std::uint64_t>(mesh.num_cells()));
    jw.field("width", w).field("height", h).field("projection", to_string(proj));
    jw.field("topology_seconds", topo_s).field("oracle_build_seconds", build_s);
    jw.field("trace_seconds", trace_s).field("trace_cpu_seconds", trace_cpu);
    jw.field("rays_per_cpu_second", static_cast<double>(lists.stats.rays) / trace_cpu);
    jw.field("segments_per_cpu_second", static_cast<double>(lists.stats.segments) / trace_cpu);
    jw.field("memory_mb", static_cast<double>(lists.memory_bytes()) / (1 << 20));
    jw.key("stats");
    write_json(jw, lists.stats);
    jw.end_object();
    std::printf("%s\n", jw.str().c_str());
    return 0;
}
