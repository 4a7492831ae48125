#include "campaign/case_gen.h"

#include "core/error.h"
#include "families/registry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vo::campaign {

namespace {

using families::ParamSpec;
using families::ParamType;
using families::Rng;

enum Stream : uint64_t {
    kViewStream = 1,
    kFamilyStream = 2,
    kParamStream = 3,
    kAuditStream = 4,
    kClaimStream = 5
};

Rng case_rng(const CampaignConfig& c, int64_t index, Stream purpose) {
    uint64_t state = c.seed + 0x9e3779b97f4a7c15ull * (static_cast<uint64_t>(index) + 1);
    return Rng(families::splitmix64(state), purpose);
}

ViewRecipe draw_view(const CampaignConfig& c, Rng& rng) {
    const std::vector<ViewKind> kinds = c.view_kind_list();
    ViewRecipe r;
    r.kind = kinds[rng.below(kinds.size())];
    r.width = c.sizes[rng.below(c.sizes.size())];
    int other = c.sizes[rng.below(c.sizes.size())];
    r.height = rng.coin(0.7) ? r.width : other;
    r.dir = random_direction(rng);
    r.unit = {rng.uniform01(), rng.uniform01(), rng.uniform01()};
    r.fovy_deg = 20 + 50 * rng.uniform01();
    r.pick = rng.next();
    r.axis = static_cast<int>(rng.below(3));
    r.sign = rng.coin(0.5) ? 1 : -1;
    r.phase = rng.coin(0.5) ? 0.0 : 0.5;
    const int64_t side = *std::max_element(c.sizes.begin(), c.sizes.end());
    r.max_special_pixels = 16 * side * side; // 384 x 384 with the default sizes
    return r;
}

// A value with 4 significant digits, as the shortest text that reads back to it.
std::string round_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return families::format_number(std::strtod(buf, nullptr));
}

std::string perturbed_real(const ParamSpec& p, Rng& rng) {
    double def = std::strtod(p.default_text.c_str(), nullptr), v;
    if (rng.coin(0.1) && !p.min_exclusive)
        v = p.min; // an end of the range
    else if (rng.coin(0.05))
        v = rng.uniform(p.min, p.max); // anywhere (big offsets)
    else if (def != 0)
        v = def * (0.25 + 3.75 * rng.uniform01()); // around the default
    else
        v = rng.uniform(std::fmax(p.min, -360.0), std::fmin(p.max, 360.0));
    v = std::fmin(std::fmax(v, p.min), p.max);
    std::string text = round_text(v);
    double back = std::strtod(text.c_str(), nullptr);
    if (back < p.min || back > p.max || (p.min_exclusive && back <= p.min)) return p.default_text;
    return text;
}

std::string sample_param(const ParamSpec& p, Rng& rng, bool perturb) {
    if (!perturb || !rng.coin(0.4)) return p.default_text;
    switch (p.type) {
    case ParamType::choice:
        return p.choices[rng.below(p.choices.size())];
    case ParamType::integer: {
        auto def = static_cast<int64_t>(std::strtod(p.default_text.c_str(), nullptr));
        auto lo = static_cast<int64_t>(p.min) + (p.min_exclusive ? 1 : 0);
        int64_t hi = std::min(static_cast<int64_t>(p.max), std::max(2 * def, lo + 4));
        return std::to_string(rng.range(lo, hi));
    }
    case ParamType::real:
        return perturbed_real(p, rng);
    }
    return p.default_text;
}

// Halves (towards its minimum) the integer parameter farthest above its minimum, among those
// not frozen; returns its name ("" when every one is at its minimum or frozen).
std::string halve_largest(const std::vector<ParamSpec>& specs,
                          std::map<std::string, std::string>& params,
                          const std::vector<std::string>& frozen) {
    const ParamSpec* best = nullptr;
    int64_t best_excess = 0, best_lo = 0;
    for (const ParamSpec& p : specs) {
        if (p.type != ParamType::integer ||
            std::find(frozen.begin(), frozen.end(), p.name) != frozen.end())
            continue;
        auto v = static_cast<int64_t>(std::strtod(params[p.name].c_str(), nullptr));
        auto lo = static_cast<int64_t>(p.min) + (p.min_exclusive ? 1 : 0);
        if (v - lo > best_excess) best = &p, best_excess = v - lo, best_lo = lo;
    }
    if (!best) return "";
    params[best->name] = std::to_string(best_lo + best_excess / 2);
    return best->name;
}

