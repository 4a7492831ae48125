#pragma once
// One case run end to end: Topology, an order from the source, the oracle's exact pixel lists,
// the order's violations, whether any order is consistent with the lists at all, the reported
// cycles against the ground truth, and optionally the rendered image against the oracle's.
// The verdict is exact (given exact pixel lists); image errors are approximate measures.
#include "campaign/order_source.h"
#include "campaign/truth.h"
#include "campaign/witness.h"
#include "mesh/mesh.h"
#include "view/view.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vo::campaign {

enum class Outcome : uint8_t {
    pass,   // no violation, no cycle
    cyclic, // a cyclic view, handled as it must be (reported with evidence that re-checks, or
            // no order consistent with the oracle's lists exists)
    fail,   // see FailureKind
    skip,   // no case (no parameters fit the budget)
};
const char* to_string(Outcome o);
Outcome parse_outcome(const std::string& s);

enum class FailureKind : uint8_t {
    none,
    violations,       // not reported cyclic, yet the order violates some pixel
    cycle_missed,     // no order is correct (oracle or ground truth) and no cycle was reported
    cycle_unverified, // a step of a reported cycle whose evidence does not re-check exactly
                      // (the campaign's own check, cycle_check.h)
    false_cycle,      // a cycle reported where the ground truth says there is none
    truth_mismatch,   // the oracle contradicts the family's ground truth (family or oracle bug)
    invalid_mesh,     // the mesh breaks the families' contract: Topology rejects it, or cells
                      // overlap (the oracle finds overlapping segments)
    pix_anomaly,      // the sorter's A-buffer found PIX lists that do not alternate back/front
                      // faces: impossible for a valid mesh (overlapping cells the oracle's rays
                      // missed, or an A-buffer bug)
    image,            // a correct order of convex cells whose image is not the oracle's
    sorter_error,     // the user's sorter failed (exit status, missing or malformed order)
    error,            // an exception (invalid generated mesh, a sorter's bad order, ...)
    crash,            // the campaign died during the case (recorded on --resume)
    cycle_no_witness, // the view is reported cyclic (relations were broken) without a witness
    cycle_not_truth,  // a reported cycle with a step that is no relation of the ground truth
                      // (the oracle's lists, the exact shared-face relations), or a cell the
                      // family's truth puts on no cycle
    cycle_closure,    // an order violation, a broken relation or a listed component cell that
                      // lies on no reported cycle's ground-truth component
    audit,            // an audited float filter decided otherwise than the exact predicate
};
inline constexpr int kFailureKinds = 16;
const char* to_string(FailureKind k);
FailureKind parse_failure_kind(const std::string& s);

struct CaseTimes {
    double generate = 0, topology = 0, sort = 0, oracle_build = 0, trace = 0, check = 0, render = 0,
           shrink = 0;
    double total() const {
        return generate + topology + sort + oracle_build + trace + check + render + shrink;
    }
    CaseTimes& operator+=(const CaseTimes& o);
};

struct CaseCheck {
    Outcome outcome = Outcome::pass;
    FailureKind kind = FailureKind::none;
    std::string message; // one line: what failed (or why the view is cyclic)
    int64_t cells = 0;
    int64_t covered_pixels = 0, violating_pixels = 0;
    int first_i = -1, first_j = -1; // the first violating pixel
    bool reported_cyclic = false, oracle_cyclic = false;
    int cycles = 0, cycles_verified = 0; // witnesses, and those the campaign re-checked
    int64_t broken = 0;
    int64_t violations_outside = 0; // order violations outside the witnesses' closure
    std::vector<Witness> witnesses; // as reported (for the reproducer's cycles.jsonl)
    bool audited = false;           // every float decision of the case re-decided exactly
    uint64_t audited_decisions = 0, disagreements = 0;
    // Per predicate kind, the largest audited error as a share of its bound (ExactStats).
    std::map<std::string, double> bound_use;
    AuditFinding audit_finding; // the first disagreement (its literal inputs)
    std::string audit_where;    // "sorter", "oracle", "renderer" or "topology"
    int64_t pix_anomalies = 0;  // from the sorter (sxmpvo): A-buffer lists that do not alternate
    TruthKind claim = TruthKind::unknown;
    bool images = false;
    double image_max_abs = 0;
    int64_t image_differing = 0;
    bool image_resolved = false; // the image came from the source's resolved order (cyclic view)
    uint64_t rays = 0;
    uint64_t overlapping_pairs = 0; // oracle: exactly overlapping segments (cells overlap)
    std::vector<int32_t> order;     // the order checked (empty when none)
    CaseTimes times;
    bool failed() const { return outcome == Outcome::fail; }
};

struct CheckOptions {
    bool images = false;
    // The truth the view carries (truth.h: view_claim).
    TruthKind claim = TruthKind::unknown;
    // The family's cells on visibility cycles from this view (sorted; empty: not stated).
    std::vector<int32_t> cycle_cells{};
    // Re-decide every float filter decision of the case exactly (FilterPolicy::audit).
    bool audit = false;
};

// Runs the case. Never throws for vo::Error: those become FailureKind::error (sorter_error for
// a failure the source reports). VO_CHECK failures abort (the campaign records a crash).
CaseCheck run_check(const Mesh& mesh, const View& view, const CheckOptions& opt,
                    OrderSource& source);

} // namespace vo::campaign
