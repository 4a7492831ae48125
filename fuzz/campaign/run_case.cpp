#include "campaign/run_case.h"

#include "campaign/cycle_check.h"
#include "campaign/cycle_file.h"
#include "campaign/mutant_abuffer.h"
#include "core/error.h"
#include "core/timer.h"
#include "oracle/exact_compositor.h"
#include "oracle/oracle.h"
#include "oracle/oracle_image.h"
#include "oracle/verify.h"
#include "render/renderer.h"

#include <algorithm>
#include <new>
#include <optional>

namespace vo::campaign {

namespace {

const char* const kOutcomes[] = {"pass", "cyclic", "fail", "skip"};
const char* const kKinds[kFailureKinds] = {"none",
                                           "violations",
                                           "cycle_missed",
                                           "cycle_unverified",
                                           "false_cycle",
                                           "truth_mismatch",
                                           "invalid_mesh",
                                           "pix_anomaly",
                                           "image",
                                           "sorter_error",
                                           "error",
                                           "crash",
                                           "cycle_no_witness",
                                           "cycle_not_truth",
                                           "cycle_closure",
                                           "audit"};

// A transfer function over the mesh's scalar range with about 2 optical depths across the
// mesh's diagonal, so that image differences from order show.
TransferFunction case_tf(const Mesh& m) {
    double lo = 0, hi = 1;
    if (!m.point_scalars.empty()) {
        auto [a, b] = std::minmax_element(m.point_scalars.begin(), m.point_scalars.end());
        lo = *a, hi = *b > *a ? *b : *a + 1;
    }
    double d = m.bounds().diagonal();
    double tau = d > 0 ? 2.0 / d : 1.0;
    return TransferFunction({{lo, 0.1, 0.3, 1.0, 0.5 * tau},
                             {0.5 * (lo + hi), 0.2, 1.0, 0.3, 2.0 * tau},
                             {hi, 1.0, 0.2, 0.1, 1.0 * tau}},
                            "campaign tf");
}

std::string violation_text(const OrderCheck& c) {
    std::string s = std::to_string(c.violating_pixels) + " violating pixels";
    if (!c.first.empty()) {
        const OrderViolation& v = c.first.front();
        s += ", first (" + std::to_string(v.i) + ", " + std::to_string(v.j) + "): cell " +
             std::to_string(v.near_cell) + " is nearer than cell " + std::to_string(v.far_cell) +
             " but composited before it";
    }
    return s;
}

void fail(CaseCheck& r, FailureKind k, std::string message) {
    r.outcome = Outcome::fail, r.kind = k, r.message = std::move(message);
}

std::string sign_text(Sign s) {
    return s == Sign::positive ? "+" : (s == Sign::negative ? "-" : "0");
}

std::string audit_text(const CaseCheck& r) {
    const AuditFinding& f = r.audit_finding;
    return std::to_string(r.disagreements) + " of " + std::to_string(r.audited_decisions) +
           " audited float decisions disagree with the exact predicates; first in the " +
           r.audit_where + ": " + to_string(f.kind) + " " + f.inputs.site + ": the filter took " +
           sign_text(f.filter) + ", exactly " + sign_text(f.exact);
}

// The verdict (docs/fuzz-campaigns.md, "What a case checks"), first match wins.
void classify(CaseCheck& r, const OrderCheck& oc, const CycleReview& cr, bool reports_cycles) {
    const bool R = r.reported_cyclic, O = r.oracle_cyclic, X = !oc.ok();
    if (r.disagreements > 0) return fail(r, FailureKind::audit, audit_text(r));
    if (r.overlapping_pairs > 0)
        return fail(r, FailureKind::invalid_mesh,
                    std::to_string(r.overlapping_pairs) +
                        " pairs of segments overlap: cells of the mesh overlap");
    if (R && r.cycles == 0)
        return fail(r, FailureKind::cycle_no_witness,
                    "the view is reported cyclic (" + std::to_string(r.broken) +
                        " relations broken to complete the order) but no witness cycle is given");
    if (R && !cr.evidence.empty())
        return fail(r, FailureKind::cycle_unverified,
                    std::to_string(r.cycles - r.cycles_verified) + " of " +
                        std::to_string(r.cycles) +
                        " reported cycles do not re-check: " + cr.evidence);
    if (R && r.claim == TruthKind::acyclic)
        return fail(r, FailureKind::false_cycle,
                    "a cycle reported on a view the ground truth says is acyclic");
    if (R && !cr.truth.empty()) return fail(r, FailureKind::cycle_not_truth, cr.truth);
    if (O && r.claim == TruthKind::acyclic)
        return fail(r, FailureKind::truth_mismatch,
                    "the oracle's lists admit no order, the ground truth says acyclic");
    if (!O && r.claim == TruthKind::cyclic)
        return fail(
            r, FailureKind::truth_mismatch,
            "an order consistent with the oracle's lists exists, the ground truth says cyclic");
    if (reports_cycles && !R && (O || r.claim == TruthKind::cyclic))
        return fail(r, FailureKind::cycle_missed,
                    "no order is correct for this view, and no cycle was reported (" +
                        violation_text(oc) + ")");
    if (R && !cr.closure.empty()) return fail(r, FailureKind::cycle_closure, cr.closure);
    if (r.pix_anomalies > 0)
        return fail(r, FailureKind::pix_anomaly,
                    std::to_string(r.pix_anomalies) +
                        " A-buffer lists do not alternate back/front faces" +
                        (X ? " (" + violation_text(oc) + ")" : ""));
    if (!R && !O && X) return fail(r, FailureKind::violations, violation_text(oc));
    if (r.images && r.image_resolved && r.image_differing > 0)
        return fail(r, FailureKind::image,
                    std::to_string(r.image_differing) +
                        " pixels differ from the oracle's image with the resolved order (its "
                        "cyclic components composited exactly)");
    if (r.images && !X && !R && !O && r.image_differing > 0)
        return fail(r, FailureKind::image,
                    std::to_string(r.image_differing) +
                        " pixels differ from the oracle's image with a correct order");
    if (R || O) {
        r.outcome = Outcome::cyclic;
        r.message = R ? std::to_string(r.cycles) + " cycles reported and re-checked"
                      : "no order is correct for this view";
        return;
    }
    r.outcome = Outcome::pass;
}

// Every PN relation of the view by the campaign's own A-buffer (the mutants' reference one,
// unbroken: raster's coverage and the exact perturbed depth order, not lib/sort's code).
std::vector<std::pair<int32_t, int32_t>> face_relations(const Topology& topo, const Camera& cam) {
    ExactContext ctx;
    PnGraph pn = reference_pn(topo, cam, {}, ctx);
    std::vector<std::pair<int32_t, int32_t>> out;
    for (std::size_t c = 0; c < topo.num_cells(); ++c)
        for (int64_t k = pn.begin(c); k < pn.end(c); ++k)
            out.push_back({pn.occluded(k), static_cast<int32_t>(c)});
    return out;
}

// The audit's counters of one part of the case; the first disagreement found is kept.
void collect_audit(CaseCheck& r, const ExactStats& s, const char* where) {
    r.audited_decisions += s.audited_total();
    r.disagreements += s.disagreements();
    for (int k = 0; k < kPredicateKinds; ++k) {
        const double u = s.bound_use[static_cast<std::size_t>(k)];
        if (u <= 0) continue;
        double& v = r.bound_use[to_string(static_cast<PredicateKind>(k))];
        v = std::max(v, u);
    }
    if (r.audit_finding.empty() && !s.first_disagreement.empty())
        r.audit_finding = s.first_disagreement, r.audit_where = where;
}

// With images: the order rendered, non-convex cells composited exactly per pixel as `render`
// does (OracleCompositor), against the oracle's image. A cyclic view is rendered from the
// source's resolved order (its cyclic components composited exactly), when it has one.
void render_check(const Mesh& mesh, const Topology& topo, const Camera& cam, const Oracle& oracle,
                  const PixelLists& lists, const View& view, const FilterPolicy& policy,
                  OrderSource& source, const OrderOutcome& oo, CaseCheck& r) {
    Stopwatch clock;
    OrderOutcome resolved;
    if (r.reported_cyclic || r.oracle_cyclic) {
        resolved = source.resolved_order(topo, view, cam);
        collect_audit(r, resolved.exact, "sorter (resolved)");
        r.image_resolved = !resolved.order.empty();
    }
    const std::vector<int32_t>& order = r.image_resolved ? resolved.order : oo.order;
    OracleCompositor exact(oracle);
    RenderOptions ro;
    ro.filters = policy;
    ro.exact = &exact, ro.units = &resolved.units;
    RenderStats rs;
    TransferFunction tf = case_tf(mesh);
    Image rendered = Renderer(topo).render(cam, tf, &order, ro, &rs);
    collect_audit(r, rs.exact, "renderer");
    ImageError e = compare_images(rendered, oracle_image(lists, cam, tf));
    r.image_max_abs = e.max_abs, r.image_differing = e.differing;
    r.times.render += clock.seconds();
}

void run_steps(const Mesh& mesh, const View& view, const CheckOptions& opt, OrderSource& source,
               CaseCheck& r) {
    Stopwatch clock;
    Camera cam(view, "case view");
    FilterPolicy policy = source.seeded_filter_bug();
    policy.set_audit(opt.audit);
    r.audited = opt.audit;
    ExactContext topo_ctx{Arith::exact, {}, policy};
    std::optional<Topology> built;
    try {
        built.emplace(mesh, &topo_ctx);
    } catch (const InputError& e) {
        return fail(r, FailureKind::invalid_mesh, std::string("the mesh is invalid: ") + e.what());
    }
    const Topology& topo = *built;
    collect_audit(r, topo_ctx.stats, "topology");
    r.times.topology = clock.lap();
    source.set_filter_policy(policy);
    OrderOutcome oo = source.order(topo, view, cam);
    r.times.sort = clock.lap();
    if (!oo.error.empty()) return fail(r, FailureKind::sorter_error, oo.error);
    collect_audit(r, oo.exact, "sorter");
    const std::size_t n = topo.num_cells();
    r.reported_cyclic = source.reports_cycles() && (oo.cyclic || !oo.witnesses.empty());
    r.cycles = static_cast<int>(oo.witnesses.size()), r.broken = oo.broken,
    r.pix_anomalies = oo.pix_anomalies;
    OracleOptions oopt;
    oopt.filters = policy;
    Oracle oracle(mesh, topo, oopt);
    r.times.oracle_build = clock.lap();
    PixelLists lists = oracle.trace(cam, 1);
    r.rays = lists.stats.rays, r.overlapping_pairs = lists.stats.overlapping_pairs;
    collect_audit(r, lists.stats.exact, "oracle");
    r.times.trace = clock.lap();
    check_permutation(oo.order, n);
    OrderCheck oc = check_order(lists, oo.order, n, 3);
    r.covered_pixels = oc.covered_pixels, r.violating_pixels = oc.violating_pixels;
    if (!oc.first.empty()) r.first_i = oc.first.front().i, r.first_j = oc.first.front().j;
    r.oracle_cyclic = n > 0 && order_from_lists(lists, n).empty();
    CycleReview review;
    if (r.reported_cyclic) {
        CycleInputs in{&oo.witnesses, &oo.broken_relations, &oo.order,
                       opt.cycle_cells.empty() ? nullptr : &opt.cycle_cells,
                       [&] { return face_relations(topo, cam); }};
        review = review_cycles(topo, cam, lists, in);
        r.cycles_verified = review.verified, r.violations_outside = review.violations_outside;
    }
    r.times.check = clock.lap();
    if (opt.images) render_check(mesh, topo, cam, oracle, lists, view, policy, source, oo, r);
    classify(r, oc, review, source.reports_cycles());
    r.order = std::move(oo.order);
    r.witnesses = std::move(oo.witnesses);
    name_faces(r.witnesses, topo);
}

} // namespace

const char* to_string(Outcome o) {
    return kOutcomes[static_cast<int>(o)];
}

Outcome parse_outcome(const std::string& s) {
    for (int k = 0; k < 4; ++k)
        if (s == kOutcomes[k]) return static_cast<Outcome>(k);
    throw UsageError("unknown outcome '" + s + "'");
}

const char* to_string(FailureKind k) {
    return kKinds[static_cast<int>(k)];
}

FailureKind parse_failure_kind(const std::string& s) {
    for (int k = 0; k < kFailureKinds; ++k)
        if (s == kKinds[k]) return static_cast<FailureKind>(k);
    throw UsageError("unknown failure kind '" + s + "'");
}

CaseTimes& CaseTimes::operator+=(const CaseTimes& o) {
    generate += o.generate, topology += o.topology, sort += o.sort, oracle_build += o.oracle_build;
    trace += o.trace, check += o.check, render += o.render, shrink += o.shrink;
    return *this;
}

CaseCheck run_check(const Mesh& mesh, const View& view, const CheckOptions& opt,
                    OrderSource& source) {
    CaseCheck r;
    r.cells = static_cast<int64_t>(mesh.num_cells());
    r.claim = opt.claim;
    r.images = opt.images;
    try {
        run_steps(mesh, view, opt, source, r);
    } catch (const Error& e) {
        fail(r, FailureKind::error, e.what());
    } catch (const std::bad_alloc&) {
        fail(r, FailureKind::error, "out of memory");
    }
    return r;
}

} // namespace vo::campaign
