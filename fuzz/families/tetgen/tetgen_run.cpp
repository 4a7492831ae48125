#include "families/tetgen/tetgen_run.h"

#include "core/check.h"
#include "core/error.h"
#include "predicates/predicates.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

namespace vo::families {

#if defined(__SANITIZE_ADDRESS__)
#define VO_TETGEN_IN_PROCESS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VO_TETGEN_IN_PROCESS 1
#endif
#endif
#ifdef VO_TETGEN_IN_PROCESS
const bool kIsolateTetgen = false;
#else
const bool kIsolateTetgen = true;
#endif

namespace {

void fill_points(tetgenio& io, const std::vector<Vec3>& pts) {
    io.numberofpoints = static_cast<int>(pts.size());
    io.pointlist = new REAL[3 * pts.size()];
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < 3; ++k) io.pointlist[3 * i + k] = pts[i][k];
}

void fill_facets(tetgenio& io, const std::vector<std::vector<int32_t>>& facets) {
    io.numberoffacets = static_cast<int>(facets.size());
    io.facetlist = new tetgenio::facet[facets.size()];
    for (std::size_t f = 0; f < facets.size(); ++f) {
        tetgenio::facet& fc = io.facetlist[f];
        tetgenio::init(&fc);
        fc.numberofpolygons = 1;
        fc.polygonlist = new tetgenio::polygon[1];
        tetgenio::init(&fc.polygonlist[0]);
        fc.polygonlist[0].numberofvertices = static_cast<int>(facets[f].size());
        fc.polygonlist[0].vertexlist = new int[facets[f].size()];
        for (std::size_t k = 0; k < facets[f].size(); ++k)
            fc.polygonlist[0].vertexlist[k] = facets[f][k];
    }
}

void fill_holes(tetgenio& io, const std::vector<Vec3>& holes) {
    if (holes.empty()) return;
    io.numberofholes = static_cast<int>(holes.size());
    io.holelist = new REAL[3 * holes.size()];
    for (std::size_t i = 0; i < holes.size(); ++i)
        for (int k = 0; k < 3; ++k) io.holelist[3 * i + k] = holes[i][k];
}

// TetGen's input: zero-based points, one polygon per facet, hole points.
void fill_input(tetgenio& io, const TetgenInput& in) {
    io.firstnumber = 0;
    fill_points(io, in.points);
    fill_facets(io, in.facets);
    fill_holes(io, in.holes);
}

std::string failure_text(int code) {
    switch (code) {
    case 2:
        return "internal error";
    case 3:
        return "the input surface intersects itself";
    case 4:
        return "a very small input feature size was detected";
    case 5:
        return "two very close input facets were detected";
    case 10:
        return "an input error was detected";
    default:
        return "error code " + std::to_string(code);
    }
}

[[noreturn]] void bad_input(const std::string& family, const std::string& what) {
    throw UsageError("gen " + family + ": TetGen input: " + what);
}

// Four points not in one plane (exact), or false.
bool spans_space(const std::vector<Vec3>& p) {
    ExactContext ctx;
    std::size_t b = 1;
    while (b < p.size() && p[b] == p[0]) ++b;
    for (std::size_t c = b + 1; c < p.size(); ++c)
        for (std::size_t d = c + 1; d < p.size(); ++d)
            if (orient3d(p[0], p[b], p[c], p[d], ctx) != Sign::zero) return true;
    return false;
}

// TetGen 1.5 asserts or crashes (instead of throwing) on degenerate input: too few points, a
// flat bounding box, all points in a plane, bad facet indices. Refuse those first. It also
// crashes on self-intersecting surfaces, which callers must not pass.
void check_input(const std::string& family, const TetgenInput& in) {
    if (in.points.size() < 4) bad_input(family, "fewer than 4 points");
    Bounds3 box;
    for (const Vec3& q : in.points) {
        if (!is_finite(q)) bad_input(family, "a non-finite point");
        box.extend(q);
    }
    Vec3 e = box.extent();
    if (!(e.x > 0 && e.y > 0 && e.z > 0)) bad_input(family, "a flat bounding box");
    std::vector<Vec3> sorted = in.points;
    std::sort(sorted.begin(), sorted.end(), [](const Vec3& a, const Vec3& b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    });
    for (std::size_t i = 1; i < sorted.size(); ++i)
        if (sorted[i] == sorted[i - 1]) bad_input(family, "duplicate points");
    if (in.facets.empty() && !spans_space(in.points)) bad_input(family, "all points in a plane");
    for (const auto& f : in.facets) {
        if (f.size() < 3) bad_input(family, "a facet with fewer than 3 vertices");
        for (int32_t id : f)
            if (id < 0 || static_cast<std::size_t>(id) >= in.points.size())
                bad_input(family, "a facet refers to point " + std::to_string(id));
    }
}

// TetGen's raw output, as the child process sends it through the pipe.
struct RawOutput {
    std::vector<double> points; // 3 per point
    std::vector<int32_t> tets;  // 4 per tetrahedron
    int32_t corners = 4;
};

TetgenOutput collect(const std::string& family, const TetgenInput& in, const RawOutput& out,
                     uint64_t max_points) {
    const std::size_t np = out.points.size() / 3, nt = out.tets.size() / 4;
    if (np == 0 || nt == 0)
        throw UsageError("gen " + family + ": TetGen made no tetrahedra (is the surface closed?)");
    if (static_cast<uint64_t>(np) > max_points)
        throw ResourceError("gen " + family + ": TetGen made " + std::to_string(np) +
                            " points, more than the limit " + std::to_string(max_points));
    TetgenOutput r;
    r.points.resize(np);
    for (std::size_t i = 0; i < np; ++i)
        r.points[i] = {out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2]};
    VO_CHECK_MSG(r.points.size() >= in.points.size(), "TetGen dropped input points");
    for (std::size_t i = 0; i < in.points.size(); ++i)
        VO_CHECK_MSG(r.points[i] == in.points[i], "TetGen moved or reordered input points");
    VO_CHECK(out.corners == 4);
    ExactContext ctx;
    r.tets.resize(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        std::array<int32_t, 4> v;
        for (int k = 0; k < 4; ++k) {
            v[k] = out.tets[4 * t + k];
            VO_CHECK_MSG(v[k] >= 0 && static_cast<std::size_t>(v[k]) < np,
                         "TetGen returned a point id out of range");
        }
        Sign s = orient3d(r.points[v[0]], r.points[v[1]], r.points[v[2]], r.points[v[3]], ctx);
        if (s == Sign::negative) std::swap(v[2], v[3]);
        if (s == Sign::zero) ++r.zero_volume;
        r.tets[t] = v;
    }
    return r;
}

