#pragma once
// Internal: what the order sweeps share: meshes and views moved and scaled, views with dyadic
// eye and target (so that a translation by up to 2^20 is exact), and the loop that runs a list
// of views on one mesh.
#include "stability/order_case.h"

#include <functional>
#include <string>
#include <vector>

namespace vo::stability {

// p * scale + offset for every point (rounded per operation; exact for a power-of-two scale
// and an offset whose sums are exact). Scalars and cells are kept.
Mesh transformed(const Mesh& m, double scale, const Vec3& offset);
// eye and target as the points, ortho_height * scale; the angles are unchanged.
View transformed(const View& v, double scale, const Vec3& offset);

// x rounded to a multiple of 2^-k.
double dyadic(double x, int k);
// framed_view(box, dir, size, size, projection, fovy) with eye and target rounded to multiples
// of 2^-24 of the box's power-of-two size, so that a translation by an integer offset below
// 2^20 times that size is exact.
View dyadic_view(const Bounds3& box, Vec3 dir, int size, Projection p, double fovy_deg = 30);

struct NamedCaseView {
    std::string name, param;
    View view;
    bool expect_cyclic = false;
};

// Runs every view on the rig, appending one OrderCase each; `keep`, when given, receives the
// exact artifacts of each (in order).
void run_views(const MeshRig& rig, const TransferFunction& tf, const std::string& sweep,
               const std::string& group, const std::vector<NamedCaseView>& views,
               const Options& opt, std::vector<OrderCase>& out,
               std::vector<ExactArtifacts>* keep = nullptr);

// The mesh of the geometry and view sweeps: a 4^3 Kuhn grid with 30 % of its boxes carved out
// (nonconvex, disconnected in places, integer coordinates, so that integer offsets are exact).
Mesh carved_grid();

// A real number in three significant digits, for the parameter column.
std::string real_text(double v);

// A generic direction for framed views (no axis, no face plane of a grid).
inline Vec3 generic_direction() {
    return {0.42, -0.57, 0.71};
}

} // namespace vo::stability