// Generates with integer parameters halved until the mesh fits the budget (a halving that makes
// the parameters invalid is undone and that parameter left alone); false when this draw of
// parameters gives no valid mesh within the budget. A halving after which the generator reports
// the very same excess is undone too, and that parameter left alone until the excess changes:
// it does not change the size now (`points` for a mesher that takes none, or while the surface
// alone is too large), and halving it further would repeat the same work.
bool try_generate(const families::FamilyInfo& f, std::map<std::string, std::string>& params,
                  uint64_t seed, int64_t budget, Mesh& out, const GenerateHook& hook) {
    Limits limits;
    limits.max_cells = static_cast<uint64_t>(budget);
    std::vector<std::string> frozen, idle;
    std::map<std::string, std::string> before = params;
    std::string last, last_excess;
    for (int step = 0; step < 64; ++step) {
        try {
            if (hook) hook(f.name, params, seed);
            out = families::generate(f.name, params, seed, limits);
            return true;
        } catch (const ResourceError& e) {
            if (!last.empty() && e.what() == last_excess)
                params = before, idle.push_back(last);
            else
                idle.clear();
            last_excess = e.what();
        } catch (const Error&) {
            if (last.empty()) return false; // the drawn parameters themselves are invalid
            params = before, frozen.push_back(last);
        }
        before = params;
        std::vector<std::string> skip = frozen;
        skip.insert(skip.end(), idle.begin(), idle.end());
        last = halve_largest(f.params, params, skip);
        if (last.empty()) return false;
    }
    return false;
}

} // namespace

Vec3 random_direction(Rng& rng) {
    for (;;) {
        Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        double n2 = dot(v, v);
        if (n2 > 1e-4 && n2 <= 1) return v / std::sqrt(n2);
    }
}

bool case_audited(const CampaignConfig& config, int64_t index, const std::string& family) {
    if (config.audit_share >= 1) return true;
    if (config.audit_share <= 0) return false;
    double share = config.audit_share;
    if (const families::FamilyInfo* f = families::find_family(family))
        share = std::max(share, f->audit_share);
    Rng r = case_rng(config, index, kAuditStream);
    return r.uniform01() < share;
}

CaseSpec case_spec(const CampaignConfig& config, int64_t index) {
    CaseSpec s;
    s.index = index;
    Rng vr = case_rng(config, index, kViewStream);
    s.view = draw_view(config, vr);
    Rng fr = case_rng(config, index, kFamilyStream);
    const std::vector<std::string> fams = config.family_list();
    s.family = fams[fr.below(fams.size())];
    s.family_seed = fr.below(1000000);
    double u = fr.uniform01();
    s.cell_budget =
        config.min_cells +
        static_cast<int64_t>(u * u * static_cast<double>(config.max_cells - config.min_cells));
    return s;
}

GeneratedCase generate_case(const CampaignConfig& config, int64_t index, const GenerateHook& hook) {
    GeneratedCase g;
    g.spec = case_spec(config, index);
    CaseSpec& s = g.spec;
    const families::FamilyInfo* f = families::find_family(s.family);
    VO_CHECK(f != nullptr);
    Rng pr = case_rng(config, index, kParamStream);
    const bool perturb = pr.coin(0.65);
    bool made = false;
    // A budget below what the family can make is doubled, up to max_cells.
    for (int64_t budget = s.cell_budget; !made; budget = std::min(2 * budget, config.max_cells)) {
        for (int attempt = 0; attempt < 8 && !made; ++attempt) {
            s.params.clear();
            const bool vary = (perturb || attempt > 0) && attempt < 6; // the last tries: defaults
            for (const ParamSpec& p : f->params) s.params[p.name] = sample_param(p, pr, vary);
            made = try_generate(*f, s.params, s.family_seed, budget, g.mesh, hook);
        }
        s.cell_budget = budget;
        if (budget == config.max_cells) break;
    }
    if (!made) {
        g.skip =
            "no parameters of " + s.family + " fit " + std::to_string(config.max_cells) + " cells";
        return g;
    }
    g.truth = family_truth(s.family, s.params, s.family_seed, g.mesh, s.view.width, s.view.height);
    // A family built for its views gets one of them in its share of the cases (registry.h).
    if (f->own_view_share > 0 &&
        case_rng(config, index, kClaimStream).uniform01() < f->own_view_share)
        s.view.kind = ViewKind::special, s.view.own = true;
    g.view = resolve_view(s.view, g.mesh, g.truth, g.special, g.view_name);
    return g;
}

