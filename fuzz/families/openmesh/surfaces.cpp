#include "families/openmesh/surfaces.h"

#include "core/check.h"
#include "families/detmath.h"
#include "families/rng.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace vo::families {

namespace {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Approximate signed volume (six times) of a closed triangulated surface.
double volume6(const Surface& s) {
    double v = 0;
    for (const auto& t : s.tris) v += dot(s.points[t[0]], cross(s.points[t[1]], s.points[t[2]]));
    return v;
}

// Orients the surface outward, then rebuilds it through OpenMesh, which checks that it is a
// closed, consistently oriented manifold, and returns OpenMesh's arrays.
Surface through_openmesh(Surface s) {
    if (volume6(s) < 0)
        for (auto& t : s.tris) std::swap(t[1], t[2]);
    OMesh om;
    std::vector<OMesh::VertexHandle> vh;
    for (const Vec3& p : s.points) vh.push_back(om.add_vertex(OMesh::Point(p.x, p.y, p.z)));
    for (const auto& t : s.tris) {
        OMesh::FaceHandle f = om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
        VO_CHECK_MSG(f.is_valid(), "surface: non-manifold or inconsistently oriented triangle");
    }
    for (OMesh::HalfedgeHandle h : om.halfedges())
        VO_CHECK_MSG(!om.is_boundary(h), "surface: not closed");
    Surface out;
    for (OMesh::VertexHandle v : om.vertices()) {
        const OMesh::Point& p = om.point(v);
        out.points.push_back({p[0], p[1], p[2]});
    }
    for (OMesh::FaceHandle f : om.faces()) {
        std::array<int32_t, 3> t;
        int k = 0;
        for (OMesh::VertexHandle v : om.fv_range(f)) t[k++] = static_cast<int32_t>(v.idx());
        out.tris.push_back(t);
    }
    return out;
}

// Triangles of a grid of quads (rows x cols vertices, id(i, j)), cols periodic; rows periodic
// when `wrap_rows`.
template <typename Id>
void grid_tris(Surface& s, int rows, int cols, bool wrap_rows, Id id) {
    for (int i = 0; i + (wrap_rows ? 0 : 1) < rows; ++i)
        for (int j = 0; j < cols; ++j) {
            int32_t a = id(i, j), b = id(i, (j + 1) % cols), c = id((i + 1) % rows, (j + 1) % cols),
                    d = id((i + 1) % rows, j);
            s.tris.push_back({a, b, c}), s.tris.push_back({a, c, d});
        }
}

Surface torus(int res, Rng& rng) {
    const double major = rng.uniform(1.6, 2.4), minor = rng.uniform(0.5, 0.9);
    const double wave = rng.uniform(0, 0.25), phase = rng.uniform(0, 2 * kPi);
    const int lobes = static_cast<int>(rng.range(2, 5));
    const int nu = 2 * res, nv = res;
    Surface s;
    for (int i = 0; i < nu; ++i) {
        double su, cu;
        det_sincos(2 * kPi * i / nu, su, cu);
        double r = minor * (1 + wave * det_sin(lobes * 2 * kPi * i / nu + phase));
        for (int j = 0; j < nv; ++j) {
            double sv, cv;
            det_sincos(2 * kPi * j / nv, sv, cv);
            s.points.push_back({(major + r * cv) * cu, (major + r * cv) * su, r * sv});
        }
    }
    grid_tris(s, nu, nv, true, [&](int i, int j) { return static_cast<int32_t>(i * nv + j); });
    return s;
}

// Sections in meridian half-planes at distinct angles: they never meet.
Surface tube(int res, Rng& rng) {
    const double arc = rng.uniform(200, 300) * kPi / 180, bend = rng.uniform(1.5, 2.5);
    const double radius = rng.uniform(0.35, 0.6), rise = rng.uniform(-1, 1);
    const int ns = 2 * res + 1, nv = res;
    Surface s;
    for (int i = 0; i < ns; ++i) {
        double t = double(i) / (ns - 1), sa, ca;
        det_sincos(arc * t, sa, ca);
        double r = radius * (0.8 + 0.2 * det_sin(3 * kPi * t));
        for (int j = 0; j < nv; ++j) {
            double sv, cv;
            det_sincos(2 * kPi * j / nv, sv, cv);
            double rho = bend + r * cv;
            s.points.push_back({rho * ca, rho * sa, rise * t + r * sv});
        }
    }
    grid_tris(s, ns, nv, false, [&](int i, int j) { return static_cast<int32_t>(i * nv + j); });
    for (int end = 0; end < 2; ++end) { // flat caps: fans to the section centres
        double t = end, sa, ca;
        det_sincos(arc * t, sa, ca);
        int32_t c = static_cast<int32_t>(s.points.size());
        s.points.push_back({bend * ca, bend * sa, rise * t});
        int row = end == 0 ? 0 : ns - 1;
        for (int j = 0; j < nv; ++j) {
            int32_t a = row * nv + j, b = row * nv + (j + 1) % nv;
            if (end == 0)
                s.tris.push_back({c, b, a});
            else
                s.tris.push_back({c, a, b});
        }
    }
    return s;
}

// A radial function over the unit sphere: 0.35 + narrow lobes (d . c_k)^8.
struct Radial {
    std::vector<Vec3> centres;
    std::vector<double> heights;
    double base = 0.35;
    double operator()(const Vec3& d) const {
        double r = base;
        for (std::size_t k = 0; k < centres.size(); ++k) {
            double c = std::max(0.0, dot(d, centres[k]));
            double c2 = c * c, c4 = c2 * c2;
            r += heights[k] * c4 * c4;
        }
        return r;
    }
};

Radial random_radial(Rng& rng) {
    Radial f;
    int lobes = static_cast<int>(rng.range(4, 7));
    for (int k = 0; k < lobes; ++k) {
        double z = rng.uniform(-1, 1), sp, cp;
        det_sincos(rng.uniform(0, 2 * kPi), sp, cp);
        double rho = std::sqrt(std::max(0.0, 1 - z * z));
        f.centres.push_back({rho * cp, rho * sp, z});
        f.heights.push_back(rng.uniform(0.6, 1.2));
    }
    return f;
}

// Unit directions of a latitude-longitude grid: south pole, rings, north pole.
std::vector<Vec3> sphere_dirs(int nlat, int nlon) {
    std::vector<Vec3> d{{0, 0, -1}};
    for (int i = 1; i < nlat; ++i) {
        double sp, cp;
        det_sincos(kPi * (double(i) / nlat - 0.5), sp, cp);
        for (int j = 0; j < nlon; ++j) {
            double st, ct;
            det_sincos(2 * kPi * j / nlon, st, ct);
            d.push_back({cp * ct, cp * st, sp});
        }
    }
    d.push_back({0, 0, 1});
    return d;
}

// The radial graph r(d) d over the grid of sphere_dirs.
template <typename R>
Surface radial_surface(const std::vector<Vec3>& dirs, int nlat, int nlon, R r) {
    Surface s;
    for (const Vec3& d : dirs) s.points.push_back(r(d) * d);
    const int32_t north = static_cast<int32_t>(dirs.size() - 1);
    auto ring = [&](int i, int j) { return static_cast<int32_t>(1 + (i - 1) * nlon + j % nlon); };
    for (int j = 0; j < nlon; ++j) {
        s.tris.push_back({0, ring(1, j + 1), ring(1, j)});
        s.tris.push_back({north, ring(nlat - 1, j), ring(nlat - 1, j + 1)});
    }
    grid_tris(s, nlat - 1, nlon, false, [&](int i, int j) { return ring(i + 1, j); });
    return s;
}

} // namespace

