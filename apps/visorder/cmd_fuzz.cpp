// visorder fuzz: campaigns over the mesh families, views and image sizes, each case's order
// verified against the exact oracle and its cycles against the families' ground truth; failing
// cases shrunk to reproducers. Also --merge (shards) and --replay (a reproducer).
#ifdef VISORDER_WITH_CAMPAIGN
#include "campaign/campaign.h"
#include "campaign/files.h"
#include "campaign/merge.h"
#include "campaign/repro.h"
#include "campaign/self_test.h"
#include "common.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "format.h"
#include "junit.h"
#include "order_cmd.h"
#include "progress.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>

namespace vo::cli {

namespace {

const char* kHelp =
    R"HELP(usage: visorder fuzz --out DIR [--cases N] [--seconds S] [--seed N] [--families LIST]
                     [--sizes LIST] [--min-cells N] [--max-cells N] [--views LIST]
                     [--sorter S | --order-cmd CMD [--order-cmd-timeout S]] [--images]
                     [--audit | --audit-share X]
                     [--threads N] [--shard K/N] [--resumable] [--repro-dir DIR]
                     [--no-shrink] [--shrink-seconds S] [--junit FILE] [--json] [--progress]
       visorder fuzz --out DIR --resume [--cases N] [--seconds S] [--threads N] ...
       visorder fuzz --merge DIR... [--out DIR] [--require-complete] [--junit FILE] [--json]
       visorder fuzz --replay CASE_DIR [--json]
       visorder fuzz --self-test [--seconds S] [--mutants LIST] [campaign options] [--out DIR]

A fuzz campaign: case k (a pure function of the seed and k) is a mesh of a family of the
registry (parameters drawn around its defaults, shrunk to a cell budget drawn in
[min-cells, max-cells]), a view (framed perspective or orthographic from a random direction,
eye inside a cell, eye anywhere in the bounding box, exact axis-aligned lattice views, or the
family's special views) and an image size from LIST. The order (our sxmpvo, another --sorter,
or your program: --order-cmd) is checked against the exact ray-per-pixel oracle, and cycle
reports against the ground truth: a view from which no order is correct must be reported
cyclic with evidence that re-checks, an acyclic mesh never. Failures are shrunk (fewer cells,
smaller image, rounder view) and saved as reproducers: REPRO_DIR/case-N/{mesh.vtk, view.json,
order.txt, case.json, README.txt, regression_test.cpp.txt}.

Results are appended to DIR/results.jsonl as cases finish; a campaign stopped at any moment
continues with --resume. DIR/summary.json and DIR/summary.txt are written at the end.
--merge reads the shards' folders (copied back, or on a shared filesystem while they still
run; a folder without campaign.json stands for its subfolders) and names every shard that is
missing, unfinished or in two folders; its summary has each shard's rate and the failures
grouped by signature (family, kind, shrunk cells) with every reproducer.
See docs/fuzz-campaigns.md ("On a cluster": Slurm, Kubernetes).

options:
  --out DIR          the campaign's folder (required, except with --merge and --replay)
  --cases N          case indices 0..N-1 (those of the shard); default 200 without --seconds
  --seconds S        take no new case after S seconds
  --seed N           campaign seed (default 1)
  --families LIST    comma-separated families (default: all of `visorder gen --help`)
  --sizes LIST       image sides drawn from (default 16,24,32,48,64,96)
  --min-cells N, --max-cells N   the cell budget range (default 20, 2000)
  --views LIST       view kinds: perspective, orthographic, inside, box-point, lattice,
                     special (default: all)
  --sorter S         sxmpvo (default), mpvo, or a deliberately broken mutant-* (self-test)
  --order-cmd CMD    your sorter, run per case: placeholders {mesh} (VTK file to read),
                     {view} (view JSON), {order} (the order file to write) and, optionally,
                     {cycles} (the cycle file to write, JSON lines; its cycles are re-checked),
                     e.g. --order-cmd 'mysorter {mesh} {view} {order}'
  --order-cmd-timeout S   kill the command after S seconds (default 60; 0: never)
  --images           also compare the rendered image with the oracle's
  --audit            audit every case: each decision a float filter takes (predicates, edge
                     functions and tie-breaks, facing, depth comparisons, the oracle's own) is
                     re-decided exactly; a disagreement is a failure (kind audit) saved with the
                     predicate's literal inputs (audit.json)
  --audit-share X    audit this share of the cases (default 0.03)
  --threads N        worker threads, each running its own cases (default 2; 0: all)
  --shard K/N        run the case indices k with k % N == K
  --resume           continue the campaign in DIR (its options come from DIR/campaign.json)
  --resumable        start the campaign, or continue it when DIR holds the same one (for jobs
                     a scheduler may run again: a requeued Slurm task, a retried pod)
  --merge DIR...     merge shard folders; with --out DIR, also write DIR/results.jsonl,
                     DIR/summary.json and DIR/summary.txt (rewritten whole on each merge)
  --require-complete with --merge: exit 3 when a shard is missing or unfinished, or folders
                     disagree about a case
  --repro-dir DIR    where reproducers go (default OUT/repro)
  --no-shrink        save failing cases as they are
  --shrink-seconds S time per failure for shrinking (default 20)
  --junit FILE       JUnit XML, one test case per case
  --progress         the progress line even when standard error is not a terminal
  --json             print the summary as JSON
  --self-test        measure this campaign setting: a campaign of it against each built-in
                     mutant (--cases N each, default 300: deterministic; or --seconds S each),
                     stopping at the first failure; prints
                     per mutant whether it was killed, by which failure kind, when and in which
                     case, then the mutation score and the median time to kill. Exit 0 when
                     every mutant is killed and the controls (mutant-none, sxmpvo) are clean
  --mutants LIST     with --self-test: only these mutants (the controls always run)

exit status: 0 no failure; 1 failures (also on --replay: the failure persists); 2 bad usage;
3 invalid input; 4 a resource limit.

examples:
  visorder fuzz --out fuzz-out --seconds 60
  visorder fuzz --out fuzz-out --resume --seconds 60
  visorder fuzz --out shard0 --shard 0/2 --cases 1000 & visorder fuzz --out shard1 --shard 1/2 --cases 1000
  visorder fuzz --merge shard0 shard1 --junit fuzz.xml
  visorder fuzz --merge /shared/fz/shards --out /shared/fz/merged --require-complete
  visorder fuzz --out mine --order-cmd 'python3 my_sort.py {mesh} {view} {order}' --cases 100
  visorder fuzz --replay fuzz-out/repro/case-17
)HELP";

// Options that define the cases; --resume takes them from campaign.json instead.
const char* const kCampaignOptions[] = {"seed",      "families", "sizes",       "min-cells",
                                        "max-cells", "views",    "sorter",      "order-cmd",
                                        "images",    "audit",    "audit-share", "shard"};

campaign::CampaignConfig config_from_args(const Args& a) {
    campaign::CampaignConfig c;
    if (auto s = a.value("seed")) c.seed = parse_unsigned(*s, "fuzz: --seed");
    if (auto s = a.value("families")) c.families = campaign::split_list(*s, "fuzz: --families");
    if (auto s = a.value("sizes")) c.sizes = campaign::parse_sizes(*s, "fuzz: --sizes");
    c.min_cells = a.integer("min-cells", c.min_cells, 1, 100000000);
    c.max_cells = a.integer("max-cells", c.max_cells, 1, 100000000);
    if (auto s = a.value("views"))
        for (const std::string& k : campaign::split_list(*s, "fuzz: --views"))
            c.view_kinds.push_back(campaign::parse_view_kind(k));
    c.sorter = a.value("sorter").value_or("sxmpvo");
    c.order_cmd = a.value("order-cmd").value_or("");
    if (!c.order_cmd.empty()) check_order_cmd(c.order_cmd);
    c.images = a.flag("images");
    if (a.flag("audit")) c.audit_share = 1;
    c.audit_share = a.real("audit-share", c.audit_share, 0, 1);
    if (auto s = a.value("shard")) campaign::parse_shard(*s, "fuzz: --shard", c.shard, c.shards);
    try {
        c.validate();
    } catch (const UsageError& e) {
        throw UsageError(std::string("fuzz: ") + e.what());
    }
    return c;
}

campaign::OrderSourceFactory source_factory(const campaign::CampaignConfig& c,
                                            const std::string& work, double timeout) {
    if (c.order_cmd.empty())
        return [name = c.sorter](unsigned) { return campaign::make_sorter_source(name); };
    return [cmd = c.order_cmd, work, timeout](unsigned w) {
        return make_order_cmd_source(cmd, work + "/worker-" + std::to_string(w), timeout);
    };
}

std::string progress_line(const campaign::CampaignProgress& p) {
    char buf[160];
    std::string planned;
    if (p.planned >= 0) planned.append("/").append(std::to_string(p.planned));
    std::snprintf(buf, sizeof buf, "fuzz: %lld%s cases, %.1f/s, %lld failures, %lld cyclic, %.0f s",
                  static_cast<long long>(p.done), planned.c_str(), p.rate(),
                  static_cast<long long>(p.failures), static_cast<long long>(p.cyclic), p.elapsed);
    return buf;
}

void write_junit_report(const std::string& path, const std::vector<campaign::CaseRecord>& records) {
    std::vector<JunitCase> cases;
    for (const campaign::CaseRecord& r : records) {
        JunitCase c;
        c.name = "case " + std::to_string(r.index) + " " + r.family + " " + r.view_name;
        c.classname = "visorder.fuzz." + (r.family.empty() ? std::string("unknown") : r.family);
        c.seconds = r.seconds;
        c.failed = r.outcome == campaign::Outcome::fail;
        c.skipped = r.outcome == campaign::Outcome::skip;
        if (c.failed || c.skipped)
            c.message = c.failed ? std::string(to_string(r.kind)) + ": " + r.message : r.message;
        if (c.failed && !r.repro.empty())
            c.details = "reproducer (" + std::to_string(r.repro_cells) + " cells): " + r.repro +
                        "\n  visorder fuzz --replay " + r.repro + "\n";
        cases.push_back(std::move(c));
    }
    write_junit(path, "visorder fuzz", cases);
}

void list_failures(Io& io, const std::vector<campaign::CaseRecord>& records) {
    int listed = 0;
    for (const campaign::CaseRecord& r : records) {
        if (r.outcome != campaign::Outcome::fail || listed++ >= 20) continue;
        io.out << "  FAIL case " << r.index << " (" << r.family << ", " << r.view_name
               << "): " << to_string(r.kind) << ": " << r.message
               << (r.repro.empty() ? "" : "\n       reproducer: " + r.repro) << "\n";
    }
}

void report(Io& io, const Args& a, const campaign::Summary& s, const campaign::CampaignConfig& c,
            const std::vector<campaign::CaseRecord>& records) {
    if (a.flag("json")) {
        JsonWriter w;
        campaign::write_summary_json(w, s, c);
        emit_json(io, w);
        return;
    }
    io.out << campaign::summary_text(s, c);
    list_failures(io, records);
}

int run_campaign_mode(const Args& a, Io& io) {
    campaign::RunOptions ro;
    ro.out_dir = a.value("out").value_or("");
    if (ro.out_dir.empty()) throw UsageError("fuzz: missing --out DIR");
    ro.resume = a.flag("resume");
    campaign::CampaignConfig c;
    if (ro.resume) {
        for (const char* o : kCampaignOptions)
            if (a.has(o))
                throw UsageError(std::string("fuzz: --resume takes the campaign's options from ") +
                                 ro.out_dir + "/campaign.json; drop --" + o);
        if (!campaign::file_exists(ro.out_dir + "/campaign.json"))
            throw UsageError("fuzz: " + ro.out_dir +
                             " holds no campaign to resume (no campaign.json)");
        c = campaign::load_config(ro.out_dir);
    } else {
        c = config_from_args(a);
        if (a.flag("resumable") && campaign::file_exists(ro.out_dir + "/campaign.json")) {
            campaign::CampaignConfig stored = campaign::load_config(ro.out_dir);
            std::string diff = stored.differences(c);
            if (!diff.empty())
                throw UsageError("fuzz: " + ro.out_dir + " holds another campaign (" + diff +
                                 " differ): --resumable continues only the same campaign");
            c = stored, ro.resume = true;
        }
    }
    ro.seconds = a.real("seconds", -1, 0, 1e9);
    ro.cases = a.integer("cases", ro.seconds < 0 ? 200 : -1, 0, int64_t(1) << 40);
    ro.workers = static_cast<unsigned>(a.integer("threads", 2, 0, 1024));
    if (ro.workers == 0) ro.workers = hardware_threads();
    ro.repro_dir = a.value("repro-dir").value_or("");
    ro.shrink = !a.flag("no-shrink");
    ro.shrink_options.seconds = a.real("shrink-seconds", 20, 0, 1e6);
    double timeout = a.real("order-cmd-timeout", 60, 0, 1e6);
    Progress progress(io, io.err_is_terminal || a.flag("progress"));
    campaign::CampaignResult r = campaign::run_campaign(
        c, ro, source_factory(c, ro.out_dir + "/work", timeout),
        [&](const campaign::CampaignProgress& p) { progress.update(progress_line(p)); });
    progress.finish();
    if (r.recovered_crashes > 0)
        io.err << "visorder: fuzz: " << r.recovered_crashes
               << " cases crashed the previous run (recorded as crash)\n";
    report(io, a, r.summary, c, r.records);
    if (auto j = a.value("junit")) write_junit_report(*j, r.records);
    return r.summary.fail > 0 ? 1 : 0;
}

int run_merge_mode(const Args& a, Io& io) {
    if (a.positionals().empty()) throw UsageError("fuzz: --merge needs campaign folders");
    Stopwatch clock;
    campaign::MergeResult m = campaign::merge_campaigns(a.positionals());
    for (const std::string& p : m.problems) io.err << "visorder: fuzz: merge: " << p << "\n";
    for (const std::string& n : m.notes) io.err << "visorder: fuzz: merge: note: " << n << "\n";
    if (auto out = a.value("out")) campaign::write_merge_folder(*out, m);
    if (a.flag("json")) {
        JsonWriter w;
        campaign::write_merge_json(w, m);
        emit_json(io, w);
    } else {
        io.out << campaign::merge_text(m);
        list_failures(io, m.records);
    }
    if (auto j = a.value("junit")) write_junit_report(*j, m.records);
    std::size_t folders = 0;
    for (const campaign::ShardFolder& f : m.shards) folders += !f.dir.empty();
    char took[32];
    std::snprintf(took, sizeof took, "%.3f", clock.seconds());
    io.err << "visorder: fuzz: merge: " << m.records.size() << " cases from " << folders
           << " shard folders in " << took << " s\n";
    if (!m.complete() && a.flag("require-complete"))
        throw InputError(a.positionals().front(), "",
                         "the campaign is incomplete: " + m.problems.front() +
                             (m.problems.size() > 1
                                  ? " (and " + std::to_string(m.problems.size() - 1) + " more)"
                                  : ""));
    return m.summary.fail > 0 ? 1 : 0;
}

int run_replay_mode(const Args& a, Io& io) {
    const std::string dir = *a.value("replay");
    campaign::Repro rp = campaign::read_repro(dir);
    std::unique_ptr<campaign::OrderSource> source =
        rp.info.order_cmd.empty()
            ? campaign::make_sorter_source(rp.info.sorter)
            : make_order_cmd_source(rp.info.order_cmd, dir + "/replay-work", 60);
    campaign::CaseCheck c = campaign::run_check(
        rp.mesh, rp.view, {rp.info.images, rp.info.claim, {}, rp.info.audit}, *source);
    if (a.flag("json")) {
        JsonWriter w;
        w.begin_object().field("reproducer", dir).field("expected", to_string(rp.info.kind));
        w.field("outcome", to_string(c.outcome))
            .field("kind", to_string(c.kind))
            .field("message", c.message);
        w.field("same_failure", c.kind == rp.info.kind).field("cells", c.cells).end_object();
        emit_json(io, w);
    } else {
        io.out << "replay " << dir << " (" << source->label() << ", " << c.cells
               << " cells): " << to_string(c.outcome);
        if (c.failed()) io.out << ", " << to_string(c.kind) << ": " << c.message;
        io.out << "\n  recorded: " << to_string(rp.info.kind) << ": " << rp.info.message << "\n";
    }
    return c.failed() ? 1 : 0;
}

// --self-test: a short campaign of this setting against every built-in mutant.
// The self-test's default budget: the default setting kills its last mutants at cases 123 and
// 136 (mutant-bound-facing, mutant-eye-plane; docs/fuzz-campaigns.md).
constexpr int64_t kDefaultSelfTestCases = 300;

int run_self_test_mode(const Args& a, Io& io) {
    for (const char* o : {"resume", "resumable", "shard", "sorter", "order-cmd"})
        if (a.has(o)) throw UsageError(std::string("fuzz: --self-test takes no --") + o);
    campaign::SelfTestOptions st;
    st.base = config_from_args(a);
    // Neither budget given: kDefaultSelfTestCases cases each, the same on every machine (a time
    // budget of a few seconds gave fewer cases than two mutants need on a loaded machine).
    const bool timed = a.has("seconds");
    st.cases = a.integer("cases", timed ? -1 : kDefaultSelfTestCases, 1, int64_t(1) << 40);
    st.seconds = a.real("seconds", -1, 0.01, 1e6);
    st.workers = static_cast<unsigned>(a.integer("threads", 2, 0, 1024));
    if (st.workers == 0) st.workers = hardware_threads();
    if (auto m = a.value("mutants")) st.mutants = campaign::split_list(*m, "fuzz: --mutants");
    std::string out = a.value("out").value_or("");
    const bool scratch = out.empty();
    if (scratch) {
        char tmpl[] = "/tmp/visorder-self-test-XXXXXX";
        if (!mkdtemp(tmpl)) throw ResourceError("fuzz: --self-test: cannot make a scratch folder");
        out = tmpl;
    } else if (campaign::file_exists(out)) {
        throw UsageError("fuzz: --self-test: " + out + " exists (give a new folder)");
    }
    st.out_dir = out;
    const bool json = a.flag("json");
    if (!json)
        io.out << "self-test: " << campaign::mutants().size() + 1 << " sorters, each up to "
               << (st.cases > 0 ? std::to_string(st.cases) + " cases" : "")
               << (st.cases > 0 && st.seconds > 0 ? " or " : "")
               << (st.seconds > 0 ? format_real(st.seconds) + " s" : "") << "\n";
    campaign::SelfTestReport r = campaign::run_self_test(st, [&](const campaign::MutantResult& m) {
        if (!json) io.out << campaign::self_test_row(m) << "\n" << std::flush;
    });
    if (json) {
        JsonWriter w;
        campaign::write_self_test_json(w, r, st);
        emit_json(io, w);
    } else {
        std::string text = campaign::self_test_text(r, st);
        io.out << text.substr(text.rfind("mutation score"));
    }
    if (scratch)
        std::filesystem::remove_all(out);
    else if (!json)
        io.out << "campaign folders: " << out << "\n";
    return r.passed() ? 0 : 1;
}

int run_fuzz(const std::vector<std::string>& argv, Io& io) {
    Args a("fuzz", argv, {{"out", true},         {"cases", true},      {"seconds", true},
                          {"seed", true},        {"families", true},   {"sizes", true},
                          {"min-cells", true},   {"max-cells", true},  {"views", true},
                          {"sorter", true},      {"order-cmd", true},  {"order-cmd-timeout", true},
                          {"images", false},     {"threads", true},    {"shard", true},
                          {"resume", false},     {"resumable", false}, {"require-complete", false},
                          {"repro-dir", true},   {"no-shrink", false}, {"shrink-seconds", true},
                          {"junit", true},       {"json", false},      {"progress", false},
                          {"merge", false},      {"replay", true},     {"audit", false},
                          {"audit-share", true}, {"self-test", false}, {"mutants", true}});
    a.exclusive("sorter", "order-cmd");
    a.exclusive("audit", "audit-share");
    a.exclusive("merge", "replay");
    a.exclusive("resume", "resumable");
    if (a.flag("merge")) return run_merge_mode(a, io);
    a.expect_positionals(0);
    if (a.flag("self-test")) return run_self_test_mode(a, io);
    if (a.value("replay")) return run_replay_mode(a, io);
    return run_campaign_mode(a, io);
}

const CommandRegistrar kFuzz({"fuzz",
                              "a fuzz campaign: cases verified against the oracle, failures shrunk",
                              kHelp, 90, run_fuzz});

} // namespace

} // namespace vo::cli
#endif
