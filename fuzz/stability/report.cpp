#include "stability/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace vo::stability {

namespace {

std::string num(double v, const char* fmt = "%.3g") {
    if (std::isnan(v)) return "-";
    char buf[48];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}
std::string num(int64_t v) {
    return std::to_string(v);
}
std::string num(uint64_t v) {
    return std::to_string(v);
}

// A plain text table: columns padded to their widest cell, numbers right-aligned.
struct TextTable {
    std::vector<std::string> head;
    std::vector<std::vector<std::string>> rows;
    std::string str() const {
        std::vector<std::size_t> w(head.size());
        for (std::size_t k = 0; k < head.size(); ++k) w[k] = head[k].size();
        for (const auto& r : rows)
            for (std::size_t k = 0; k < r.size() && k < w.size(); ++k)
                w[k] = std::max(w[k], r[k].size());
        std::ostringstream s;
        auto line = [&](const std::vector<std::string>& r) {
            for (std::size_t k = 0; k < r.size(); ++k) {
                bool left = k < 3;
                std::string pad(w[k] - r[k].size(), ' ');
                s << (k ? "  " : "  ") << (left ? r[k] + pad : pad + r[k]);
            }
            s << "\n";
        };
        line(head);
        for (const auto& r : rows) line(r);
        return s.str();
    }
};

std::string variant_text(const VariantResult& v) {
    return num(v.violating_pixels) + " / " + num(v.image_max_abs) + " / " + num(v.sort_uncertain) +
           "+" + num(v.render_uncertain);
}

std::string verdict_text(const OrderCase& c, bool exact) {
    const VariantResult& v = exact ? c.exact : c.floats;
    std::ostringstream s;
    s << to_string(c.verdict(exact));
    if (c.verdict(exact) == Verdict::cyclic) s << ' ' << v.witnesses_verified << '/' << v.witnesses;
    if (!v.error.empty()) s << ": " << v.error.substr(0, 60);
    return s.str();
}

std::string order_table(const std::vector<OrderCase>& cases) {
    TextTable t{{"group", "case", "parameter", "cells", "px hit",
                 "exact: viol / img err / fallbacks", "verdict",
                 "float-only: viol / img err / uncertain", "verdict", "vs base", "ms exact",
                 "ms float"},
                {}};
    for (const OrderCase& c : cases) {
        std::string base = std::isnan(c.base_image_diff)
                               ? "-"
                               : num(c.base_image_diff) + (c.base_order_same == 1 ? " =" : " ~");
        t.rows.push_back({c.group, c.name, c.param, num(c.cells), num(c.covered),
                          variant_text(c.exact), verdict_text(c, true), variant_text(c.floats),
                          verdict_text(c, false), base,
                          num(1e3 * (c.oracle_seconds + c.exact.seconds), "%.1f"),
                          num(1e3 * c.floats.seconds, "%.1f")});
    }
    return t.str();
}

std::string integration_table(const std::vector<IntegrationCase>& cases) {
    TextTable t{{"group", "case", "parameter", "depth", "ours rel err", "naive rel err", "ours ns",
                 "naive ns"},
                {}};
    for (const IntegrationCase& c : cases)
        t.rows.push_back({c.group, c.name, c.param, num(c.optical_depth),
                          c.ours_finite ? num(c.ours_rel_error) : "NaN/Inf",
                          c.naive_finite ? num(c.naive_rel_error) : "NaN/Inf",
                          num(c.ours_ns, "%.0f"), num(c.naive_ns, "%.0f")});
    return t.str();
}

// The nonzero counters by predicate kind.
void write_kinds(JsonWriter& w, const char* key, const ExactStats& st) {
    w.key(key).begin_object();
    for (int k = 0; k < kPredicateKinds; ++k)
        if (st.uncertain[static_cast<std::size_t>(k)] > 0)
            w.field(to_string(static_cast<PredicateKind>(k)),
                    st.uncertain[static_cast<std::size_t>(k)]);
    w.end_object();
}

void write_variant(JsonWriter& w, const VariantResult& v) {
    w.begin_object().field("error", v.error).field("violating_pixels", v.violating_pixels);
    w.field("violating_pairs", v.violating_pairs).field("image_max_abs", v.image_max_abs);
    w.field("image_pixels_over_1e-5", v.image_over_1e5)
        .field("image_pixels_differing", v.image_differing);
    w.field("image_finite", v.image_finite).field("sort_uncertain", v.sort_uncertain);
    w.field("render_uncertain", v.render_uncertain);
    write_kinds(w, "sort_by_kind", v.sort_stats);
    write_kinds(w, "render_by_kind", v.render_stats);
    w.field("cyclic_components", v.cyclic_components);
    w.field("witnesses", v.witnesses).field("witnesses_verified", v.witnesses_verified);
    w.field("broken_relations", v.broken_relations).field("seconds", v.seconds).end_object();
}

void write_case(JsonWriter& w, const OrderCase& c) {
    w.begin_object().field("group", c.group).field("case", c.name).field("parameter", c.param);
    w.field("cells", c.cells).field("pixels", c.pixels).field("covered", c.covered);
    w.field("oracle_cyclic", c.oracle_cyclic).field("expect_cyclic", c.expect_cyclic);
    w.field("oracle_uncertain", c.oracle_uncertain).field("oracle_seconds", c.oracle_seconds);
    w.key("exact");
    write_variant(w, c.exact);
    w.field("exact_verdict", to_string(c.verdict(true)));
    w.key("float_only");
    write_variant(w, c.floats);
    w.field("float_only_verdict", to_string(c.verdict(false)));
    w.key("base_image_diff");
    std::isnan(c.base_image_diff) ? w.null() : w.value(c.base_image_diff);
    w.key("base_order_same");
    c.base_order_same < 0 ? w.null() : w.value(c.base_order_same == 1);
    w.end_object();
}

// A finite number or null (JSON has no infinities).
void finite_or_null(JsonWriter& w, const char* key, double v) {
    w.key(key);
    std::isfinite(v) ? w.value(v) : w.null();
}

} // namespace