// Writes all of `n` bytes (the child's side of the pipe); false when the parent went away.
bool write_all(int fd, const void* data, std::size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        ssize_t k = ::write(fd, p, n);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return false;
        p += k, n -= static_cast<std::size_t>(k);
    }
    return true;
}

// The child: runs TetGen and sends status, points and tetrahedra; never returns.
[[noreturn]] void tetgen_child(int fd, const TetgenInput& in, std::string sw) {
    tetgenio tin, tout;
    fill_input(tin, in);
    int32_t status = 0;
    try {
        tetrahedralize(sw.data(), &tin, &tout);
    } catch (int code) {
        status = code == 0 ? -1 : code;
    }
    const int64_t head[4] = {status, tout.numberofpoints, tout.numberoftetrahedra,
                             tout.numberofcorners};
    bool ok = write_all(fd, head, sizeof head);
    if (ok && status == 0 && tout.numberofpoints > 0)
        ok = write_all(fd, tout.pointlist, sizeof(double) * 3 * tout.numberofpoints);
    if (ok && status == 0 && tout.numberoftetrahedra > 0)
        ok = write_all(fd, tout.tetrahedronlist,
                       sizeof(int) * tout.numberofcorners * tout.numberoftetrahedra);
    ::_exit(ok ? 0 : 1);
}

// Reads everything the child wrote until it closes the pipe.
std::vector<char> read_all(int fd) {
    std::vector<char> buf;
    char chunk[1 << 16];
    for (;;) {
        ssize_t k = ::read(fd, chunk, sizeof chunk);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) break;
        buf.insert(buf.end(), chunk, chunk + k);
    }
    return buf;
}

// What the child wrote to its standard error (TetGen's assertion message): up to 4 KiB.
std::string read_back(std::FILE* f) {
    if (!f) return "";
    std::string s(4096, '\0');
    std::rewind(f);
    s.resize(std::fread(s.data(), 1, s.size(), f));
    return s;
}

std::string signal_text(int sig, const std::string& child_stderr) {
    const std::string assertion = tetgen_assertion_text(child_stderr);
    std::string name =
        sig == SIGABRT ? " (an assertion failed" + (assertion.empty() ? "" : ": " + assertion) + ")"
        : sig == SIGSEGV ? " (a segmentation fault)"
                         : "";
    return "crashed with signal " + std::to_string(sig) + name;
}

[[noreturn]] void tetgen_failed(const std::string& family, const std::string& sw, int64_t code) {
    if (code == 1) throw ResourceError("gen " + family + ": TetGen ran out of memory");
    throw UsageError("gen " + family + ": TetGen failed (" + failure_text(static_cast<int>(code)) +
                     ") with switches '" + sw + "'; try another seed or resolution");
}

