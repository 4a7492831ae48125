// Campaign results: JSON lines that read back, a results file cut by a kill, resume (nothing
// finished is lost or run twice), shards merged into the unsharded campaign, the summary.
#ifdef VISORDER_WITH_CAMPAIGN
#include "campaign/campaign.h"
#include "campaign/case_gen.h"
#include "campaign/files.h"
#include "campaign/merge.h"
#include "campaign/results.h"
#include "campaign_test_util.h"
#include "core/error.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>

using namespace vo;
using namespace vo::campaign;

namespace {

OrderSourceFactory sxmpvo() {
    return [](unsigned) { return make_sorter_source("sxmpvo"); };
}

RunOptions options(const std::string& dir, int64_t cases) {
    RunOptions o;
    o.out_dir = dir;
    o.cases = cases;
    o.progress_interval = 0.01;
    return o;
}

std::vector<int64_t> indices(const std::vector<CaseRecord>& rs) {
    std::vector<int64_t> v;
    for (const CaseRecord& r : rs) v.push_back(r.index);
    return v;
}

} // namespace

TEST(CampaignResults, RecordLinesReadBack) {
    CaseRecord r;
    r.index = 41, r.family = "slabs", r.params = {{"nx", "3"}, {"rx", "12.5"}},
    r.family_seed = 18446744073709551615ull;
    r.cell_budget = 99, r.view_name = "special:ring-axis-0";
    r.view.width = 17, r.view.projection = Projection::orthographic, r.view.ortho_height = 0.1;
    r.view.up = {0, 1, 0};
    r.outcome = Outcome::fail, r.kind = FailureKind::cycle_missed,
    r.message = "a \"quoted\" message";
    r.cells = 80, r.covered_pixels = 70, r.violating_pixels = 3, r.oracle_cyclic = true,
    r.claim = TruthKind::acyclic;
    r.cycles = 2, r.cycles_verified = 1, r.images = true, r.image_max_abs = 0.25, r.rays = 289;
    r.times.trace = 0.5, r.times.shrink = 1.5, r.seconds = 2.25, r.repro = "out/repro/case-41",
    r.repro_cells = 4;
    r.audited = true, r.bound_use = {{"orient3d", 0.4375}, {"hit_depth", 0.25}};
    std::string line = record_line(r);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    CaseRecord b = record_from_json(Json::parse(line, "t"), "t");
    EXPECT_EQ(record_line(b), line);
    EXPECT_EQ(b.family_seed, r.family_seed); // 64 bits survive (as text)
    EXPECT_EQ(b.kind, FailureKind::cycle_missed);
    EXPECT_EQ(b.bound_use, r.bound_use);
    CaseRecord crash = record_from_json(
        Json::parse(crash_line(7, "SIGSEGV", "generate", "visorder gen x --seed 1"), "t"), "t");
    EXPECT_EQ(crash.index, 7);
    EXPECT_EQ(crash.kind, FailureKind::crash);
    EXPECT_NE(crash.message.find("SIGSEGV"), std::string::npos);
    EXPECT_EQ(crash.crash_phase, "generate");
    EXPECT_NE(crash.message.find("visorder gen x --seed 1"), std::string::npos) << crash.message;
    EXPECT_EQ(record_from_json(Json::parse(record_line(crash), "t"), "t").crash_phase, "generate");
}

TEST(CampaignResults, AFileCutByAKillReadsUpToItsLastWholeLine) {
    const std::string path = test::scratch_dir() + "/results.jsonl";
    CaseRecord a, b;
    a.index = 0, a.family = "sticks", a.outcome = Outcome::skip;
    b.index = 1, b.family = "slabs", b.view_name = "perspective", b.view.up = {0, 1, 0};
    std::string lb = record_line(b);
    write_text_atomic(path, start_line(0) + "\n" + record_line(a) + "\n" + start_line(1) + "\n" +
                                start_line(2) + "\n" + lb.substr(0, lb.size() / 2));
    ResultsFile f = read_results(path);
    EXPECT_EQ(indices(f.records), (std::vector<int64_t>{0}));
    EXPECT_EQ(f.unfinished, (std::vector<int64_t>{1, 2}));
    EXPECT_EQ(f.bad_lines, 0); // the last line, cut short, is one being written
    EXPECT_TRUE(f.partial_tail);
    EXPECT_TRUE(read_results(path + ".none").records.empty());
}