std::string format_text(const Report& r, const std::vector<Check>& checks) {
    std::ostringstream s;
    const int size = r.options.quick ? 32 : r.options.image;
    const std::string px = std::to_string(size) + "x" + std::to_string(size);
    s << "visorder stability" << (r.options.quick ? " --quick" : "")
      << ": SXMPVO + renderer, exact vs float-only "
      << "(the same code with the exact fallback off), against the exact oracle; images " << px
      << "\n"
      << "columns: viol = pixels with order violations, img err = max |render - oracle image|, "
         "fallbacks = filter "
         "failures decided exactly (sort+render; float-only: decided by the float sign), vs base = "
         "max |image - "
         "group's base image| (= same order)\n";
    if (!r.geometry.empty()) s << "\ngeometry\n" << order_table(r.geometry);
    if (!r.views.empty()) s << "\nviews\n" << order_table(r.views);
    if (!r.integration.empty())
        s << "\nintegration (relative error against the 50-digit reference, max over r, g, b, a; "
             "naive = "
             "textbook formulas in double)\n"
          << integration_table(r.integration);
    s << "\nchecks\n";
    for (const Check& k : checks)
        s << "  " << (k.ok ? "[ok]   " : (k.required ? "[FAIL] " : "[none] ")) << k.name << ": "
          << k.detail << "\n";
    s << "  " << (all_required_ok(checks) ? "PASS" : "FAIL") << " (" << num(r.seconds, "%.1f")
      << " s)\n";
    return s.str();
}

void write_json(JsonWriter& w, const Report& r, const std::vector<Check>& checks) {
    w.begin_object().field("ok", all_required_ok(checks));
    w.key("options")
        .begin_object()
        .field("quick", r.options.quick)
        .field("threads", r.options.threads);
    w.field("isolate", r.options.isolate)
        .field("image", r.options.quick ? 32 : r.options.image)
        .end_object();
    for (auto [name, cases] : {std::pair{"geometry", &r.geometry}, {"views", &r.views}}) {
        w.key(name).begin_array();
        for (const OrderCase& c : *cases) write_case(w, c);
        w.end_array();
    }
    w.key("integration").begin_array();
    for (const IntegrationCase& c : r.integration) {
        w.begin_object().field("group", c.group).field("case", c.name).field("parameter", c.param);
        finite_or_null(w, "optical_depth", c.optical_depth);
        finite_or_null(w, "ours_rel_error", c.ours_rel_error);
        finite_or_null(w, "naive_rel_error", c.naive_rel_error);
        w.field("ours_finite", c.ours_finite).field("naive_finite", c.naive_finite);
        w.field("ours_ns", c.ours_ns).field("naive_ns", c.naive_ns).end_object();
    }
    w.end_array().key("checks").begin_array();
    for (const Check& k : checks)
        w.begin_object()
            .field("name", k.name)
            .field("required", k.required)
            .field("ok", k.ok)
            .field("detail", k.detail)
            .end_object();
    w.end_array().field("seconds", r.seconds).end_object();
}

std::string format_csv(const std::vector<OrderCase>& cases) {
    std::ostringstream s;
    s << "sweep,group,case,parameter,cells,covered,oracle_cyclic,expect_cyclic";
    for (const char* v : {"exact", "float"})
        for (const char* f : {"violations", "img_max_abs", "img_differing", "sort_uncertain",
                              "render_uncertain", "cycles", "verdict", "seconds", "error"})
            s << "," << v << "_" << f;
    s << ",base_image_diff,base_order_same\n";
    auto quoted = [](const std::string& x) {
        std::string q = "\"";
        for (char ch : x) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        return q + "\"";
    };
    for (const OrderCase& c : cases) {
        s << c.sweep << "," << c.group << "," << quoted(c.name) << "," << quoted(c.param) << ","
          << c.cells << "," << c.covered << "," << c.oracle_cyclic << "," << c.expect_cyclic;
        for (bool exact : {true, false}) {
            const VariantResult& v = exact ? c.exact : c.floats;
            s << "," << v.violating_pixels << "," << num(v.image_max_abs, "%.9g") << ","
              << v.image_differing << "," << v.sort_uncertain << "," << v.render_uncertain << ","
              << v.cyclic_components << "," << to_string(c.verdict(exact)) << ","
              << num(v.seconds, "%.6f") << "," << quoted(v.error);
        }
        s << "," << num(c.base_image_diff, "%.9g") << "," << c.base_order_same << "\n";
    }
    return s.str();
}

std::string format_csv(const std::vector<IntegrationCase>& cases) {
    std::ostringstream s;
    s << "group,case,parameter,optical_depth,ours_rel_error,naive_rel_error,ours_finite,naive_"
         "finite,ours_ns,naive_ns\n";
    for (const IntegrationCase& c : cases)
        s << c.group << ",\"" << c.name << "\",\"" << c.param << "\","
          << num(c.optical_depth, "%.17g") << "," << num(c.ours_rel_error, "%.6g") << ","
          << num(c.naive_rel_error, "%.6g") << "," << c.ours_finite << "," << c.naive_finite << ","
          << num(c.ours_ns, "%.1f") << "," << num(c.naive_ns, "%.1f") << "\n";
    return s.str();
}

} // namespace vo::stability
