#pragma once
// A campaign's results: one JSON line per finished case in OUT/results.jsonl (appended and
// flushed as each case finishes, so that a campaign killed at any moment loses nothing it
// finished), "start" lines marking cases in flight (a case started and never finished is run
// again on --resume; one whose process crashed carries a crash record), and the summary over
// all records: cases per family, outcomes, failures by kind, time per stage, cases per second.
#include "campaign/config.h"
#include "campaign/run_case.h"
#include "core/json.h"
#include "view/view.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vo::campaign {

struct CaseRecord {
    int64_t index = 0;
    std::string family;
    std::map<std::string, std::string> params;
    uint64_t family_seed = 0;
    int64_t cell_budget = 0;
    std::string view_name;
    View view;
    Outcome outcome = Outcome::pass;
    FailureKind kind = FailureKind::none;
    std::string message;
    int64_t cells = 0, covered_pixels = 0, violating_pixels = 0;
    bool reported_cyclic = false, oracle_cyclic = false;
    int cycles = 0, cycles_verified = 0;
    int64_t pix_anomalies = 0;
    int64_t violations_outside = 0; // order violations outside the witnesses' closure
    bool audited = false;           // the case's float decisions were re-decided exactly
    uint64_t audited_decisions = 0, disagreements = 0;
    std::map<std::string, double> bound_use; // per predicate kind (CaseCheck::bound_use)
    TruthKind claim = TruthKind::unknown;
    bool images = false;
    double image_max_abs = 0;
    int64_t image_differing = 0;
    bool image_resolved = false; // a cyclic view's image, from the resolved order
    uint64_t rays = 0;
    CaseTimes times;
    double seconds = 0;      // wall-clock time of the whole case
    std::string crash_phase; // crash records: generate, check or shrink (the handler's note)
    std::string repro;       // the reproducer's folder ("" when none)
    int64_t repro_cells = 0; // cells of the reproducer
};

// Copies the check's verdict and measures into the record.
void fill_record(CaseRecord& r, const CaseCheck& c);

// One line of JSON (no newline).
std::string record_line(const CaseRecord& r);
std::string start_line(int64_t index);
// The line a crash handler writes (record_from_json reads it as a crash record).
std::string crash_line(int64_t index, const char* signal_name, const char* phase,
                       const char* detail = "");
// InputError(source, key, what) for missing or mistyped members.
CaseRecord record_from_json(const Json& j, const std::string& source);

struct ResultsFile {
    std::vector<CaseRecord> records; // one per index (the last line for an index wins), by index
    std::vector<int64_t> unfinished; // started, no record: to run again
    int64_t bad_lines = 0;           // unparsable lines (a line cut by a kill), ignored
    bool partial_tail = false;       // the last line is cut short (being written), ignored
};
// A missing file reads as empty.
ResultsFile read_results(const std::string& path);

struct FamilyCounts {
    int64_t cases = 0, pass = 0, cyclic = 0, fail = 0, skip = 0, cells = 0;
};

// Failures that are one bug, most likely: the same family, failure kind and shrunk size (cells
// of the reproducer; of the case when it has none). Every case and reproducer is kept.
struct FailureSignature {
    std::string family;
    FailureKind kind = FailureKind::none;
    int64_t shrunk_cells = 0;
    std::vector<int64_t> cases;           // by index
    std::vector<std::string> reproducers; // every reproducer folder of these cases
    std::string message;                  // of the first case
};
// The signatures of the failing records, most cases first.
std::vector<FailureSignature> failure_signatures(const std::vector<CaseRecord>& records);

struct Summary {
    int64_t cases = 0, pass = 0, cyclic = 0, fail = 0, skip = 0;
    int64_t audited = 0;            // cases audited
    uint64_t audited_decisions = 0; // float decisions re-decided exactly in them
    // Per predicate kind, the largest audited error as a share of its bound over the cases:
    // a bound k times too small can show only where this exceeds 1 / k.
    std::map<std::string, double> bound_use;
    int64_t images = 0, images_resolved = 0; // images compared (of cyclic views, resolved)
    std::map<std::string, FamilyCounts> families;
    std::map<std::string, int64_t> failures; // by kind
    std::vector<FailureSignature> signatures;
    std::map<std::string, int64_t> views; // cases by view kind
    CaseTimes times;                      // summed over cases (thread time)
    double case_seconds = 0;              // summed wall time of the cases
    uint64_t rays = 0;
    int64_t cells = 0;
    double wall_seconds = 0, cpu_seconds = 0; // of the campaign runs
    unsigned workers = 0;
    double cases_per_second() const {
        return wall_seconds > 0 ? static_cast<double>(cases) / wall_seconds : 0;
    }
};

Summary summarize(const std::vector<CaseRecord>& records);
// Summary::bound_use's kinds by decreasing share.
std::vector<std::pair<std::string, double>>
bound_use_by_share(const std::map<std::string, double>& use);
// The summary as the members of an open object (the caller closes it), or as a whole object.
void write_summary_members(JsonWriter& w, const Summary& s, const CampaignConfig& c);
void write_summary_json(JsonWriter& w, const Summary& s, const CampaignConfig& c);
std::string summary_text(const Summary& s, const CampaignConfig& c);
// The signatures as text lines (at most `max_listed` reproducers each; "" when none fail).
std::string signatures_text(const std::vector<FailureSignature>& sigs, std::size_t max_listed = 8);

} // namespace vo::campaign
