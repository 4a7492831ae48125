// Verdicts of the order cases and the properties of the report (stability.h).
#include "stability/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace vo::stability {

const char* to_string(Verdict v) {
    switch (v) {
    case Verdict::pass:
        return "pass";
    case Verdict::cyclic:
        return "cyclic";
    case Verdict::violations:
        return "VIOLATIONS";
    case Verdict::image:
        return "IMAGE";
    case Verdict::false_cycle:
        return "FALSE-CYCLE";
    case Verdict::missed_cycle:
        return "MISSED-CYCLE";
    case Verdict::error:
        return "ERROR";
    }
    return "?";
}

Verdict OrderCase::verdict(bool exact_variant) const {
    const VariantResult& v = exact_variant ? exact : floats;
    if (!v.error.empty()) return Verdict::error;
    if (v.reported_cycle()) {
        bool verified = v.witnesses > 0 && v.witnesses_verified == v.witnesses;
        return verified && (oracle_cyclic || expect_cyclic) ? Verdict::cyclic
                                                            : Verdict::false_cycle;
    }
    if (oracle_cyclic) return Verdict::missed_cycle;
    if (v.violating_pixels > 0) return Verdict::violations;
    if (v.image_differing > 0 || !v.image_finite) return Verdict::image;
    return Verdict::pass;
}

