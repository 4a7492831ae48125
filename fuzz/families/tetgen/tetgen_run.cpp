#include "families/tetgen/tetgen_run.h"

#include "core/check.h"
#include "core/error.h"
#include "predicates/predicates.h"

#include <algorithm>
#include <tetgen.h>

namespace vo::families {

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

TetgenOutput collect(const std::string& family, const TetgenInput& in, tetgenio& out,
                     uint64_t max_points) {
    if (out.numberofpoints == 0 || out.numberoftetrahedra == 0)
        throw UsageError("gen " + family + ": TetGen made no tetrahedra (is the surface closed?)");
    if (static_cast<uint64_t>(out.numberofpoints) > max_points)
        throw ResourceError("gen " + family + ": TetGen made " +
                            std::to_string(out.numberofpoints) + " points, more than the limit " +
                            std::to_string(max_points));
    TetgenOutput r;
    r.points.resize(static_cast<std::size_t>(out.numberofpoints));
    for (std::size_t i = 0; i < r.points.size(); ++i)
        r.points[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};
    VO_CHECK_MSG(r.points.size() >= in.points.size(), "TetGen dropped input points");
    for (std::size_t i = 0; i < in.points.size(); ++i)
        VO_CHECK_MSG(r.points[i] == in.points[i], "TetGen moved or reordered input points");
    VO_CHECK(out.numberofcorners == 4);
    ExactContext ctx;
    r.tets.resize(static_cast<std::size_t>(out.numberoftetrahedra));
    for (std::size_t t = 0; t < r.tets.size(); ++t) {
        std::array<int32_t, 4> v;
        for (int k = 0; k < 4; ++k) v[k] = out.tetrahedronlist[4 * t + k];
        Sign s = orient3d(r.points[v[0]], r.points[v[1]], r.points[v[2]], r.points[v[3]], ctx);
        if (s == Sign::negative) std::swap(v[2], v[3]);
        if (s == Sign::zero) ++r.zero_volume;
        r.tets[t] = v;
    }
    return r;
}

} // namespace

TetgenOutput run_tetgen(const std::string& family, const TetgenInput& in,
                        const std::string& switches, uint64_t max_points) {
    check_input(family, in);
    tetgenio tin, tout;
    tin.firstnumber = 0;
    fill_points(tin, in.points);
    fill_facets(tin, in.facets);
    fill_holes(tin, in.holes);
    std::string sw = switches + "Qz";
    try {
        tetrahedralize(sw.data(), &tin, &tout);
    } catch (int code) {
        if (code == 1) throw ResourceError("gen " + family + ": TetGen ran out of memory");
        throw UsageError("gen " + family + ": TetGen failed (" + failure_text(code) +
                         ") with switches '" + sw + "'; try another seed or resolution");
    }
    return collect(family, in, tout, max_points);
}

} // namespace vo::families