SurfaceSet make_surfaces(SurfaceShape shape, int resolution, uint64_t seed) {
    VO_CHECK(resolution >= 3);
    Rng rng(seed, 60);
    SurfaceSet set;
    const int nlat = resolution, nlon = 2 * resolution;
    const std::vector<Vec3> dirs = sphere_dirs(nlat, nlon);
    switch (shape) {
    case SurfaceShape::torus:
        set.surfaces.push_back(through_openmesh(torus(resolution, rng)));
        break;
    case SurfaceShape::tube:
        set.surfaces.push_back(through_openmesh(tube(resolution, rng)));
        break;
    case SurfaceShape::blob:
        set.surfaces.push_back(
            through_openmesh(radial_surface(dirs, nlat, nlon, random_radial(rng))));
        break;
    case SurfaceShape::shells: {
        Radial outer = random_radial(rng);
        double wave = rng.uniform(0, 0.1), phase = rng.uniform(0, 2 * kPi);
        auto inner = [&](const Vec3& d) {
            return 0.55 * outer(d) * (1 + wave * det_sin(3 * d.x + 2 * d.y + phase));
        };
        auto core = [&](const Vec3& d) { return 0.5 * inner(d) * (1 + wave * det_sin(4 * d.z)); };
        set.surfaces.push_back(through_openmesh(radial_surface(dirs, nlat, nlon, outer)));
        set.surfaces.push_back(through_openmesh(radial_surface(dirs, nlat, nlon, inner)));
        set.surfaces.push_back(through_openmesh(radial_surface(dirs, nlat, nlon, core)));
        const Vec3 north{0, 0, 1}; // a vertex direction: the cavity spans (core, inner) there
        set.holes.push_back(0.5 * (core(north) + inner(north)) * north);
        break;
    }
    }
    return set;
}

} // namespace vo::families
