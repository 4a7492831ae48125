#include "families/cyclic.h"

#include "core/error.h"
#include "families/views.h"

#include <cmath>

#ifdef VISORDER_HAVE_TETGEN
#include "families/cyclic_embedded.h"
#endif

namespace vo::families {

namespace {

constexpr const char* kName = "cyclic";
using Variant = CyclicParams::Variant;

std::vector<std::string> variants() {
#ifdef VISORDER_HAVE_TETGEN
    return {"ring", "embedded"};
#else
    return {"ring"};
#endif
}

std::vector<ParamSpec> cyclic_specs() {
    using T = ParamType;
    return {
        {"variant", T::choice, "ring",
         "ring (the sticks alone) or embedded (inside a box filled by TetGen; TetGen builds only)",
         0, 0, false, variants()},
        {"count", T::integer, "3", "sticks around the ring", 3, 12, false, {}},
        {"cell",
         T::choice,
         "tet",
         "cell type of the sticks (embedded: tet only)",
         0,
         0,
         false,
         {"tet", "hex"}},
        {"thickness", T::real, "0.25", "vertical size of a stick", 0.05, 0.5, false, {}},
        {"width", T::real, "0.5", "horizontal size of a stick", 0.125, 0.5, false, {}},
        {"margin",
         T::real,
         "1.5",
         "embedded: clearance of the box around the ring",
         0.5,
         8,
         false,
         {}},
    };
}

ParamValues to_values(const CyclicParams& p) {
    ParamValues v;
    v.set_choice("variant", p.variant == Variant::ring ? "ring" : "embedded");
    v.set_integer("count", p.sticks.count);
    v.set_choice("cell", p.sticks.hex ? "hex" : "tet");
    v.set_real("thickness", p.sticks.thickness), v.set_real("width", p.sticks.width);
    v.set_real("margin", p.margin);
    return v;
}

CyclicParams from_values(const ParamValues& v, uint64_t seed) {
    CyclicParams p;
    p.variant = v.choice("variant") == "ring" ? Variant::ring : Variant::embedded;
    p.sticks.count = static_cast<int>(v.integer("count"));
    p.sticks.hex = v.choice("cell") == "hex";
    p.sticks.thickness = v.real("thickness"), p.sticks.width = v.real("width");
    p.sticks.seed = seed;
    p.margin = v.real("margin");
    return p;
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_cyclic(from_values(v, seed), limits);
}

GroundTruth cyclic_truth(const ParamValues& v, uint64_t seed, const Mesh& mesh) {
    CyclicParams p = from_values(v, seed);
    return sticks_ring_truth(p.sticks, mesh.bounds(), p.variant == Variant::ring);
}

} // namespace

double sticks_crossing_radius(const SticksParams& p) {
    // Hexahedron: a strip of half width w/2 about each stick's axis, which both run over the
    // corner and 1 beyond it. Tetrahedron: the footprint is the triangle from the start edge to
    // the end point, 6 long; the corner lies on its axis 1 from that end (and 5 from it for the
    // next stick), so the distance to its sides is sin(alpha) with tan(alpha) = (w/2) / 6.
    double half = 0.5 * p.width;
    double r = p.hex ? half : half / std::sqrt(36.0 + half * half);
    return 0.9 * r;
}

GroundTruth sticks_ring_truth(const SticksParams& p, const Bounds3& box, bool ring_alone) {
    GroundTruth t;
    t.kind = Acyclicity::cyclic;
    t.reason = "each stick passes above the next one around the ring near a corner; seen along "
               "+-z every stick occludes the next, a cycle of " +
               std::to_string(p.count) + " cells";
    double pixel = sticks_crossing_radius(p); // every point is within pixel / sqrt 2 of a centre
    for (int sign : {-1, 1}) {
        try {
            View v = axis_view(box, 2, sign, pixel);
            t.cyclic_views.push_back(
                {sign < 0 ? "ring-from-above" : "ring-from-below",
                 "orthographic along " + std::string(sign < 0 ? "-z" : "+z") +
                     " with pixel spacing " + format_number(pixel) +
                     " (the crossing radius): some pixel ray meets both sticks at every "
                     "crossing, so no order is image-space correct",
                 v});
        } catch (const UsageError&) {
            // too fine for one image: no view listed
        }
    }
    if (ring_alone && p.thickness <= 0.5 && p.width <= 0.5) {
        const Vec3 dirs[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
        for (const Vec3& d : dirs) {
            View v;
            v.width = v.height = 64;
            v.eye = {0, 0, 0}, v.target = d, v.up = {0, 0, 1};
            v.fovy_deg = 100;
            t.acyclic_views.push_back(
                {"ring-centre",
                 "perspective from the ring's centre in the plane z = 0: near each corner the "
                 "upper stick lies above that plane and the lower one below it, so no ray from "
                 "the eye meets two sticks",
                 v});
        }
    }
    return t;
}

GroundTruth sticks_family_truth(const ParamValues& v, uint64_t seed, const Mesh& mesh) {
    SticksParams p;
    p.count = static_cast<int>(v.integer("count"));
    p.hex = v.choice("cell") == "hex";
    p.thickness = v.real("thickness"), p.width = v.real("width");
    p.seed = seed;
    return sticks_ring_truth(p, mesh.bounds(), true);
}

Mesh make_cyclic(const CyclicParams& p, const Limits& limits) {
    check_params(kName, cyclic_specs(), to_values(p));
    if (p.variant == Variant::ring) {
        Mesh m = make_sticks(p.sticks, limits);
        m.source = "gen " + std::string(kName) + " --seed " + std::to_string(p.sticks.seed);
        return m;
    }
    if (p.sticks.hex)
        throw UsageError(std::string(kName) +
                         ": parameter cell: the embedded variant needs tet sticks (their faces are "
                         "shared with the filler)");
#ifdef VISORDER_HAVE_TETGEN
    return make_embedded_cycle(p, limits);
#else
    throw UsageError(std::string(kName) + ": the embedded variant needs TetGen");
#endif
}

FamilyInfo cyclic_family() {
    FamilyInfo f{kName,
                 "built-in visibility cycles: rings of 3..12 sticks, alone or hidden in a mesh",
                 "count interlocking sticks (hexahedra or tetrahedra) around a regular polygon, "
                 "each rising so that at each corner it passes above the next one (the `sticks` "
                 "construction): seen along -z or +z every stick occludes the next, a visibility "
                 "cycle. variant=embedded (TetGen builds) hides the ring of tetrahedral sticks in "
                 "a box filled by TetGen's constrained Delaunay tetrahedralization that keeps the "
                 "stick faces ('pY'), so the cycle sits inside one connected conforming mesh. The "
                 "ground truth lists orthographic views from which the cycle is visible (pixel "
                 "rays through every crossing) and, for the ring alone, views from the ring's "
                 "centre from which it is not. Scalar: the sticks' values (index and position "
                 "along each stick), a smooth function of the position in the filler.",
                 "the rotation of the ring about z",
                 cyclic_specs(),
                 &make_from_values};
    f.truth = &cyclic_truth;
    f.truth_doc = "cyclic from the listed orthographic views along +-z";
    return f;
}

} // namespace vo::families
