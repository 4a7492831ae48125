#include "stability/order_case.h"

#include "core/timer.h"
#include "oracle/oracle_image.h"
#include "oracle/verify.h"
#include "stability/isolate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vo::stability {

MeshRig::MeshRig(Mesh mesh) : mesh_(std::make_unique<Mesh>(std::move(mesh))) {
    topo_ = std::make_unique<Topology>(*mesh_);
    oracle_ = std::make_unique<Oracle>(*mesh_, *topo_);
    sorter_ = std::make_unique<SxmpvoSorter>(*topo_);
    renderer_ = std::make_unique<Renderer>(*topo_);
}

namespace {

struct Reference {
    PixelLists lists;
    Image image;
};

bool finite_image(const Image& img) {
    return std::all_of(img.rgba.begin(), img.rgba.end(), [](float x) { return std::isfinite(x); });
}

// The variant's sort, order check, render and image comparison (exact or float-only
// arithmetic in the sorter and the renderer; the reference is always the exact oracle).
VariantResult run_variant(const MeshRig& rig, const Camera& cam, const TransferFunction& tf,
                          const Reference& ref, Arith arith, ExactArtifacts* keep) {
    Stopwatch clock;
    VariantResult v;
    SortOptions so;
    so.arith = arith;
    SortResult sr = rig.sorter().sort(cam, so);
    v.sort_uncertain = sr.stats.exact.total(), v.sort_stats = sr.stats.exact;
    v.cyclic_components = sr.stats.cyclic_components;
    v.broken_relations = sr.stats.broken_relations;
    v.witnesses = static_cast<int64_t>(sr.cycles.size());
    v.witnesses_verified = std::count_if(sr.cycles.begin(), sr.cycles.end(),
                                         [](const Cycle& c) { return c.verified; });
    const std::size_t n = rig.topology().num_cells();
    check_permutation(sr.order, n);
    OrderCheck oc = check_order(ref.lists, sr.order, n, 1);
    v.violating_pixels = oc.violating_pixels, v.violating_pairs = oc.violating_pairs;
    RenderOptions ro;
    ro.arith = arith;
    RenderStats rs;
    Image img = rig.renderer().render(cam, tf, &sr.order, ro, &rs);
    v.render_uncertain = rs.exact.total(), v.render_stats = rs.exact;
    v.image_finite = finite_image(img);
    ImageError ie = compare_images(img, ref.image);
    v.image_max_abs = ie.max_abs, v.image_over_1e5 = ie.over_1e5, v.image_differing = ie.differing;
    v.seconds = clock.seconds();
    if (keep) keep->order = std::move(sr.order), keep->image = std::move(img);
    return v;
}

// The numeric fields of a VariantResult, in a fixed order (the child process sends them back).
template <typename V, typename F>
void for_each_number(V& v, F&& f) {
    f(v.violating_pixels), f(v.violating_pairs), f(v.image_max_abs), f(v.image_over_1e5);
    f(v.image_differing), f(v.image_finite), f(v.sort_uncertain), f(v.render_uncertain);
    f(v.cyclic_components), f(v.witnesses), f(v.witnesses_verified), f(v.broken_relations);
    f(v.seconds), f(v.sort_stats), f(v.render_stats);
}

std::string pack(const VariantResult& v) {
    std::string out;
    for_each_number(
        v, [&](const auto& x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); });
    return out;
}

VariantResult unpack(const std::string& bytes) {
    VariantResult v;
    std::size_t at = 0;
    for_each_number(v, [&](auto& x) {
        if (at + sizeof x <= bytes.size()) std::memcpy(&x, bytes.data() + at, sizeof x);
        at += sizeof x;
    });
    if (at != bytes.size()) v.error = "malformed result from the child process";
    return v;
}

} // namespace

OrderCase run_order_case(const MeshRig& rig, const View& view, const TransferFunction& tf,
                         const CaseLabel& label, const Options& opt, ExactArtifacts* keep) {
    OrderCase c;
    c.sweep = label.sweep, c.group = label.group, c.name = label.name, c.param = label.param;
    c.expect_cyclic = label.expect_cyclic;
    c.cells = static_cast<int64_t>(rig.topology().num_cells());
    Camera cam(view, label.name);
    Stopwatch clock;
    Reference ref{rig.oracle().trace(cam, opt.threads), {}};
    ref.image = oracle_image(ref.lists, cam, tf, Integrator{}, opt.threads);
    c.oracle_seconds = clock.seconds();
    c.oracle_uncertain = ref.lists.stats.exact.total();
    c.pixels = static_cast<int64_t>(view.width) * view.height;
    for (std::size_t p = 0; p + 1 < ref.lists.offsets.size(); ++p)
        c.covered += ref.lists.offsets[p + 1] > ref.lists.offsets[p] ? 1 : 0;
    c.oracle_cyclic =
        order_from_lists(ref.lists, rig.topology().num_cells()).empty() && c.cells > 0;
    c.exact = run_variant(rig, cam, tf, ref, Arith::exact, keep);
    IsolatedRun f = run_isolated(
        [&] { return pack(run_variant(rig, cam, tf, ref, Arith::float_only, nullptr)); },
        opt.isolate);
    c.floats = f.ok ? unpack(f.payload) : VariantResult{};
    if (!f.ok) c.floats.error = f.error;
    return c;
}

void compare_with_base(OrderCase& c, const ExactArtifacts& mine, const ExactArtifacts& base) {
    c.base_order_same = mine.order == base.order ? 1 : 0;
    if (mine.image.width == base.image.width && mine.image.height == base.image.height)
        c.base_image_diff = compare_images(mine.image, base.image).max_abs;
}

TransferFunction case_tf(const Mesh& m, double optical_depth, double diagonal) {
    double lo = 0, hi = 0;
    if (!m.point_scalars.empty()) {
        auto [a, b] = std::minmax_element(m.point_scalars.begin(), m.point_scalars.end());
        lo = *a, hi = *b;
    }
    const double diag = diagonal > 0 ? diagonal : m.bounds().diagonal();
    return default_tf(lo, hi, optical_depth / diag);
}

} // namespace vo::stability
