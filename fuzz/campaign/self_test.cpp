#include "campaign/self_test.h"

#include "campaign/campaign.h"
#include "campaign/order_source.h"
#include "core/error.h"
#include "core/timer.h"

#include <algorithm>
#include <cstdio>

namespace vo::campaign {

namespace {

std::vector<MutantInfo> selected(const SelfTestOptions& opt) {
    std::vector<MutantInfo> out{{"sxmpvo", "control", "the real sorter"}};
    for (const MutantInfo& m : mutants()) {
        bool want = opt.mutants.empty() || m.name == "mutant-none" ||
                    std::find(opt.mutants.begin(), opt.mutants.end(), m.name) != opt.mutants.end();
        if (want) out.push_back(m);
    }
    for (const std::string& n : opt.mutants)
        if (!is_mutant(n))
            throw UsageError("self-test: unknown mutant '" + n + "' (mutants: " + [] {
                std::string s;
                for (const std::string& m : mutant_names()) s += (s.empty() ? "" : ", ") + m;
                return s;
            }() + ")");
    return out;
}

MutantResult run_one(const SelfTestOptions& opt, const MutantInfo& m) {
    MutantResult res;
    res.info = m;
    res.control = m.bug_class == "control";
    CampaignConfig c = opt.base;
    c.sorter = m.name, c.order_cmd.clear(), c.shard = 0, c.shards = 1;
    RunOptions ro;
    ro.out_dir = opt.out_dir + "/" + m.name;
    ro.seconds = opt.seconds, ro.cases = opt.cases, ro.workers = opt.workers;
    ro.shrink = false, ro.stop_at_first_failure = true;
    const std::string name = m.name;
    CampaignResult r = run_campaign(c, ro, [name](unsigned) { return make_sorter_source(name); });
    res.cases = r.ran, res.wall = r.summary.wall_seconds, res.bound_use = r.summary.bound_use;
    res.killed = r.first_failure_index >= 0;
    res.index = r.first_failure_index, res.seconds = r.first_failure_seconds;
    for (const CaseRecord& rec : r.records)
        if (rec.index == res.index) res.kind = rec.kind, res.message = rec.message;
    return res;
}

std::string fixed(double v, int d) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", d, v);
    return b;
}

std::string pad(std::string s, std::size_t w) {
    if (s.size() < w) s.resize(w, ' ');
    return s;
}

} // namespace

SelfTestReport run_self_test(const SelfTestOptions& opt,
                             const std::function<void(const MutantResult&)>& on_row) {
    opt.base.validate();
    if (!(opt.seconds > 0) && opt.cases < 1)
        throw UsageError("self-test: give each mutant a budget (seconds or cases)");
    SelfTestReport rep;
    Stopwatch clock;
    const double cpu0 = process_and_children_cpu_seconds();
    std::vector<double> kill_times;
    for (const MutantInfo& m : selected(opt)) {
        MutantResult r = run_one(opt, m);
        if (r.control) {
            rep.controls_clean = rep.controls_clean && !r.killed;
            if (r.info.name == "sxmpvo") rep.control_bound_use = r.bound_use;
        } else {
            ++rep.mutants;
            if (r.killed) ++rep.killed, kill_times.push_back(r.seconds);
        }
        if (on_row) on_row(r);
        rep.rows.push_back(std::move(r));
    }
    if (!kill_times.empty()) {
        std::sort(kill_times.begin(), kill_times.end());
        const std::size_t n = kill_times.size();
        rep.median_seconds =
            n % 2 ? kill_times[n / 2] : 0.5 * (kill_times[n / 2 - 1] + kill_times[n / 2]);
    }
    rep.wall = clock.seconds(), rep.cpu = process_and_children_cpu_seconds() - cpu0;
    return rep;
}

std::string self_test_row(const MutantResult& m) {
    std::string verdict =
        m.control ? (m.killed ? "FALSE ALARM" : "clean") : (m.killed ? "killed" : "SURVIVED");
    std::string s = "  " + pad(m.info.name, 26) + pad(m.info.bug_class, 33) + pad(verdict, 12);
    if (m.killed)
        s += pad(to_string(m.kind), 18) + pad(fixed(m.seconds, 2) + " s", 9) + "case " +
             std::to_string(m.index);
    else
        s += pad("-", 18) + pad("-", 9) + std::to_string(m.cases) + " cases in " +
             fixed(m.wall, 1) + " s";
    return s;
}

std::string self_test_text(const SelfTestReport& r, const SelfTestOptions& opt) {
    std::string budget = opt.cases > 0 ? std::to_string(opt.cases) + " cases" : "";
    if (opt.seconds > 0) budget += (budget.empty() ? "" : " or ") + fixed(opt.seconds, 1) + " s";
    std::string s = "self-test: " + std::to_string(r.mutants) + " mutants, " + budget +
                    " each at most, " + std::to_string(opt.workers) + " workers, seed " +
                    std::to_string(opt.base.seed) + "\n";
    s += "  " + pad("mutant", 26) + pad("class", 33) + pad("verdict", 12) +
         pad("failure kind", 18) + pad("time", 9) + "first failing case\n";
    for (const MutantResult& m : r.rows) s += self_test_row(m) + "\n";
    s += "mutation score " + std::to_string(r.killed) + "/" + std::to_string(r.mutants) + " (" +
         fixed(100 * r.score(), 0) + "%), median time to kill " +
         (r.median_seconds >= 0 ? fixed(r.median_seconds, 2) + " s" : std::string("-")) +
         "; controls " + (r.controls_clean ? "clean" : "FAILED (a false alarm)") + "; " +
         fixed(r.wall, 1) + " s wall, " + fixed(r.cpu, 1) + " s CPU\n";
    if (!r.control_bound_use.empty()) {
        std::string seen, line;
        for (const auto& [k, v] : bound_use_by_share(r.control_bound_use)) {
            line += " " + k + " " + fixed(v, 3);
            if (v > 0.25) seen += (seen.empty() ? "" : ", ") + k;
        }
        s += "bound use of sxmpvo's audited cases (largest error as a share of its bound):" + line +
             "; a bound 4x too small can show only where it exceeds 0.25: " +
             (seen.empty() ? std::string("none") : seen) + "\n";
    }
    return s;
}

void write_self_test_json(JsonWriter& w, const SelfTestReport& r, const SelfTestOptions& opt) {
    w.begin_object().field("seconds_per_mutant", opt.seconds).field("cases_per_mutant", opt.cases);
    w.field("workers", opt.workers);
    w.key("campaign");
    write_config(w, opt.base);
    w.key("mutants").begin_array();
    for (const MutantResult& m : r.rows) {
        w.begin_object().field("name", m.info.name).field("class", m.info.bug_class);
        w.field("description", m.info.description).field("control", m.control);
        w.field("killed", m.killed).field("kind", to_string(m.kind)).field("message", m.message);
        w.field("seconds", m.seconds).field("case", m.index).field("cases", m.cases);
        w.field("wall_seconds", m.wall).end_object();
    }
    w.end_array().field("mutation_score", r.score()).field("killed", r.killed);
    w.field("total", r.mutants).field("median_seconds_to_kill", r.median_seconds);
    w.field("controls_clean", r.controls_clean).field("passed", r.passed());
    w.key("control_bound_use").begin_object();
    for (const auto& [k, v] : r.control_bound_use) w.field(k, v);
    w.end_object();
    w.field("wall_seconds", r.wall).field("cpu_seconds", r.cpu).end_object();
}

} // namespace vo::campaign
