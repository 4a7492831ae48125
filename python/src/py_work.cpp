// The work: sort, verify, render, oracle, cycles. Each converts its Python arguments with the
// GIL held, releases the GIL for the library call, and converts the result back (results.h).
// The package's Python functions (python/visorder/__init__.py) wrap these in dataclasses.
#include "core/error.h"
#include "core/parallel.h"
#include "orders.h"
#include "results.h"

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#ifdef VISORDER_WITH_ORACLE
#include "oracle/exact_compositor.h"
#include "oracle/oracle_image.h"
#endif

#include <optional>

namespace vo::py {

unsigned resolve_threads(int threads) {
    if (threads < 0 || threads > 1024) throw UsageError("threads must be in 0..1024 (0: all)");
    return threads == 0 ? hardware_threads() : static_cast<unsigned>(threads);
}

namespace {

SortOptions sort_options(int threads, int max_cycles, bool float_only) {
    if (max_cycles < 1) throw UsageError("max_cycles must be at least 1");
    SortOptions o;
    o.threads = resolve_threads(threads);
    o.max_cycles = max_cycles;
    o.arith = float_only ? Arith::float_only : Arith::exact;
    return o;
}

// Sorts with the GIL released; the order is validated (a permutation of the cells).
SortResult run_sort(const MeshHandle& mh, const View& view, const std::string& sorter,
                    const SortOptions& opt) {
    nb::gil_scoped_release unlocked;
    Camera cam(view, "view");
    SortResult r = mh.sorter(sorter).sort(cam, opt);
    validate_order(r.order, mh.topology().num_cells());
    return r;
}

nb::dict sort_raw(const MeshHandle& mh, const View& view, const std::string& sorter, int threads,
                  int max_cycles, bool float_only) {
    SortResult r = run_sort(mh, view, sorter, sort_options(threads, max_cycles, float_only));
    nb::dict d;
    d["order"] = file_id_order(mh.mesh(), r.order);
    d["stats"] = stats_dict(r.stats);
    d["sorter"] = sorter;
    d["guarantee"] = mh.sorter(sorter).guarantee();
    add_cycles(d, mh.topology(), r);
    return d;
}

// The order a call composites in: a sorter's (by name) or the user's (cell ids).
struct OrderArg {
    std::optional<std::string> sorter;
    UserOrder user;
};

OrderArg order_arg(const MeshHandle& mh, nb::handle order) {
    OrderArg a;
    if (nb::isinstance<nb::str>(order))
        a.sorter = nb::cast<std::string>(order);
    else
        a.user = order_cells(mh.mesh(), to_array(order, "order", "order"));
    return a;
}

void add_no_cycles(nb::dict& d) {
    d["cyclic"] = false, d["cyclic_components"] = 0, d["cycles"] = nb::list();
    d["broken_relations"] = 0, d["broken"] = nb::list();
}

nb::dict render_raw(const MeshHandle& mh, const View& view, nb::handle order,
                    const std::string& tf_text, const std::string& mode,
                    const std::string& integrator, int threads) {
    RenderOptions opt;
    opt.mode = parse_render_mode(mode);
    opt.integrator = Integrator::parse(integrator, "integrator");
    opt.threads = resolve_threads(threads);
    if (!needs_order(opt.mode) && !order.is_none())
        throw UsageError("render: mode '" + mode + "' needs no order: pass order=None");
    OrderArg arg;
    if (needs_order(opt.mode))
        arg = order.is_none() ? OrderArg{std::string("sxmpvo"), {}} : order_arg(mh, order);
    nb::dict d;
    SortResult sr;
    if (arg.sorter) {
        SortOptions so;
        so.threads = opt.threads;
        so.resolve = true; // cyclic views: components back to front, the cyclic ones exact
        sr = run_sort(mh, view, *arg.sorter, so);
        arg.user.cells = sr.order;
        add_cycles(d, mh.topology(), sr);
    } else {
        add_no_cycles(d);
    }
    RenderStats st;
    Image img;
#ifdef VISORDER_WITH_ORACLE
    // As the command line: cyclic components and non-convex cells composited exactly.
    std::optional<OracleCompositor> exact;
    if (!sr.units.empty() || mh.topology().report().nonconvex_cells > 0) {
        exact.emplace(mh.oracle());
        opt.exact = &*exact, opt.units = &sr.units;
    }
#endif
    {
        nb::gil_scoped_release unlocked;
        TransferFunction tf = resolve_tf(tf_text, mh.mesh());
        Camera cam(view, "view");
        img = mh.renderer().render(cam, tf, needs_order(opt.mode) ? &arg.user.cells : nullptr, opt,
                                   &st);
    }
    d["image"] = image_array(std::move(img));
    d["exact_cells"] = st.exact_cells, d["exact_segments"] = st.exact_segments;
    d["ignored_cells"] = arg.user.ignored;
    d["fragments"] = st.fragments, d["unpaired"] = st.unpaired, d["seconds"] = st.seconds;
    return d;
}

#ifdef VISORDER_WITH_ORACLE
void add_verify_result(nb::dict& d, const Mesh& mesh, VerifyResult&& r, bool cyclic) {
    const OrderCheck& c = r.order;
    d["pixels"] = c.pixels, d["covered_pixels"] = c.covered_pixels;
    d["violating_pixels"] = c.violating_pixels, d["violating_pairs"] = c.violating_pairs;
    nb::list v;
    for (const OrderViolation& x : c.first)
        v.append(nb::make_tuple(x.i, x.j, mesh.file_id(static_cast<std::size_t>(x.near_cell)),
                                mesh.file_id(static_cast<std::size_t>(x.far_cell))));
    d["violations"] = v;
    d["image_error"] = r.images ? nb::object(image_error_dict(r.image)) : nb::none();
    d["overlaps"] = r.oracle.overlapping_pairs;
    nb::list ov;
    for (const OverlapEvidence& e : r.oracle.first_overlaps)
        ov.append(nb::make_tuple(e.i, e.j, mesh.file_id(static_cast<std::size_t>(e.a)),
                                 mesh.file_id(static_cast<std::size_t>(e.b))));
    d["overlap_examples"] = ov;
    if (r.mesh_check) {
        nb::list ex;
        for (const OverlapPair& p : r.mesh_check->first)
            ex.append(nb::make_tuple(mesh.file_id(static_cast<std::size_t>(p.a)),
                                     mesh.file_id(static_cast<std::size_t>(p.b)),
                                     OverlapPair::kind_name(p.kind),
                                     nb::make_tuple(p.tri[0], p.tri[1], p.tri[2])));
        nb::dict mc;
        mc["pairs"] = r.mesh_check->pairs, mc["examples"] = ex;
        mc["unchecked_cells"] = r.mesh_check->unchecked_cells;
        mc["seconds"] = r.mesh_check->seconds;
        d["mesh_check"] = mc;
    } else {
        d["mesh_check"] = nb::none();
    }
    nb::list failed;
    for (const std::string& f : r.failures(cyclic)) failed.append(nb::str(f.c_str()));
    d["failed"] = failed;
    d["oracle"] = oracle_stats_dict(r.oracle);
    nb::dict t;
    t["mesh_check"] = r.times.mesh_check;
    t["trace"] = r.times.trace, t["check"] = r.times.check, t["render"] = r.times.render;
    t["reference"] = r.times.reference;
    d["times_s"] = t;
    if (r.rendered.width > 0) d["rendered"] = image_array(std::move(r.rendered));
    if (r.reference.width > 0) d["reference"] = image_array(std::move(r.reference));
}

nb::dict verify_raw(const MeshHandle& mh, const View& view, nb::handle order,
                    const std::string& tf_text, const std::string& integrator, int threads,
                    bool images, bool keep_images, std::size_t max_examples, nb::handle check) {
    VerifyOptions opt;
    using MeshCheck = VerifyOptions::MeshCheck;
    opt.mesh_check = check.is_none()         ? MeshCheck::small_meshes
                     : nb::cast<bool>(check) ? MeshCheck::always
                                             : MeshCheck::never;
    opt.threads = resolve_threads(threads);
    opt.images = images, opt.keep_images = images && keep_images;
    opt.max_examples = max_examples;
    opt.integrator = Integrator::parse(integrator, "integrator");
    OrderArg arg = order_arg(mh, order);
    nb::dict d;
    std::vector<OrderUnit> units;
    if (arg.sorter) {
        SortOptions so;
        so.threads = opt.threads;
        so.resolve = true; // as the command line's verify
        SortResult sr = run_sort(mh, view, *arg.sorter, so);
        arg.user.cells = std::move(sr.order);
        units = std::move(sr.units);
        add_cycles(d, mh.topology(), sr);
    } else {
        add_no_cycles(d);
    }
    opt.units = &units;
    VerifyResult r;
    {
        nb::gil_scoped_release unlocked;
        TransferFunction tf = resolve_tf(tf_text, mh.mesh());
        Camera cam(view, "view");
        r = verify_order(mh.oracle(), mh.renderer(), cam, arg.user.cells, tf, opt);
    }
    d["sorter"] = arg.sorter ? nb::object(nb::str(arg.sorter->c_str())) : nb::none();
    d["ignored_cells"] = arg.user.ignored;
    const bool cyclic = nb::cast<bool>(d["cyclic"]) && units.empty(); // resolved: exact
    add_verify_result(d, mh.mesh(), std::move(r), cyclic);
    return d;
}

nb::dict oracle_raw(const MeshHandle& mh, const View& view, const std::string& tf_text,
                    const std::string& integrator, int threads) {
    const unsigned n = resolve_threads(threads);
    const Integrator integ = Integrator::parse(integrator, "integrator");
    Image img;
    OracleStats stats;
    {
        nb::gil_scoped_release unlocked;
        TransferFunction tf = resolve_tf(tf_text, mh.mesh());
        Camera cam(view, "view");
        PixelLists lists = mh.oracle().trace(cam, n);
        img = oracle_image(lists, cam, tf, integ, n);
        stats = lists.stats;
    }
    nb::dict d;
    d["image"] = image_array(std::move(img));
    d["stats"] = oracle_stats_dict(stats);
    return d;
}
#endif

struct ViewCase {
    std::string label;
    std::optional<Vec3> eye_dir;
    View view;
};

// The command line's `cycles` views: N sphere directions, perspective then orthographic.
std::vector<ViewCase> cycle_views(const MeshHandle& mh, int n, std::optional<View> given,
                                  std::pair<int, int> size) {
    if (given) return {ViewCase{"given view", std::nullopt, *given}};
    if (n < 1 || n > 10000) throw UsageError("views must be in 1..10000");
    if (size.first < 1 || size.second < 1) throw UsageError("size must be at least 1x1");
    std::vector<ViewCase> out;
    const std::vector<Vec3> dirs = sphere_directions(n);
    for (Projection p : {Projection::perspective, Projection::orthographic})
        for (int k = 0; k < n; ++k) {
            const Vec3 d = dirs[static_cast<std::size_t>(k)];
            out.push_back(
                {std::string(to_string(p)) + " " + std::to_string(k + 1) + "/" + std::to_string(n),
                 d, framed_view(mh.mesh().bounds(), -d, size.first, size.second, p)});
        }
    return out;
}

nb::dict cycles_raw(const MeshHandle& mh, int views, std::optional<View> view,
                    std::pair<int, int> size, const std::string& sorter, int threads,
                    int max_cycles) {
    const SortOptions opt = sort_options(threads, max_cycles, false);
    std::vector<ViewCase> cases = cycle_views(mh, views, view, size);
    nb::list out;
    std::vector<int64_t> count(mh.mesh().num_cells(), 0);
    int64_t cyclic_views = 0;
    for (const ViewCase& c : cases) {
        SortResult r = run_sort(mh, c.view, sorter, opt);
        r.order = {};
        nb::dict d;
        d["label"] = c.label;
        d["eye_direction"] =
            c.eye_dir ? nb::object(nb::make_tuple(c.eye_dir->x, c.eye_dir->y, c.eye_dir->z))
                      : nb::none();
        d["view"] = nb::cast(c.view);
        d["pn_relations"] = r.stats.pn_relations, d["time_s"] = r.stats.times.total();
        add_cycles(d, mh.topology(), r);
        out.append(d);
        cyclic_views += r.cyclic() ? 1 : 0;
        std::vector<int32_t> cells;
        for (const Cycle& cy : r.cycles)
            cells.insert(cells.end(), cy.cells.begin(), cy.cells.end());
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
        for (int32_t cell : cells) ++count[static_cast<std::size_t>(cell)];
    }
    nb::dict cell_views; // file id -> views in which the cell is in a reported witness cycle
    for (std::size_t c = 0; c < count.size(); ++c)
        if (count[c] > 0) cell_views[nb::int_(mh.mesh().file_id(c))] = count[c];
    nb::dict d;
    d["views"] = out, d["cyclic_views"] = cyclic_views, d["cell_views"] = cell_views;
    d["sorter"] = sorter;
    return d;
}

} // namespace

void bind_work(nb::module_& m) {
    m.def("_sort", &sort_raw, nb::arg("mesh"), nb::arg("view"), nb::arg("sorter"),
          nb::arg("threads"), nb::arg("max_cycles"), nb::arg("float_only"));
    m.def("_render", &render_raw, nb::arg("mesh"), nb::arg("view"), nb::arg("order").none(),
          nb::arg("tf"), nb::arg("mode"), nb::arg("integrator"), nb::arg("threads"));
    m.def("_cycles", &cycles_raw, nb::arg("mesh"), nb::arg("views"), nb::arg("view").none(),
          nb::arg("size"), nb::arg("sorter"), nb::arg("threads"), nb::arg("max_cycles"));
    m.def("sorter_names", &sorter_names, "The sorters sort() takes.");
#ifdef VISORDER_WITH_ORACLE
    m.def("_verify", &verify_raw, nb::arg("mesh"), nb::arg("view"), nb::arg("order"), nb::arg("tf"),
          nb::arg("integrator"), nb::arg("threads"), nb::arg("images"), nb::arg("keep_images"),
          nb::arg("max_examples"), nb::arg("check").none());
    m.def("_oracle", &oracle_raw, nb::arg("mesh"), nb::arg("view"), nb::arg("tf"),
          nb::arg("integrator"), nb::arg("threads"));
    m.attr("has_oracle") = true;
#else
    m.attr("has_oracle") = false;
#endif
}

} // namespace vo::py
