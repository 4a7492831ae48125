#pragma once
// `visorder fuzz --self-test`: how strong a campaign setting is. A short campaign of that setting
// runs against each built-in mutant (mutants.h: every class of bug the sorter, the A-buffer, the
// cycle machinery or a float filter could have) and stops at its first failure; the controls
// (the mutants' unbroken reimplementation and the real sxmpvo) run the whole budget and must not
// fail. The score is the share of mutants killed; the median time to kill says how soon such a
// bug shows. docs/fuzz-campaigns.md, "Measuring a campaign setting".
#include "campaign/config.h"
#include "campaign/mutants.h"
#include "campaign/run_case.h"
#include "core/json.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace vo::campaign {

struct SelfTestOptions {
    CampaignConfig base; // the setting measured (its sorter and order_cmd are replaced)
    double seconds = -1; // wall-clock budget of each campaign (-1: none)
    int64_t cases = 300; // or the case indices 0..cases-1 (deterministic; -1: none)
    unsigned workers = 2;
    std::string out_dir;              // one campaign folder per mutant: OUT/<name>
    std::vector<std::string> mutants; // empty: every mutant
};

struct MutantResult {
    MutantInfo info;
    bool control = false; // must survive (mutant-none, sxmpvo)
    bool killed = false;  // a case failed
    FailureKind kind = FailureKind::none;
    std::string message; // the first failure's
    double seconds = -1; // from the campaign's start to the first failure
    int64_t index = -1;  // the first failing case
    int64_t cases = 0;   // cases run
    double wall = 0;     // the campaign's wall seconds
    // Per predicate kind, the largest audited error as a share of its bound (Summary::bound_use;
    // empty without an audit).
    std::map<std::string, double> bound_use;
};

struct SelfTestReport {
    std::vector<MutantResult> rows; // controls first
    int mutants = 0, killed = 0;    // controls excluded
    bool controls_clean = true;
    double median_seconds = -1; // to kill, over the killed mutants
    double wall = 0, cpu = 0;
    // The real sorter's control campaign: how much of each bound its audited errors used, so
    // which seeded bound bugs the setting can see (a bound k times too small: share > 1 / k).
    std::map<std::string, double> control_bound_use;
    double score() const { return mutants > 0 ? double(killed) / mutants : 0; }
    bool passed() const { return controls_clean && killed == mutants; }
};

// Runs the campaigns one after another (each with opt.workers threads). `on_row` is called as each
// finishes. UsageError for an unknown mutant name.
SelfTestReport run_self_test(const SelfTestOptions& opt,
                             const std::function<void(const MutantResult&)>& on_row = {});

std::string self_test_text(const SelfTestReport& r, const SelfTestOptions& opt);
void write_self_test_json(JsonWriter& w, const SelfTestReport& r, const SelfTestOptions& opt);
// One line of the table (for progress).
std::string self_test_row(const MutantResult& m);

} // namespace vo::campaign