namespace {

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

Check named_check(std::string name) {
    Check k;
    k.name = std::move(name);
    return k;
}

std::string label(const OrderCase& c) {
    return c.sweep + "/" + c.group + " " + c.name + " " + c.param;
}

// Every case of both order sweeps.
void for_each_case(const Report& r, const std::function<void(const OrderCase&)>& f) {
    for (const OrderCase& c : r.geometry) f(c);
    for (const OrderCase& c : r.views) f(c);
}

Check exact_cases(const Report& r) {
    Check k = named_check(
        "exact: every acyclic case passes (0 violations, image bit-identical to the oracle's)");
    int64_t n = 0, bad = 0;
    for_each_case(r, [&](const OrderCase& c) {
        if (c.expect_cyclic) return;
        ++n;
        if (c.verdict(true) == Verdict::pass) return;
        if (bad++ == 0)
            k.detail =
                "first: " + label(c) + ": " + to_string(c.verdict(true)) + " " + c.exact.error;
    });
    k.ok = bad == 0 && n > 0;
    k.detail = std::to_string(n - bad) + " of " + std::to_string(n) + " pass" +
               (bad ? "; " + k.detail : "");
    return k;
}

Check cyclic_cases(const Report& r) {
    Check k = named_check("exact: every cyclic view reported as cycles with verified evidence");
    int64_t n = 0, bad = 0;
    for_each_case(r, [&](const OrderCase& c) {
        if (!c.expect_cyclic) return;
        ++n;
        if (c.verdict(true) != Verdict::cyclic || !c.oracle_cyclic) ++bad;
    });
    k.ok = bad == 0 && n > 0;
    k.detail = std::to_string(n - bad) + " of " + std::to_string(n) +
               " cyclic views reported and verified";
    return k;
}

Check float_failures(const Report& r) {
    Check k = named_check("float-only: cases where plain floats go wrong (reported, not required)");
    k.required = false;
    std::map<std::string, int> by_group;
    int64_t n = 0, bad = 0;
    for_each_case(r, [&](const OrderCase& c) {
        ++n;
        Verdict v = c.verdict(false);
        if (v == Verdict::pass || (v == Verdict::cyclic && c.expect_cyclic)) return;
        ++bad, ++by_group[c.sweep + "/" + c.group + " " + to_string(v)];
    });
    k.ok = bad > 0;
    k.detail = std::to_string(bad) + " of " + std::to_string(n) + " fail";
    for (const auto& [g, cnt] : by_group) k.detail += "; " + g + " x" + std::to_string(cnt);
    return k;
}

Check integration(const Report& r) {
    Check k = named_check(
        "integrator: relative error <= 1e-9 against the 50-digit reference, no NaN or Inf");
    double worst = 0;
    std::string where;
    bool finite = true;
    for (const IntegrationCase& c : r.integration) {
        finite = finite && c.ours_finite;
        if (c.ours_rel_error > worst || std::isnan(c.ours_rel_error))
            worst = c.ours_rel_error, where = c.group + " " + c.name + " " + c.param;
    }
    k.ok = finite && worst <= 1e-9 && !r.integration.empty();
    k.detail = "largest " + num(worst) + (where.empty() ? "" : " (" + where + ")") +
               (finite ? "" : ", NOT FINITE");
    return k;
}

Check naive_integration(const Report& r) {
    Check k = named_check(
        "naive formulas: where 1 - exp(-x), erf and erfi in double go wrong (reported)");
    k.required = false;
    int64_t over = 0, nonfinite = 0;
    double worst = 0;
    for (const IntegrationCase& c : r.integration) {
        over += c.naive_rel_error > 1e-9 ? 1 : 0;
        nonfinite += c.naive_finite ? 0 : 1;
        if (c.naive_finite) worst = std::max(worst, c.naive_rel_error);
    }
    k.ok = over > 0;
    k.detail = std::to_string(over) + " of " + std::to_string(r.integration.size()) +
               " over 1e-9, " + std::to_string(nonfinite) + " NaN/Inf, largest finite error " +
               num(worst);
    return k;
}

// Images against the group's base: 0 for exact transforms of exactly transformed rays, at most
// one float ulp of 1 (2^-23) for the generic orthographic view, whose ray origins round.
Check invariance(const Report& r, const std::string& group, const std::string& what) {
    Check k = named_check("exact: images independent of the " + what);
    double exact_max = 0, rounded_max = 0;
    bool ok = true;
    int64_t n = 0;
    for (const OrderCase& c : r.geometry) {
        if (c.group != group || std::isnan(c.base_image_diff)) continue;
        ++n;
        const bool rounds = (group == "offset" && c.name == "orthographic") ||
                            (group == "scale" && c.name.rfind("pow10", 0) == 0);
        double& m = rounds ? rounded_max : exact_max;
        m = std::max(m, c.base_image_diff);
        if (!rounds)
            ok = ok && c.base_image_diff == 0 && c.base_order_same == 1;
        else if (group == "offset")
            ok = ok && c.base_image_diff <= 0x1.0p-23;
    }
    k.ok = ok && n > 0;
    k.detail =
        "max |image - base|: " + num(exact_max) + " where the transform is exact" +
        (group == "offset" ? " (perspective, lattice)" : " (powers of two)") + ", " +
        num(rounded_max) +
        (group == "offset" ? " for the orthographic view (ray origins round)"
                           : " for powers of ten") +
        (group == "offset" ? "; required: 0 / 2^-23" : "; required: 0 (powers of ten reported)");
    return k;
}

} // namespace

std::vector<Check> checks(const Report& r) {
    std::vector<Check> out;
    if (!r.geometry.empty() || !r.views.empty()) out.push_back(exact_cases(r));
    if (!r.views.empty()) out.push_back(cyclic_cases(r));
    auto has_group = [&](const char* g) {
        return std::any_of(r.geometry.begin(), r.geometry.end(),
                           [&](const OrderCase& c) { return c.group == g; });
    };
    if (has_group("offset")) out.push_back(invariance(r, "offset", "mesh's offset"));
    if (has_group("scale")) out.push_back(invariance(r, "scale", "mesh's scale"));
    if (!r.geometry.empty() || !r.views.empty()) out.push_back(float_failures(r));
    if (!r.integration.empty()) {
        out.push_back(integration(r));
        out.push_back(naive_integration(r));
    }
    return out;
}

bool all_required_ok(const std::vector<Check>& c) {
    return std::all_of(c.begin(), c.end(), [](const Check& k) { return !k.required || k.ok; });
}

} // namespace vo::stability
