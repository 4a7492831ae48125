// The geometry sweep (stability.h): scale, offset, slivers, needles, near-coplanar faces, tiny
// cells. Every mesh is acyclic by construction (subsets of rectilinear grids, separated
// components), so every exact case must pass.
#include "families/exact_ops.h"
#include "families/stiff.h"
#include "families/views.h"
#include "stability/sweep_util.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vo::stability {

namespace {

using families::StiffParams;
constexpr const char* kSweep = "geometry";

int image_size(const Options& opt) {
    return opt.quick ? 32 : opt.image;
}

// A perspective and an orthographic view from a generic direction (dyadic eye and target).
std::vector<NamedCaseView> generic_views(const Bounds3& box, int size) {
    return {
        {"perspective", "", dyadic_view(box, generic_direction(), size, Projection::perspective)},
        {"orthographic", "",
         dyadic_view(box, {-0.61, 0.33, 0.52}, size, Projection::orthographic)}};
}

// An orthographic view along `axis` with the pixel a power of two, rays on the lattice of
// pixel multiples (phase 0: through the vertices and along the edges of a grid of such
// coordinates).
NamedCaseView lattice(const Bounds3& box, int axis, double phase, int size) {
    double pixel = families::nearest_power_of_two(max_abs(box.extent()) / size);
    View v = families::lattice_view(box, axis, -1, pixel, phase, 1);
    return {phase == 0 ? "lattice-edges" : "lattice-mid", "axis " + std::to_string(axis), v};
}

void scale_group(const Options& opt, std::vector<OrderCase>& out) {
    Mesh base = carved_grid();
    const double diag = base.bounds().diagonal();
    std::vector<NamedCaseView> views = generic_views(base.bounds(), image_size(opt));
    std::vector<int> exps;
    for (int e = -8; e <= 8; e += opt.quick ? 4 : 1) exps.push_back(e);
    std::vector<ExactArtifacts> base_art;
    for (int pass = 0; pass < 2; ++pass) // the unit scale first: the base of the comparisons
        for (int e : exps)
            for (int pow2 = 0; pow2 < 2; ++pow2) {
                if ((pass == 0) != (e == 0) || (e == 0 && pow2 == 1)) continue;
                const double s10 = std::strtod(("1e" + std::to_string(e)).c_str(), nullptr);
                const double s = pow2 ? families::nearest_power_of_two(s10) : s10;
                MeshRig rig(transformed(base, s, {}));
                TransferFunction tf = case_tf(rig.mesh(), 3.0, diag * s);
                std::vector<NamedCaseView> vs = views;
                for (NamedCaseView& v : vs) {
                    v.view = transformed(v.view, s, {});
                    v.name = std::string(pow2 ? "pow2 " : "pow10 ") + v.name;
                    v.param = pow2 ? "2^" + std::to_string(std::ilogb(s)) : real_text(s);
                }
                std::vector<ExactArtifacts> art;
                std::size_t first = out.size();
                run_views(rig, tf, kSweep, "scale", vs, opt, out, &art);
                if (pass == 0) base_art = std::move(art);
                for (std::size_t k = 0; k < vs.size(); ++k)
                    compare_with_base(out[first + k], pass == 0 ? base_art[k] : art[k],
                                      base_art[k]);
            }
}

void offset_group(const Options& opt, std::vector<OrderCase>& out) {
    Mesh base = carved_grid();
    const double diag = base.bounds().diagonal();
    std::vector<NamedCaseView> views = generic_views(base.bounds(), image_size(opt));
    views.push_back(lattice(base.bounds(), 2, 0.0, image_size(opt)));
    const std::vector<double> offsets = opt.quick ? std::vector<double>{0, 1e2, 1e6}
                                                  : std::vector<double>{0, 1, 1e2, 1e4, 1e5, 1e6};
    std::vector<ExactArtifacts> base_art;
    for (double o : offsets) {
        const Vec3 off{o, -o, 0.5 * o}; // exact: integers added to small integers
        MeshRig rig(transformed(base, 1, off));
        TransferFunction tf = case_tf(rig.mesh(), 3.0, diag);
        std::vector<NamedCaseView> vs = views;
        for (NamedCaseView& v : vs) v.view = transformed(v.view, 1, off), v.param = real_text(o);
        std::vector<ExactArtifacts> art;
        std::size_t first = out.size();
        run_views(rig, tf, kSweep, "offset", vs, opt, out, &art);
        if (o == 0) base_art = art;
        for (std::size_t k = 0; k < vs.size(); ++k)
            compare_with_base(out[first + k], art[k], base_art[k]);
    }
}

// One stiff mesh with a generic perspective view, lattice views and, when `face_plane`, an eye
// exactly on a face plane.
void stiff_case(const StiffParams& p, const std::string& group, const std::string& param,
                int lattice_axis, const Options& opt, std::vector<OrderCase>& out) {
    MeshRig rig(families::make_stiff(p));
    const Bounds3 box = rig.mesh().bounds();
    const int size = image_size(opt);
    std::vector<NamedCaseView> vs = generic_views(box, size);
    vs.push_back(lattice(box, lattice_axis, 0.0, size));
    vs.push_back(lattice(box, lattice_axis, 0.5, size));
    families::NamedView f = families::eye_on_face_plane(rig.mesh(), 0, size, size);
    vs.push_back({f.name, "", f.view});
    for (NamedCaseView& v : vs) v.param = param + (v.param.empty() ? "" : ", " + v.param);
    run_views(rig, case_tf(rig.mesh()), kSweep, group, vs, opt, out);
}

void sliver_group(const Options& opt, std::vector<OrderCase>& out) {
    const std::vector<double> angles = opt.quick
                                           ? std::vector<double>{1, 1e-2, 1e-4}
                                           : std::vector<double>{10, 1, 0.1, 1e-2, 1e-3, 1e-4};
    for (double a : angles) {
        StiffParams p;
        p.shape = StiffParams::Shape::sliver, p.count = 3, p.angle = a, p.seed = 5;
        stiff_case(p, "sliver", real_text(a) + " deg", 2, opt, out);
    }
    const std::vector<double> thin = opt.quick ? std::vector<double>{1e-4, 1e-12}
                                               : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8, 1e-12};
    for (double t : thin) {
        StiffParams p;
        p.shape = StiffParams::Shape::grid, p.n = 3, p.thin = t, p.seed = 5;
        // Boxes 1 x t x t and t^3 (t rounded to a power of two): flat Kuhn tetrahedra with
        // dihedral angles about atan(t).
        const double deg = std::atan(families::nearest_power_of_two(t)) * 180 / 3.141592653589793;
        stiff_case(p, "needle", "thin " + real_text(t) + " (" + real_text(deg) + " deg)", 0, opt,
                   out);
    }
}

