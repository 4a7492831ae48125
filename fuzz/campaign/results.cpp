#include "campaign/results.h"

#include "campaign/files.h"
#include "core/error.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>
#include <sstream>
#include <tuple>

namespace vo::campaign {

namespace {

void write_times(JsonWriter& w, const CaseTimes& t) {
    w.begin_object()
        .field("generate", t.generate)
        .field("topology", t.topology)
        .field("sort", t.sort);
    w.field("oracle_build", t.oracle_build).field("trace", t.trace).field("check", t.check);
    w.field("render", t.render).field("shrink", t.shrink).end_object();
}

double num(const Json& j, const char* key, const std::string& src) {
    const Json* m = j.find(key);
    if (!m || !m->is_number()) throw InputError(src, key, "missing or not a number");
    return m->as_number();
}
const std::string& str(const Json& j, const char* key, const std::string& src) {
    const Json* m = j.find(key);
    if (!m || !m->is_string()) throw InputError(src, key, "missing or not a string");
    return m->as_string();
}
bool flag(const Json& j, const char* key, const std::string& src) {
    const Json* m = j.find(key);
    if (!m || !m->is_bool()) throw InputError(src, key, "missing or not a boolean");
    return m->as_bool();
}

CaseTimes times_from_json(const Json& j, const std::string& src) {
    if (!j.is_object()) throw InputError(src, "times", "not an object");
    CaseTimes t;
    t.generate = num(j, "generate", src), t.topology = num(j, "topology", src),
    t.sort = num(j, "sort", src);
    t.oracle_build = num(j, "oracle_build", src), t.trace = num(j, "trace", src),
    t.check = num(j, "check", src);
    t.render = num(j, "render", src), t.shrink = num(j, "shrink", src);
    return t;
}

template <typename Parse>
auto enum_of(const std::string& text, const std::string& src, const char* key, Parse parse) {
    try {
        return parse(text);
    } catch (const UsageError& e) {
        throw InputError(src, key, e.what());
    }
}

} // namespace

void fill_record(CaseRecord& r, const CaseCheck& c) {
    r.outcome = c.outcome, r.kind = c.kind, r.message = c.message, r.cells = c.cells;
    r.covered_pixels = c.covered_pixels, r.violating_pixels = c.violating_pixels;
    r.reported_cyclic = c.reported_cyclic, r.oracle_cyclic = c.oracle_cyclic;
    r.cycles = c.cycles, r.cycles_verified = c.cycles_verified, r.claim = c.claim;
    r.images = c.images, r.image_max_abs = c.image_max_abs, r.image_differing = c.image_differing;
    r.image_resolved = c.image_resolved;
    r.rays = c.rays, r.pix_anomalies = c.pix_anomalies;
    r.violations_outside = c.violations_outside, r.audited = c.audited;
    r.audited_decisions = c.audited_decisions, r.disagreements = c.disagreements;
    r.bound_use = c.bound_use;
    CaseTimes t = c.times;
    t.generate = r.times.generate, t.shrink = r.times.shrink;
    r.times = t;
}

std::string record_line(const CaseRecord& r) {
    JsonWriter w(false);
    w.begin_object().field("index", r.index).field("family", r.family).key("params").begin_object();
    for (const auto& [k, v] : r.params) w.field(k, v);
    w.end_object()
        .field("family_seed", std::to_string(r.family_seed))
        .field("cell_budget", r.cell_budget);
    w.field("view_name", r.view_name).key("view");
    if (r.view_name.empty())
        w.null(); // no case (skipped): no view
    else
        write_view(w, r.view);
    w.field("outcome", to_string(r.outcome))
        .field("kind", to_string(r.kind))
        .field("message", r.message);
    w.field("cells", r.cells)
        .field("covered_pixels", r.covered_pixels)
        .field("violating_pixels", r.violating_pixels);
    w.field("reported_cyclic", r.reported_cyclic).field("oracle_cyclic", r.oracle_cyclic);
    w.field("cycles", r.cycles)
        .field("cycles_verified", r.cycles_verified)
        .field("pix_anomalies", r.pix_anomalies)
        .field("violations_outside", r.violations_outside)
        .field("claim", to_string(r.claim));
    w.field("audited", r.audited)
        .field("audited_decisions", r.audited_decisions)
        .field("disagreements", r.disagreements);
    if (!r.bound_use.empty()) {
        w.key("bound_use").begin_object();
        for (const auto& [k, v] : r.bound_use) w.field(k, v);
        w.end_object();
    }
    w.field("images", r.images)
        .field("image_max_abs", r.image_max_abs)
        .field("image_differing", r.image_differing)
        .field("image_resolved", r.image_resolved);
    w.field("rays", r.rays).key("times");
    write_times(w, r.times);
    w.field("seconds", r.seconds)
        .field("crash_phase", r.crash_phase)
        .field("repro", r.repro)
        .field("repro_cells", r.repro_cells)
        .end_object();
    return w.str();
}

std::string start_line(int64_t index) {
    return "{\"start\":" + std::to_string(index) + "}";
}

std::string crash_line(int64_t index, const char* signal_name, const char* phase,
                       const char* detail) {
    JsonWriter w(false);
    w.begin_object().field("index", index).field("crash", signal_name).field("phase", phase);
    w.field("detail", detail).end_object();
    return w.str();
}

CaseRecord record_from_json(const Json& j, const std::string& src) {
    if (!j.is_object()) throw InputError(src, "", "a line is not an object");
    CaseRecord r;
    r.index = static_cast<int64_t>(num(j, "index", src));
    if (const Json* crash = j.find("crash")) {
        const Json* phase = j.find("phase");
        r.outcome = Outcome::fail, r.kind = FailureKind::crash;
        r.crash_phase = phase && phase->is_string() ? phase->as_string() : "";
        const Json* detail = j.find("detail");
        r.message = "the process died of " +
                    (crash->is_string() ? crash->as_string() : "a signal") + " during this case (" +
                    (r.crash_phase.empty() ? "?" : r.crash_phase) + ")";
        if (detail && detail->is_string() && !detail->as_string().empty())
            r.message += ": " + detail->as_string();
        return r;
    }
    r.family = str(j, "family", src);
    const Json* params = j.find("params");
    if (!params || !params->is_object())
        throw InputError(src, "params", "missing or not an object");
    for (const auto& [k, v] : params->as_object()) r.params[k] = v.is_string() ? v.as_string() : "";
    const std::string& seed = str(j, "family_seed", src);
    std::from_chars(seed.data(), seed.data() + seed.size(), r.family_seed);
    r.cell_budget = static_cast<int64_t>(num(j, "cell_budget", src));
    r.view_name = str(j, "view_name", src);
    const Json* view = j.find("view");
    if (!view) throw InputError(src, "view", "missing");
    if (!view->is_null()) r.view = view_from_json(*view, src);
    r.outcome = enum_of(str(j, "outcome", src), src, "outcome", parse_outcome);
    r.kind = enum_of(str(j, "kind", src), src, "kind", parse_failure_kind);
    r.claim = enum_of(str(j, "claim", src), src, "claim", parse_truth_kind);
    r.message = str(j, "message", src);
    r.cells = static_cast<int64_t>(num(j, "cells", src));
    r.covered_pixels = static_cast<int64_t>(num(j, "covered_pixels", src));
    r.violating_pixels = static_cast<int64_t>(num(j, "violating_pixels", src));
    r.reported_cyclic = flag(j, "reported_cyclic", src),
    r.oracle_cyclic = flag(j, "oracle_cyclic", src);
    r.cycles = static_cast<int>(num(j, "cycles", src)),
    r.cycles_verified = static_cast<int>(num(j, "cycles_verified", src));
    r.pix_anomalies = static_cast<int64_t>(num(j, "pix_anomalies", src));
    if (j.find("audited")) { // records from before the audit lack these
        r.violations_outside = static_cast<int64_t>(num(j, "violations_outside", src));
        r.audited = flag(j, "audited", src);
        r.audited_decisions = static_cast<uint64_t>(num(j, "audited_decisions", src));
        r.disagreements = static_cast<uint64_t>(num(j, "disagreements", src));
    }
    if (const Json* use = j.find("bound_use")) { // newer records, audited cases only
        if (!use->is_object()) throw InputError(src, "bound_use", "not an object");
        for (const auto& [k, v] : use->as_object()) {
            if (!v.is_number()) throw InputError(src, "bound_use." + k, "not a number");
            r.bound_use[k] = v.as_number();
        }
    }
    r.images = flag(j, "images", src), r.image_max_abs = num(j, "image_max_abs", src);
    r.image_differing = static_cast<int64_t>(num(j, "image_differing", src));
    if (j.find("image_resolved")) r.image_resolved = flag(j, "image_resolved", src); // newer
    r.rays = static_cast<uint64_t>(num(j, "rays", src));
    const Json* times = j.find("times");
    if (!times) throw InputError(src, "times", "missing");
    r.times = times_from_json(*times, src);
    r.seconds = num(j, "seconds", src);
    r.repro = str(j, "repro", src),
    r.repro_cells = static_cast<int64_t>(num(j, "repro_cells", src));
    if (const Json* phase = j.find("crash_phase"); phase && phase->is_string())
        r.crash_phase = phase->as_string();
    return r;
}

ResultsFile read_results(const std::string& path) {
    ResultsFile out;
    if (!file_exists(path)) return out;
    const std::string text = read_text(path);
    const bool cut_tail = !text.empty() && text.back() != '\n';
    std::istringstream in(text);
    std::map<int64_t, CaseRecord> by_index;
    std::set<int64_t> started;
    std::string line;
    for (int64_t n = 1; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        std::string where = path + ":" + std::to_string(n);
        const bool last = cut_tail && in.peek() == std::char_traits<char>::eof();
        try {
            Json j = Json::parse(line, where);
            if (const Json* s = j.find("start"); s && s->is_number()) {
                started.insert(static_cast<int64_t>(s->as_number()));
                continue;
            }
            CaseRecord r = record_from_json(j, where);
            by_index[r.index] = std::move(r);
        } catch (const InputError&) {
            if (last)
                out.partial_tail = true;
            else
                ++out.bad_lines;
        }
    }
    for (auto& [k, r] : by_index) out.records.push_back(std::move(r));
    for (int64_t k : started)
        if (!by_index.count(k)) out.unfinished.push_back(k);
    return out;
}

std::vector<FailureSignature> failure_signatures(const std::vector<CaseRecord>& records) {
    using Key = std::tuple<std::string, int, int64_t>;
    std::map<Key, FailureSignature> by_key;
    for (const CaseRecord& r : records) {
        if (r.outcome != Outcome::fail) continue;
        const int64_t cells = r.repro.empty() || r.repro_cells <= 0 ? r.cells : r.repro_cells;
        FailureSignature& s = by_key[Key{r.family, static_cast<int>(r.kind), cells}];
        if (s.cases.empty()) s.family = r.family, s.kind = r.kind, s.shrunk_cells = cells;
        if (s.cases.empty()) s.message = r.message;
        s.cases.push_back(r.index);
        if (!r.repro.empty()) s.reproducers.push_back(r.repro);
    }
    std::vector<FailureSignature> out;
    for (auto& [k, s] : by_key) out.push_back(std::move(s));
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& a, const auto& b) { return a.cases.size() > b.cases.size(); });
    return out;
}

