// The view sweep (stability.h): degenerate eye positions, distant eyes, axis-aligned
// orthographic views whose rays run through edges, fields of view from 1e-3 to 179 degrees, and
// cyclic views. The mesh is the carved grid of the geometry sweep (acyclic by construction) and
// a ring of interlocking sticks (cyclic from its truth views).
#include "families/cyclic.h"
#include "families/exact_ops.h"
#include "families/sticks.h"
#include "families/views.h"
#include "stability/sweep_util.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace vo::stability {

namespace {

constexpr const char* kSweep = "views";

NamedCaseView named(const families::NamedView& v, const std::string& param = "") {
    return {v.name, param, v.view};
}

// The eye exactly at a mesh vertex: the point nearest the box centre (an interior vertex shared
// by many cells), looking along a generic direction, and the lowest corner looking at the centre.
std::vector<NamedCaseView> eye_on_vertex(const Mesh& m, int size) {
    const Vec3 c = m.bounds().center();
    std::size_t inner = 0, corner = 0;
    for (std::size_t i = 0; i < m.num_points(); ++i) {
        if (length(m.points[i] - c) < length(m.points[inner] - c)) inner = i;
        const Vec3 &p = m.points[i], &q = m.points[corner];
        if (p.x + p.y + p.z < q.x + q.y + q.z) corner = i;
    }
    View a = framed_view(m.bounds(), generic_direction(), size, size, Projection::perspective, 90);
    a.eye = m.points[inner], a.target = m.points[inner] + generic_direction();
    View b = a;
    b.eye = m.points[corner], b.target = c, b.fovy_deg = 60;
    return {{"eye-on-vertex", "interior vertex " + std::to_string(inner), a},
            {"eye-on-vertex", "boundary vertex " + std::to_string(corner), b}};
}

// The eye 1e6 bounding-box diagonals from the centre: perspective with the field of view that
// frames the mesh, and orthographic.
std::vector<NamedCaseView> distant(const Bounds3& box, int size) {
    const double fov = 2 * std::asin(0.5 / 1e6) * 180 / std::numbers::pi;
    View p = dyadic_view(box, generic_direction(), size, Projection::perspective, fov);
    View o = framed_view(box, generic_direction(), size, size, Projection::orthographic);
    o.eye = box.center() - 1e6 * box.diagonal() * normalize(generic_direction());
    return {{"distant", "1e6 diagonals, fov " + real_text(fov), p},
            {"distant-ortho", "1e6 diagonals", o}};
}

std::vector<NamedCaseView> axis_views(const Bounds3& box, int size, bool quick) {
    const double pixel = families::nearest_power_of_two(max_abs(box.extent()) / size);
    std::vector<NamedCaseView> out;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
            if (quick && sign == 1 && axis != 2) continue;
            out.push_back({"lattice-edges",
                           "axis " + std::string(sign > 0 ? "+" : "-") + "xyz"[axis],
                           families::lattice_view(box, axis, sign, pixel, 0.0, 1)});
        }
    out.push_back({"lattice-mid", "axis -z", families::lattice_view(box, 2, -1, pixel, 0.5, 1)});
    out.push_back({"axis", "axis -y, pixel 1/3",
                   families::axis_view(box, 1, -1, max_abs(box.extent()) / size * (4.0 / 3), 1)});
    return out;
}

// Fields of view up to 90 degrees framing the mesh from outside; 90 to 179 degrees from a point
// inside the mesh's box (framed from outside, a 179-degree view puts every pixel ray more than 70
// degrees off axis, past the mesh).
std::vector<NamedCaseView> fov_views(const Bounds3& box, int size, bool quick) {
    const std::vector<double> framed = quick ? std::vector<double>{1e-3, 1, 90}
                                             : std::vector<double>{1e-3, 1e-2, 0.1, 1, 10, 30, 90};
    const std::vector<double> inside =
        quick ? std::vector<double>{179} : std::vector<double>{90, 150, 179};
    std::vector<NamedCaseView> out;
    for (double f : framed)
        out.push_back({"fov", real_text(f) + " deg",
                       dyadic_view(box, generic_direction(), size, Projection::perspective, f)});
    const Vec3 e = box.extent();
    Vec3 eye = box.lo + Vec3{0.37 * e.x, 0.41 * e.y, 0.53 * e.z};
    for (int a = 0; a < 3; ++a) eye[a] = dyadic(eye[a], 20);
    for (double f : inside) {
        View v = dyadic_view(box, generic_direction(), size, Projection::perspective, f);
        v.eye = eye, v.target = eye + generic_direction();
        out.push_back({"fov-inside", real_text(f) + " deg", v});
    }
    return out;
}

void carved_views(const Options& opt, std::vector<OrderCase>& out) {
    MeshRig rig(carved_grid());
    const Mesh& m = rig.mesh();
    const Bounds3 box = m.bounds();
    const int size = opt.quick ? 32 : opt.image;
    std::vector<NamedCaseView> vs;
    for (std::size_t start : {std::size_t{0}, m.num_cells() / 2})
        vs.push_back(named(families::eye_on_face_plane(m, start, size, size),
                           "from cell " + std::to_string(start)));
    vs.push_back(named(families::eye_on_edge(m, m.num_cells() / 3, size, size)));
    for (NamedCaseView& v : eye_on_vertex(m, size)) vs.push_back(v);
    vs.push_back(named(families::eye_in_cell(m, m.num_cells() / 2, size, size)));
    vs.push_back(named(
        families::ray_through_vertex(m, static_cast<int32_t>(m.num_points() / 2), 1, size, size)));
    const double pixel = families::nearest_power_of_two(max_abs(box.extent()) / size);
    vs.push_back(named(families::grazing_ortho_view(m, 0, pixel)));
    for (NamedCaseView& v : distant(box, size)) vs.push_back(v);
    for (NamedCaseView& v : axis_views(box, size, opt.quick)) vs.push_back(v);
    for (NamedCaseView& v : fov_views(box, size, opt.quick)) vs.push_back(v);
    run_views(rig, case_tf(m), kSweep, "carved", vs, opt, out);
}

// A ring of three (quick) or five interlocking hexahedral sticks: cyclic from the orthographic
// views along -z and +z, acyclic from the ring's centre (sticks_ring_truth).
void cyclic_views(const Options& opt, std::vector<OrderCase>& out) {
    families::SticksParams sp;
    sp.count = opt.quick ? 3 : 5, sp.seed = 2;
    families::CyclicParams cp;
    cp.sticks = sp;
    MeshRig rig(families::make_cyclic(cp));
    families::GroundTruth t = families::sticks_ring_truth(sp, rig.mesh().bounds(), true);
    std::vector<NamedCaseView> vs;
    for (const families::NamedView& v : t.cyclic_views)
        vs.push_back({v.name, "cyclic", v.view, true});
    for (const families::NamedView& v : t.acyclic_views) {
        NamedCaseView nv{v.name, "acyclic", v.view, false};
        nv.view.width = nv.view.height = opt.quick ? 32 : opt.image;
        vs.push_back(nv);
        if (opt.quick) break;
    }
    run_views(rig, case_tf(rig.mesh()), kSweep, "ring", vs, opt, out);
}

} // namespace

std::vector<OrderCase> view_sweep(const Options& opt) {
    std::vector<OrderCase> out;
    carved_views(opt, out);
    cyclic_views(opt, out);
    return out;
}

} // namespace vo::stability