void coplanar_group(const Options& opt, std::vector<OrderCase>& out) {
    const std::vector<int> ulps =
        opt.quick ? std::vector<int>{0, 1, 16} : std::vector<int>{0, 1, 2, 4, 16, 64};
    for (int u : ulps) {
        StiffParams p;
        p.shape = StiffParams::Shape::coplanar, p.count = 2, p.ulps = u, p.seed = 5;
        stiff_case(p, "coplanar", std::to_string(u) + " ulp", 2, opt, out);
    }
}

void tiny_group(const Options& opt, std::vector<OrderCase>& out) {
    StiffParams p;
    p.shape = StiffParams::Shape::tiny, p.count = 4, p.seed = 5;
    MeshRig rig(families::make_stiff(p));
    std::vector<NamedCaseView> vs = generic_views(rig.mesh().bounds(), image_size(opt));
    vs.push_back({"tiny-view", "pixel " + real_text(p.pixel), families::stiff_tiny_view(p)});
    run_views(rig, case_tf(rig.mesh()), kSweep, "tiny", vs, opt, out);
}

} // namespace

std::vector<OrderCase> geometry_sweep(const Options& opt) {
    std::vector<OrderCase> out;
    scale_group(opt, out);
    offset_group(opt, out);
    sliver_group(opt, out);
    coplanar_group(opt, out);
    tiny_group(opt, out);
    return out;
}

} // namespace vo::stability