namespace {

Vec3 up_for(const Vec3& dir) {
    return std::fabs(dir.z) > 0.999 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
}

View eye_view(const Vec3& eye, const ViewRecipe& r, const Bounds3& box) {
    View v;
    v.width = r.width, v.height = r.height;
    v.projection = Projection::perspective;
    v.eye = eye;
    double d = box.diagonal() > 0 ? box.diagonal() : 1.0;
    v.target = eye + d * r.dir;
    v.up = up_for(r.dir);
    v.fovy_deg = r.fovy_deg + 40;
    return v;
}

Vec3 cell_centre(const Mesh& m, std::size_t c) {
    Vec3 sum;
    auto ids = m.cell(c);
    for (int32_t p : ids) sum += m.points[static_cast<std::size_t>(p)];
    return sum / static_cast<double>(ids.size());
}

// The special view `pick` selects among those within the pixel cap (families size some views
// themselves, e.g. a pixel spacing that resolves a crossing), or -1. Half the picks go to the
// views with a claim (cyclic or acyclic) when there are any: the claims are what the cycle
// checks judge against, and a family lists only a few such views beside many exact ones.
int pick_special(const ViewRecipe& r, const CaseTruth& truth) {
    std::vector<int> fit, claimed;
    for (std::size_t k = 0; k < truth.views.size(); ++k) {
        const View& v = truth.views[k].view;
        if (r.max_special_pixels > 0 && int64_t(v.width) * v.height > r.max_special_pixels)
            continue;
        fit.push_back(static_cast<int>(k));
        if (truth.views[k].claim != TruthKind::unknown) claimed.push_back(static_cast<int>(k));
    }
    if (!claimed.empty() && (r.pick & 1)) return claimed[(r.pick >> 1) % claimed.size()];
    if (r.own) {
        std::vector<int> own;
        for (int k : fit)
            if (static_cast<std::size_t>(k) < truth.family_views) own.push_back(k);
        if (!own.empty()) return own[(r.pick >> 1) % own.size()];
    }
    return fit.empty() ? -1 : fit[(r.pick >> 1) % fit.size()];
}

} // namespace

View resolve_view(const ViewRecipe& r, const Mesh& mesh, const CaseTruth& truth, int& special,
                  std::string& name) {
    const Bounds3 box = mesh.bounds();
    special = -1;
    name = to_string(r.kind);
    switch (r.kind) {
    case ViewKind::special:
        if ((special = pick_special(r, truth)) >= 0) {
            name = "special:" + truth.views[static_cast<std::size_t>(special)].name;
            return truth.views[static_cast<std::size_t>(special)].view;
        }
        name = "perspective";
        [[fallthrough]];
    case ViewKind::perspective:
        return framed_view(box, r.dir, r.width, r.height, Projection::perspective, r.fovy_deg);
    case ViewKind::orthographic:
        return framed_view(box, r.dir, r.width, r.height, Projection::orthographic);
    case ViewKind::inside:
        return eye_view(cell_centre(mesh, static_cast<std::size_t>(r.pick % mesh.num_cells())), r,
                        box);
    case ViewKind::box_point: {
        Vec3 e = box.extent();
        return eye_view(box.lo + Vec3{r.unit.x * e.x, r.unit.y * e.y, r.unit.z * e.z}, r, box);
    }
    case ViewKind::lattice:
        return lattice_view(box, r.axis, r.sign, std::min(r.width, r.height), r.phase);
    }
    return framed_view(box, r.dir, r.width, r.height, Projection::perspective);
}

View lattice_view(const Bounds3& box, int axis, int sign, int side, double phase) {
    int w = 1;
    while (w * 2 <= side) w *= 2;
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const Vec3 ext = box.extent(), mid = box.center();
    double span = std::fmax(ext[b], ext[c]);
    if (!(span > 0)) span = 1;
    const int margin = w >= 8 ? 2 : 0;
    int e = 0;
    std::frexp(span / (w - margin), &e);
    const double p = std::ldexp(1.0, e); // a power of two >= span / (w - margin)
    // Centres lie at eye + (2i + 1 - w) p / 2: odd multiples of p / 2 for even w, so an eye at
    // a multiple of p plus p / 2 puts them on multiples of p (phase 0).
    const bool on_lattice = phase == 0.0;
    const double shift = (w % 2 == 0) == on_lattice ? 0.5 * p : 0.0;
    View v;
    v.width = v.height = w;
    v.projection = Projection::orthographic;
    v.ortho_height = p * w;
    v.eye[b] = std::round(mid[b] / p) * p + shift;
    v.eye[c] = std::round(mid[c] / p) * p + shift;
    v.eye[axis] = std::round(mid[axis] / p) * p;
    int de = 0;
    std::frexp(4 * std::fmax(box.diagonal(), p), &de);
    v.target = v.eye;
    v.target[axis] += sign * std::ldexp(1.0, de); // f = sign e_axis exactly
    v.up = Vec3{};
    v.up[c] = 1; // r = -sign e_b and u = e_c exactly
    return v;
}

} // namespace vo::campaign