// Parses the child's bytes; throws for a crash, a TetGen failure or a short message.
RawOutput parse_child(const std::string& family, const std::string& sw,
                      const std::vector<char>& buf, int wstatus, const std::string& child_stderr) {
    const std::string where = "gen " + family + ": TetGen ";
    const std::string hint = " with switches '" + sw + "'; try another seed or resolution";
    if (WIFSIGNALED(wstatus))
        throw UsageError(where + signal_text(WTERMSIG(wstatus), child_stderr) + hint);
    int64_t head[4];
    if (buf.size() < sizeof head) throw UsageError(where + "process ended without output" + hint);
    std::memcpy(head, buf.data(), sizeof head);
    if (head[0] != 0) tetgen_failed(family, sw, head[0]);
    RawOutput r;
    const std::size_t np = static_cast<std::size_t>(std::max<int64_t>(head[1], 0));
    const std::size_t nt = static_cast<std::size_t>(std::max<int64_t>(head[2], 0));
    r.corners = static_cast<int32_t>(head[3]);
    const std::size_t nc = r.corners == 4 ? 4 : 0;
    if (buf.size() != sizeof head + np * 3 * sizeof(double) + nt * nc * sizeof(int))
        throw UsageError(where + "process sent a truncated result" + hint);
    r.points.resize(3 * np), r.tets.resize(nc * nt);
    std::vector<int> ids(nc * nt);
    if (!r.points.empty()) // memcpy needs non-null pointers even for zero bytes
        std::memcpy(r.points.data(), buf.data() + sizeof head, r.points.size() * sizeof(double));
    if (!ids.empty())
        std::memcpy(ids.data(), buf.data() + sizeof head + r.points.size() * sizeof(double),
                    ids.size() * sizeof(int));
    for (std::size_t i = 0; i < ids.size(); ++i) r.tets[i] = ids[i];
    return r;
}

// TetGen in this process (sanitizer builds: their allocator is not fork-safe in a threaded
// process, a forked child can wait forever on a lock another thread held).
RawOutput run_in_process(const std::string& family, const TetgenInput& in, std::string sw) {
    tetgenio tin, tout;
    fill_input(tin, in);
    try {
        tetrahedralize(sw.data(), &tin, &tout);
    } catch (int code) {
        tetgen_failed(family, sw, code == 0 ? -1 : code);
    }
    RawOutput r;
    r.corners = tout.numberofcorners;
    const std::size_t np = static_cast<std::size_t>(std::max(tout.numberofpoints, 0));
    const std::size_t nt = static_cast<std::size_t>(std::max(tout.numberoftetrahedra, 0));
    if (np > 0) r.points.assign(tout.pointlist, tout.pointlist + 3 * np);
    if (nt > 0 && r.corners == 4)
        r.tets.assign(tout.tetrahedronlist, tout.tetrahedronlist + 4 * nt);
    return r;
}

// TetGen 1.5 aborts (assert) or crashes on some inputs it accepts (tetgen.cxx:20991,
// suppressbdrysteinerpoint, found by the fuzz campaign): it runs in a child process, so that
// such a crash becomes a UsageError instead of killing the caller. The child's standard error
// goes to a temporary file, so that an assertion's message is folded into that one line instead
// of interrupting the caller's output.
RawOutput run_isolated(const std::string& family, const TetgenInput& in, const std::string& sw) {
    int fds[2];
    if (::pipe(fds) != 0)
        throw ResourceError("gen " + family + ": cannot create a pipe for TetGen");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> err(std::tmpfile(), &std::fclose);
    pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]), ::close(fds[1]);
        throw ResourceError("gen " + family + ": cannot start a process for TetGen");
    }
    if (pid == 0) {
        ::close(fds[0]);
        if (err) ::dup2(::fileno(err.get()), STDERR_FILENO);
        tetgen_child(fds[1], in, sw);
    }
    ::close(fds[1]);
    std::vector<char> buf = read_all(fds[0]);
    ::close(fds[0]);
    int wstatus = 0;
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    return parse_child(family, sw, buf, wstatus, read_back(err.get()));
}

} // namespace

std::string tetgen_assertion_text(const std::string& child_stderr) {
    std::string line = child_stderr.substr(0, child_stderr.find('\n'));
    const std::size_t file = line.find("tetgen.cxx:");
    const std::size_t what = line.find("Assertion ");
    if (file == std::string::npos || what == std::string::npos || what < file) return "";
    const std::size_t colon = line.find(':', file + 11); // after the line number
    return line.substr(file, colon - file) + ": " + line.substr(what);
}

TetgenOutput run_tetgen(const std::string& family, const TetgenInput& in,
                        const std::string& switches, uint64_t max_points) {
    check_input(family, in);
    const std::string sw = switches + "Qz";
    return collect(family, in,
                   kIsolateTetgen ? run_isolated(family, in, sw) : run_in_process(family, in, sw),
                   max_points);
}

} // namespace vo::families