std::vector<std::pair<std::string, double>>
bound_use_by_share(const std::map<std::string, double>& use) {
    std::vector<std::pair<std::string, double>> v(use.begin(), use.end());
    std::stable_sort(v.begin(), v.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    return v;
}

Summary summarize(const std::vector<CaseRecord>& records) {
    Summary s;
    for (const CaseRecord& r : records) {
        ++s.cases;
        FamilyCounts& f = s.families[r.family.empty() ? "(unknown)" : r.family];
        ++f.cases, f.cells += r.cells;
        switch (r.outcome) {
        case Outcome::pass:
            ++s.pass, ++f.pass;
            break;
        case Outcome::cyclic:
            ++s.cyclic, ++f.cyclic;
            break;
        case Outcome::fail:
            ++s.fail, ++f.fail, ++s.failures[to_string(r.kind)];
            break;
        case Outcome::skip:
            ++s.skip, ++f.skip;
            break;
        }
        s.audited += r.audited ? 1 : 0, s.audited_decisions += r.audited_decisions;
        for (const auto& [k, v] : r.bound_use) s.bound_use[k] = std::max(s.bound_use[k], v);
        s.images += r.images ? 1 : 0, s.images_resolved += r.image_resolved ? 1 : 0;
        std::string view = r.view_name.substr(0, r.view_name.find(':'));
        ++s.views[view.empty() ? "(none)" : view];
        s.times += r.times, s.case_seconds += r.seconds, s.rays += r.rays, s.cells += r.cells;
    }
    s.signatures = failure_signatures(records);
    return s;
}

namespace {

void write_signatures(JsonWriter& w, const std::vector<FailureSignature>& sigs) {
    w.key("signatures").begin_array();
    for (const FailureSignature& g : sigs) {
        w.begin_object().field("family", g.family).field("kind", to_string(g.kind));
        w.field("shrunk_cells", g.shrunk_cells)
            .field("count", static_cast<int64_t>(g.cases.size()));
        w.key("cases").begin_array();
        for (int64_t k : g.cases) w.value(k);
        w.end_array().key("reproducers").begin_array();
        for (const std::string& d : g.reproducers) w.value(d);
        w.end_array().field("message", g.message).end_object();
    }
    w.end_array();
}

} // namespace

void write_summary_json(JsonWriter& w, const Summary& s, const CampaignConfig& c) {
    w.begin_object();
    write_summary_members(w, s, c);
    w.end_object();
}

void write_summary_members(JsonWriter& w, const Summary& s, const CampaignConfig& c) {
    w.key("campaign");
    write_config(w, c);
    w.field("cases", s.cases)
        .field("pass", s.pass)
        .field("cyclic", s.cyclic)
        .field("fail", s.fail)
        .field("skip", s.skip)
        .field("audited", s.audited)
        .field("audited_decisions", s.audited_decisions)
        .field("images", s.images)
        .field("images_resolved", s.images_resolved);
    w.key("bound_use").begin_object();
    for (const auto& [k, v] : s.bound_use) w.field(k, v);
    w.end_object().key("failures").begin_object();
    for (const auto& [k, n] : s.failures) w.field(k, n);
    w.end_object().key("families").begin_object();
    for (const auto& [name, f] : s.families) {
        w.key(name)
            .begin_object()
            .field("cases", f.cases)
            .field("pass", f.pass)
            .field("cyclic", f.cyclic);
        w.field("fail", f.fail).field("skip", f.skip).field("cells", f.cells).end_object();
    }
    w.end_object().key("views").begin_object();
    for (const auto& [k, n] : s.views) w.field(k, n);
    w.end_object().field("wall_seconds", s.wall_seconds).field("cpu_seconds", s.cpu_seconds);
    w.field("workers", s.workers).field("cases_per_second", s.cases_per_second());
    w.field("case_seconds", s.case_seconds).field("rays", s.rays).field("cells", s.cells);
    w.field("rays_per_trace_second",
            s.times.trace > 0 ? static_cast<double>(s.rays) / s.times.trace : 0.0);
    w.key("stage_seconds");
    write_times(w, s.times);
    write_signatures(w, s.signatures);
}

namespace {

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string padded(const std::string& s, std::size_t width, bool right = true) {
    if (s.size() >= width) return s;
    return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

} // namespace

std::string summary_text(const Summary& s, const CampaignConfig& c) {
    std::ostringstream o;
    o << "campaign: " << s.cases << " cases (" << c.order_label() << "), "
      << fixed(s.wall_seconds, 1) << " s wall, " << fixed(s.cpu_seconds, 1) << " s CPU, "
      << fixed(s.cases_per_second(), 1) << " cases/s on " << s.workers << " workers\n";
    o << "outcomes: " << s.pass << " pass, " << s.cyclic << " cyclic, " << s.fail << " fail, "
      << s.skip << " skip; " << s.audited << " audited (" << s.audited_decisions
      << " float decisions re-decided exactly)\n";
    if (!s.bound_use.empty()) {
        o << "audit: largest error seen, as a share of its bound:";
        for (const auto& [k, v] : bound_use_by_share(s.bound_use))
            o << " " << k << " " << fixed(v, 3);
        o << "\n";
    }
    if (s.images > 0)
        o << "images: " << s.images << " compared with the oracle's, " << s.images_resolved
          << " of them cyclic views rendered from the resolved order\n";
    o << "failures:";
    if (s.failures.empty()) o << " none";
    for (const auto& [k, n] : s.failures) o << " " << k << " " << n;
    o << "\n"
      << padded("family", 14, false) << padded("cases", 7) << padded("pass", 7)
      << padded("cyclic", 7) << padded("fail", 6) << padded("skip", 6) << padded("cells", 10)
      << "\n";
    for (const auto& [name, f] : s.families)
        o << "  " << padded(name, 12, false) << padded(std::to_string(f.cases), 7)
          << padded(std::to_string(f.pass), 7) << padded(std::to_string(f.cyclic), 7)
          << padded(std::to_string(f.fail), 6) << padded(std::to_string(f.skip), 6)
          << padded(std::to_string(f.cells), 10) << "\n";
    o << "views:";
    for (const auto& [k, n] : s.views) o << " " << k << " " << n;
    const CaseTimes& t = s.times;
    o << "\nstage seconds (summed over cases): generate " << fixed(t.generate, 2) << ", topology "
      << fixed(t.topology, 2) << ", sort " << fixed(t.sort, 2) << ", oracle build "
      << fixed(t.oracle_build, 2) << ", trace " << fixed(t.trace, 2) << ", check "
      << fixed(t.check, 2) << ", render " << fixed(t.render, 2) << ", shrink " << fixed(t.shrink, 2)
      << "\n";
    o << "oracle: " << s.rays << " rays, "
      << fixed(t.trace > 0 ? static_cast<double>(s.rays) / t.trace : 0, 0)
      << " rays per trace second\n";
    o << signatures_text(s.signatures);
    return o.str();
}

std::string signatures_text(const std::vector<FailureSignature>& sigs, std::size_t max_listed) {
    if (sigs.empty()) return "";
    std::ostringstream o;
    o << "failure signatures (family, kind, shrunk cells): " << sigs.size() << "\n";
    for (const FailureSignature& g : sigs) {
        o << "  " << (g.family.empty() ? "(unknown)" : g.family) << " " << to_string(g.kind) << " "
          << g.shrunk_cells << " cells: " << g.cases.size() << " cases (";
        for (std::size_t k = 0; k < g.cases.size() && k < max_listed; ++k)
            o << (k ? " " : "") << g.cases[k];
        o << (g.cases.size() > max_listed ? " ...)" : ")") << ": " << g.message << "\n";
        for (std::size_t k = 0; k < g.reproducers.size() && k < max_listed; ++k)
            o << "      " << g.reproducers[k] << "\n";
        if (g.reproducers.size() > max_listed)
            o << "      and " << g.reproducers.size() - max_listed
              << " more reproducers (every one in the JSON summary)\n";
    }
    return o.str();
}

} // namespace vo::campaign