TEST(CampaignRun, WritesEveryCaseAndResumesWhereItStopped) {
    const std::string dir = test::scratch_dir() + "/c";
    CampaignConfig c = test::tiny_config();
    int calls = 0;
    CampaignResult r1 =
        run_campaign(c, options(dir, 6), sxmpvo(), [&](const CampaignProgress&) { ++calls; });
    EXPECT_GT(calls, 0);
    EXPECT_EQ(r1.ran, 6);
    EXPECT_EQ(indices(r1.records), (std::vector<int64_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(r1.summary.cases, 6);
    EXPECT_EQ(r1.summary.fail, 0);
    for (const char* f :
         {"campaign.json", "results.jsonl", "runs.jsonl", "summary.json", "summary.txt"})
        EXPECT_TRUE(file_exists(dir + "/" + f)) << f;
    // The same folder again without resume is refused; resume continues with 6..9.
    EXPECT_THROW(run_campaign(c, options(dir, 10), sxmpvo()), UsageError);
    RunOptions ro = options(dir, 10);
    ro.resume = true;
    CampaignResult r2 = run_campaign(load_config(dir), ro, sxmpvo());
    EXPECT_EQ(r2.ran, 4);
    EXPECT_EQ(r2.summary.cases, 10);
    // A case started but never finished (the process was killed) runs again.
    AppendLog(dir + "/results.jsonl").append(start_line(10));
    ro.cases = 11;
    CampaignResult r3 = run_campaign(load_config(dir), ro, sxmpvo());
    EXPECT_EQ(r3.ran, 1);
    EXPECT_EQ(r3.records.back().index, 10);
    // Resuming another campaign's folder with different options is refused.
    CampaignConfig other = c;
    other.seed = 99;
    EXPECT_THROW(run_campaign(other, ro, sxmpvo()), UsageError);
    RunOptions fresh = options(test::scratch_dir() + "/none", 3);
    fresh.resume = true;
    EXPECT_THROW(run_campaign(c, fresh, sxmpvo()), UsageError);
}

// A worker that died of a signal left a crash record (the handler writes it): on resume the case
// is a crash failure with an unshrunk reproducer, and it is not run again.
TEST(CampaignRun, ACrashRecordBecomesAFailureWithAReproducer) {
    const std::string dir = test::scratch_dir() + "/c";
    CampaignConfig c = test::tiny_config();
    run_campaign(c, options(dir, 2), sxmpvo());
    AppendLog log(dir + "/results.jsonl");
    log.append(start_line(2));
    log.append(crash_line(2, "SIGABRT", "check"));
    RunOptions ro = options(dir, 4);
    ro.resume = true;
    CampaignResult r = run_campaign(load_config(dir), ro, sxmpvo());
    EXPECT_EQ(r.recovered_crashes, 1);
    EXPECT_EQ(r.ran, 1); // case 3 only
    ASSERT_EQ(r.records.size(), 4u);
    const CaseRecord& crash = r.records[2];
    EXPECT_EQ(crash.kind, FailureKind::crash);
    EXPECT_NE(crash.message.find("SIGABRT"), std::string::npos);
    EXPECT_FALSE(crash.family.empty());
    EXPECT_TRUE(file_exists(crash.repro + "/mesh.vtk")) << crash.repro;
    EXPECT_EQ(r.summary.failures.at("crash"), 1);
    // Read back, the crash record keeps its reproducer: nothing is recovered twice.
    ro.cases = 4;
    EXPECT_EQ(run_campaign(load_config(dir), ro, sxmpvo()).recovered_crashes, 0);
}

// A source that aborts on case 1, as a failed VO_CHECK would.
class AbortingSource : public OrderSource {
  public:
    std::string label() const override { return "aborting"; }
    bool reports_cycles() const override { return false; }
    std::string verify_option() const override { return ""; }
    OrderOutcome order(const Topology& topo, const View& view, const Camera& cam) override {
        if (++calls_ == 2) std::abort();
        return inner_->order(topo, view, cam);
    }

  private:
    std::unique_ptr<OrderSource> inner_ = make_sorter_source("sxmpvo");
    int calls_ = 0;
};

TEST(CampaignRunDeathTest, TheCrashHandlerRecordsTheCaseThatCrashed) {
    const std::string dir = test::scratch_dir() + "/c";
    RunOptions o = options(dir, 4);
    o.workers = 1;
    EXPECT_DEATH(run_campaign(test::tiny_config(), o,
                              [](unsigned) { return std::make_unique<AbortingSource>(); }),
                 "");
    ResultsFile f = read_results(dir + "/results.jsonl");
    ASSERT_EQ(f.records.size(), 2u);
    EXPECT_EQ(f.records[0].kind, FailureKind::none);
    EXPECT_EQ(f.records[1].index, 1);
    EXPECT_EQ(f.records[1].kind, FailureKind::crash);
    EXPECT_NE(f.records[1].message.find("SIGABRT"), std::string::npos);
    EXPECT_EQ(f.records[1].crash_phase, "check");
}

// A crash inside a family's generator: the reproducer is the generator's command.
TEST(CampaignRun, AGeneratorCrashKeepsTheGenerateCommand) {
    const std::string dir = test::scratch_dir() + "/c";
    run_campaign(test::tiny_config(), options(dir, 1), sxmpvo());
    AppendLog(dir + "/results.jsonl")
        .append(crash_line(1, "SIGABRT", "generate", "visorder gen helix --seed 3"));
    RunOptions ro = options(dir, 2);
    ro.resume = true;
    CampaignResult r = run_campaign(load_config(dir), ro, sxmpvo());
    EXPECT_EQ(r.recovered_crashes, 1);
    EXPECT_EQ(r.ran, 0);
    const CaseRecord& crash = r.records.at(1);
    EXPECT_EQ(crash.kind, FailureKind::crash);
    EXPECT_FALSE(file_exists(crash.repro + "/mesh.vtk"));
    EXPECT_EQ(crash.family, case_spec(test::tiny_config(), 1).family);
    EXPECT_NE(read_text(crash.repro + "/README.txt").find("visorder gen helix --seed 3"),
              std::string::npos);
}

TEST(CampaignRun, ShardsMergeIntoTheWholeCampaign) {
    const std::string base = test::scratch_dir();
    CampaignConfig c = test::tiny_config(11);
    CampaignResult whole = run_campaign(c, options(base + "/whole", 8), sxmpvo());
    std::vector<std::string> dirs;
    for (int k = 0; k < 2; ++k) {
        CampaignConfig s = c;
        s.shard = k, s.shards = 2;
        dirs.push_back(base + "/shard" + std::to_string(k));
        RunOptions o = options(dirs.back(), 8);
        o.workers = 1;
        CampaignResult r = run_campaign(s, o, sxmpvo());
        for (const CaseRecord& rec : r.records) EXPECT_EQ(rec.index % 2, k);
    }
    MergeResult m = merge_campaigns(dirs);
    EXPECT_TRUE(m.notes.empty());
    EXPECT_EQ(m.duplicates, 0);
    ASSERT_EQ(m.records.size(), whole.records.size());
    for (std::size_t k = 0; k < m.records.size(); ++k) {
        EXPECT_EQ(m.records[k].index, whole.records[k].index);
        EXPECT_EQ(m.records[k].family, whole.records[k].family);
        EXPECT_EQ(m.records[k].outcome, whole.records[k].outcome);
        EXPECT_EQ(m.records[k].cells, whole.records[k].cells);
        EXPECT_EQ(m.records[k].violating_pixels, whole.records[k].violating_pixels);
    }
    EXPECT_EQ(m.summary.cases, 8);
    // A missing shard is noted; another campaign is refused.
    EXPECT_FALSE(merge_campaigns({dirs[0]}).problems.empty());
    CampaignConfig other = c;
    other.seed = 12;
    run_campaign(other, options(base + "/other", 2), sxmpvo());
    EXPECT_THROW(merge_campaigns({dirs[0], base + "/other"}), InputError);
}

TEST(CampaignRun, TimeBudgetStopsTakingCases) {
    RunOptions o = options(test::scratch_dir() + "/t", -1);
    o.seconds = 0.2;
    CampaignResult r = run_campaign(test::tiny_config(), o, sxmpvo());
    EXPECT_GT(r.ran, 0);
    EXPECT_EQ(r.summary.cases, r.ran);
    RunOptions none = options(test::scratch_dir() + "/n", -1);
    EXPECT_THROW(run_campaign(test::tiny_config(), none, sxmpvo()), UsageError);
}

TEST(CampaignSummary, CountsPerFamilyOutcomeAndKind) {
    std::vector<CaseRecord> rs(4);
    rs[0].family = "a", rs[0].outcome = Outcome::pass, rs[0].cells = 5, rs[0].view_name = "lattice";
    rs[1].family = "a", rs[1].outcome = Outcome::fail, rs[1].kind = FailureKind::violations;
    rs[2].family = "b", rs[2].outcome = Outcome::cyclic, rs[2].view_name = "special:ring";
    rs[3].family = "b", rs[3].outcome = Outcome::fail, rs[3].kind = FailureKind::violations,
    rs[3].rays = 10;
    rs[0].bound_use = {{"orient3d", 0.25}}, rs[3].bound_use = {{"orient3d", 0.5}, {"arrow", 0.125}};
    Summary s = summarize(rs);
    EXPECT_EQ(s.bound_use.at("orient3d"), 0.5); // the largest over the cases
    EXPECT_EQ(s.bound_use.at("arrow"), 0.125);
    EXPECT_EQ(s.cases, 4);
    EXPECT_EQ(s.pass, 1);
    EXPECT_EQ(s.fail, 2);
    EXPECT_EQ(s.failures.at("violations"), 2);
    EXPECT_EQ(s.families.at("a").cells, 5);
    EXPECT_EQ(s.families.at("b").cyclic, 1);
    EXPECT_EQ(s.views.at("special"), 1);
    EXPECT_EQ(s.rays, 10u);
    std::string text = summary_text(s, CampaignConfig{});
    EXPECT_NE(text.find("violations 2"), std::string::npos) << text;
    EXPECT_NE(text.find("as a share of its bound: orient3d 0.500 arrow 0.125"), std::string::npos)
        << text;
}

#endif
