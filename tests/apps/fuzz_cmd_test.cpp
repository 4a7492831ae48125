// End-to-end: visorder fuzz campaigns, resume, shards and merge, JUnit, reproducers that replay
// (also with `visorder verify`), a user's sorter through --order-cmd, and bad usage.
#ifdef VISORDER_WITH_CAMPAIGN
#include "tool.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace vo;
using namespace vo::test;

namespace {

// Tiny cases: small meshes and images.
std::vector<std::string> campaign(const std::string& out, int cases,
                                  std::vector<std::string> more = {}) {
    std::vector<std::string> a = {
        "fuzz",    "--out", out,           "--cases", std::to_string(cases),
        "--sizes", "12,16", "--max-cells", "320"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

int count_of(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

// The first reproducer folder of a campaign.
std::string first_repro(const std::string& out) {
    std::vector<std::string> dirs;
    for (const auto& e : std::filesystem::directory_iterator(out + "/repro"))
        dirs.push_back(e.path().string());
    std::sort(dirs.begin(), dirs.end());
    return dirs.empty() ? "" : dirs.front();
}

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

} // namespace

TEST(FuzzCmd, RunsACampaignWithResultsSummaryAndJunit) {
    std::string out = scratch("c"), junit = scratch("fuzz.xml");
    RunResult r = run_visorder(campaign(out, 6, {"--junit", junit, "--json"}));
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "cases"), 6);
    EXPECT_EQ(number_at(j, "fail"), 0);
    EXPECT_GT(number_at(j, "cases_per_second"), 0);
    EXPECT_GE(number_at(j, "cpu_seconds"), 0);
    std::string results = read_file(out + "/results.jsonl");
    EXPECT_EQ(count_of(results, "{\"start\":"), 6);
    EXPECT_EQ(count_of(results, "{\"index\":"), 6);
    EXPECT_TRUE(file_exists(out + "/summary.json"));
    EXPECT_NE(read_file(out + "/summary.txt").find("cases/s"), std::string::npos);
    std::string xml = read_file(junit);
    EXPECT_EQ(count_of(xml, "<testcase "), 6);
    EXPECT_EQ(count_of(xml, "<failure"), 0);
    RunResult text = run_visorder(campaign(scratch("t"), 2));
    EXPECT_EXIT_CODE(text, 0);
    EXPECT_NE(text.out.find("outcomes:"), std::string::npos) << text.out;
}

TEST(FuzzCmd, ResumeContinuesAndRefusesConflicts) {
    std::string out = scratch("c");
    EXPECT_EXIT_CODE(run_visorder(campaign(out, 4)), 0);
    EXPECT_EXIT_CODE(run_visorder(campaign(out, 4)), 2); // holds a campaign already
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--out", out, "--resume", "--seed", "3"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--out", scratch("none"), "--resume", "--cases", "2"}),
                     2);
    RunResult r = run_visorder({"fuzz", "--out", out, "--resume", "--cases", "7", "--json"});
    EXPECT_EXIT_CODE(r, 0);
    EXPECT_EQ(number_at(parse_json(r), "cases"), 7);
    EXPECT_EQ(count_of(read_file(out + "/results.jsonl"), "{\"index\":"), 7);
}

TEST(FuzzCmd, ShardsMergeIntoOneSummary) {
    std::string a = scratch("s0"), b = scratch("s1");
    EXPECT_EXIT_CODE(run_visorder(campaign(a, 6, {"--shard", "0/2"})), 0);
    EXPECT_EXIT_CODE(run_visorder(campaign(b, 6, {"--shard", "1/2", "--threads", "1"})), 0);
    std::string junit = scratch("m.xml");
    RunResult m = run_visorder({"fuzz", "--merge", a, b, "--json", "--junit", junit});
    EXPECT_EXIT_CODE(m, 0);
    EXPECT_EQ(number_at(parse_json(m), "cases"), 6);
    EXPECT_EQ(count_of(read_file(junit), "<testcase "), 6);
    RunResult half = run_visorder({"fuzz", "--merge", a});
    EXPECT_EXIT_CODE(half, 0);
    EXPECT_NE(half.err.find("shard 1/2 missing"), std::string::npos) << half.err;
}

TEST(FuzzCmd, ClusterMergeNamesIncompleteShardsAndWritesAMergeFolder) {
    const std::string shards = scratch("shards"), merged = scratch("merged");
    for (int k : {0, 1})
        EXPECT_EXIT_CODE(run_visorder(campaign(shards + "/shard-" + std::to_string(k) + "-of-3", 9,
                                               {"--shard", std::to_string(k) + "/3"})),
                         0);
    // Shard 2 has not started: the merge says so, and --require-complete fails (exit 3).
    RunResult part = run_visorder({"fuzz", "--merge", shards, "--out", merged});
    EXPECT_EXIT_CODE(part, 0);
    EXPECT_NE(part.err.find("shard 2/3 missing"), std::string::npos) << part.err;
    EXPECT_NE(part.out.find("merge: INCOMPLETE"), std::string::npos) << part.out;
    RunResult strict = run_visorder({"fuzz", "--merge", shards, "--require-complete", "--json"});
    EXPECT_EXIT_CODE(strict, 3);
    EXPECT_FALSE(member_at(parse_json(strict), "complete")->as_bool());
    EXPECT_EQ(number_at(parse_json(strict), "planned_cases"), 9);
    // The last shard arrives; the same merge, run again, is complete and rewrites the folder.
    EXPECT_EXIT_CODE(run_visorder(campaign(shards + "/shard-2-of-3", 9, {"--shard", "2/3"})), 0);
    RunResult full =
        run_visorder({"fuzz", "--merge", shards, "--out", merged, "--require-complete", "--json"});
    EXPECT_EXIT_CODE(full, 0);
    Json j = parse_json(full);
    EXPECT_TRUE(member_at(j, "complete")->as_bool());
    EXPECT_EQ(number_at(j, "cases"), 9);
    ASSERT_EQ(member_at(j, "shards")->as_array().size(), 3u);
    EXPECT_GT(number_at(member_at(j, "shards")->as_array()[0], "cases_per_second"), 0);
    EXPECT_EQ(count_of(read_file(merged + "/results.jsonl"), "{\"index\":"), 9);
    EXPECT_NE(read_file(merged + "/summary.txt").find("merge: complete"), std::string::npos);
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--merge", shards, "--out", shards + "/shard-0-of-3"}),
                     2);
}

TEST(FuzzCmd, ResumableStartsOrContinuesTheSameCampaign) {
    const std::string out = scratch("r");
    EXPECT_EXIT_CODE(run_visorder(campaign(out, 3, {"--shard", "1/2", "--resumable"})), 0);
    // Run again (a requeued job) with a larger bound: only the new cases run.
    RunResult again = run_visorder(campaign(out, 8, {"--shard", "1/2", "--resumable", "--json"}));
    EXPECT_EXIT_CODE(again, 0);
    EXPECT_EQ(number_at(parse_json(again), "cases"), 4);
    EXPECT_EQ(count_of(read_file(out + "/results.jsonl"), "{\"start\":"), 4);
    RunResult other = run_visorder(campaign(out, 8, {"--shard", "0/2", "--resumable"}));
    EXPECT_EXIT_CODE(other, 2);
    EXPECT_NE(other.err.find("--shard differ"), std::string::npos) << other.err;
    EXPECT_EXIT_CODE(run_visorder(campaign(out, 8, {"--resume", "--resumable"})), 2);
}

TEST(FuzzCmd, BrokenSorterIsCaughtAndItsReproducerReplays) {
    std::string out = scratch("m"), junit = scratch("m.xml");
    RunResult r = run_visorder(campaign(out, 8, {"--sorter", "mutant-arrows", "--junit", junit}));
    EXPECT_EXIT_CODE(r, 1);
    EXPECT_NE(r.out.find("FAIL case"), std::string::npos) << r.out;
    EXPECT_GT(count_of(read_file(junit), "<failure"), 0);
    std::string dir = first_repro(out);
    ASSERT_FALSE(dir.empty());
    for (const char* f : {"mesh.vtk", "view.json", "order.txt", "case.json", "README.txt",
                          "regression_test.cpp.txt"})
        EXPECT_TRUE(file_exists(dir + "/" + f)) << f;
    EXPECT_NE(read_file(dir + "/README.txt").find("visorder fuzz --replay " + dir),
              std::string::npos);
    RunResult replay = run_visorder({"fuzz", "--replay", dir, "--json"});
    EXPECT_EXIT_CODE(replay, 1);
    EXPECT_TRUE(member_at(parse_json(replay), "same_failure")->as_bool()) << replay.out;
}

TEST(FuzzCmd, MpvoReproducerFailsVerifyToo) {
    std::string out = scratch("p");
    RunResult r = run_visorder(
        campaign(out, 12, {"--sorter", "mpvo", "--families", "slabs", "--views", "perspective"}));
    EXPECT_EXIT_CODE(r, 1);
    std::string dir = first_repro(out);
    ASSERT_FALSE(dir.empty());
    RunResult v = run_visorder({"verify", dir + "/mesh.vtk", "--view", dir + "/view.json",
                                "--sorter", "mpvo", "--no-images"});
    EXPECT_EXIT_CODE(v, 1);
    EXPECT_EXIT_CODE(
        run_visorder({"verify", dir + "/mesh.vtk", "--view", dir + "/view.json", "--no-images"}),
        0);
}

TEST(FuzzCmd, OrderCmdTestsTheUsersSorter) {
    const std::string bin = quoted(VISORDER_BIN);
    const std::string good = bin + " sort {mesh} --view {view} --order {order} --allow-cycles";
    RunResult ok = run_visorder(campaign(scratch("good"), 5, {"--order-cmd", good, "--json"}));
    EXPECT_EXIT_CODE(ok, 0);
    EXPECT_EQ(number_at(parse_json(ok), "fail"), 0) << ok.out;
    // Their sorter reverses the order: violations, with the failing order saved.
    const std::string reversed =
        bin +
        " sort {mesh} --view {view} --order {order}.t --allow-cycles && tac {order}.t > {order}";
    std::string out = scratch("rev");
    RunResult bad = run_visorder(campaign(
        out, 6,
        {"--order-cmd", reversed, "--families", "slabs", "--json", "--shrink-seconds", "0.5"}));
    EXPECT_EXIT_CODE(bad, 1);
    EXPECT_GT(number_at(parse_json(bad), "failures.violations"), 0) << bad.out;
    std::string dir = first_repro(out);
    ASSERT_FALSE(dir.empty());
    EXPECT_NE(read_file(dir + "/README.txt").find("--order order.txt"), std::string::npos);
    EXPECT_EXIT_CODE(run_visorder({"verify", dir + "/mesh.vtk", "--view", dir + "/view.json",
                                   "--order", dir + "/order.txt", "--no-images"}),
                     1);
    // A program that fails, or writes nothing.
    RunResult broken = run_visorder(
        campaign(scratch("f"), 2,
                 {"--order-cmd", "echo oops >&2; exit 3 # {order}", "--json", "--no-shrink"}));
    EXPECT_EXIT_CODE(broken, 1);
    EXPECT_EQ(number_at(parse_json(broken), "failures.sorter_error"), 2);
    RunResult none = run_visorder(
        campaign(scratch("n"), 1, {"--order-cmd", "true {order}", "--json", "--no-shrink"}));
    EXPECT_EQ(number_at(parse_json(none), "failures.sorter_error"), 1);
    EXPECT_EXIT_CODE(
        run_visorder(campaign(scratch("x"), 1, {"--order-cmd", "mysorter {mesh} {view}"})), 2);
}

// A user's sorter that reports its cycles ({cycles}): ours, its JSON converted to the cycle file
// format; then one that says "cyclic" without a witness, and one whose witness is wrong.
TEST(FuzzCmd, OrderCmdCycleFilesAreJudged) {
    const std::string bin = quoted(VISORDER_BIN);
    const std::string conv = scratch("to_cycles.py");
    {
        std::ofstream py(conv);
        py << "import json, sys\n"
              "d = json.load(open(sys.argv[1]))\n"
              "with open(sys.argv[2], 'w') as out:\n"
              "    for c in d['cycles']:\n"
              "        steps = [{'pn': s['pixel']} if s['kind'] == 'pn' else {'mpvo': "
              "s['triangle']}"
              " for s in c['steps']]\n"
              "        shift = int(sys.argv[3]) if len(sys.argv) > 3 else 0\n"
              "        for s in steps:\n"
              "            if 'pn' in s: s['pn'][0] += shift\n"
              "        out.write(json.dumps({'cycle': c['cells'], 'steps': steps}) + '\\n')\n";
    }
    const std::string sort = bin +
                             " sort {mesh} --view {view} --order {order} --allow-cycles --json"
                             " > {order}.json";
    auto run = [&](const std::string& cmd, const std::string& name) {
        return run_visorder(campaign(scratch(name), 8,
                                     {"--order-cmd", cmd, "--families", "sticks", "--views",
                                      "special", "--json", "--no-shrink"}));
    };
    RunResult ok = run(sort + " && python3 " + quoted(conv) + " {order}.json {cycles}", "ok");
    EXPECT_EXIT_CODE(ok, 0);
    Json j = parse_json(ok);
    EXPECT_EQ(number_at(j, "fail"), 0) << ok.out;
    EXPECT_GT(number_at(j, "cyclic"), 0) << ok.out;
    RunResult none = run(sort + " && echo '{\"cyclic\":true}' > {cycles}", "none");
    EXPECT_EXIT_CODE(none, 1);
    EXPECT_EQ(number_at(parse_json(none), "failures.cycle_no_witness"), 8) << none.out;
    RunResult wrong =
        run(sort + " && python3 " + quoted(conv) + " {order}.json {cycles} 7", "wrong");
    EXPECT_EXIT_CODE(wrong, 1);
    EXPECT_GT(number_at(parse_json(wrong), "failures.cycle_unverified"), 0) << wrong.out;
    RunResult silent = run(sort + " # {cycles}", "silent"); // names {cycles}, writes nothing
    EXPECT_EXIT_CODE(silent, 1);
    EXPECT_GT(number_at(parse_json(silent), "failures.cycle_missed"), 0) << silent.out;
    RunResult junk = run(sort + " && echo nope > {cycles}", "junk");
    EXPECT_GT(number_at(parse_json(junk), "failures.sorter_error"), 0) << junk.out;
}

// --audit re-decides every float decision exactly: none disagrees for the real filters; a bound
// seeded 4x too small (mutant-bound-predicates) is a failure of kind audit with audit.json.
TEST(FuzzCmd, AuditFindsASeededFilterBug) {
    RunResult ok = run_visorder(campaign(scratch("a"), 6, {"--audit", "--json"}));
    EXPECT_EXIT_CODE(ok, 0);
    Json j = parse_json(ok);
    EXPECT_EQ(number_at(j, "audited"), 6);
    EXPECT_GT(number_at(j, "audited_decisions"), 1000);
    // The share of each bound the errors used: some, and within the derived bounds.
    const Json* use = member_at(j, "bound_use");
    ASSERT_TRUE(use && use->is_object() && !use->as_object().empty()) << ok.out;
    for (const auto& [kind, share] : use->as_object()) {
        EXPECT_GT(share.as_number(), 0.0) << kind;
        EXPECT_LE(share.as_number(), 1.0) << kind;
    }
    std::string out = scratch("m");
    RunResult bad = run_visorder(campaign(
        out, 40, {"--audit", "--sorter", "mutant-bound-predicates", "--json", "--no-shrink"}));
    EXPECT_EXIT_CODE(bad, 1);
    Json jb = parse_json(bad);
    EXPECT_GT(number_at(jb, "failures.audit"), 0) << bad.out;
    double most = 0; // the seeded bound was overrun somewhere
    if (const Json* u = member_at(jb, "bound_use"))
        for (const auto& [kind, share] : u->as_object()) most = std::max(most, share.as_number());
    EXPECT_GT(most, 1.0) << bad.out;
    std::string dir = first_repro(out);
    ASSERT_FALSE(dir.empty());
    Json audit = Json::parse(read_file(dir + "/audit.json"), "audit.json");
    EXPECT_TRUE(audit.find("inputs") && audit.find("inputs")->is_array());
    EXPECT_NE(read_file(dir + "/regression_test.cpp.txt").find("set_audit(true)"),
              std::string::npos);
    RunResult replay = run_visorder({"fuzz", "--replay", dir});
    EXPECT_EXIT_CODE(replay, 1);
    EXPECT_NE(replay.out.find("audit"), std::string::npos) << replay.out;
    EXPECT_EXIT_CODE(run_visorder(campaign(scratch("s"), 1, {"--audit-share", "2"})), 2);
}

// The self-test: a mutant killed, the controls clean, the table's columns; a mutant that a
// setting cannot see (top-left rule without lattice views) makes it fail.
TEST(FuzzCmd, SelfTestMeasuresASetting) {
    RunResult r =
        run_visorder({"fuzz", "--self-test", "--cases", "20", "--sizes", "12,16", "--max-cells",
                      "320", "--mutants", "mutant-arrows,mutant-rect", "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "killed"), 2);
    EXPECT_EQ(number_at(j, "mutation_score"), 1);
    EXPECT_GE(number_at(j, "median_seconds_to_kill"), 0);
    const Json* rows = j.find("mutants");
    ASSERT_TRUE(rows && rows->is_array());
    EXPECT_EQ(rows->as_array().size(), 4u);        // sxmpvo, mutant-none, the two mutants
    const Json* use = j.find("control_bound_use"); // of the cases the default share audits
    ASSERT_TRUE(use && use->is_object());
    for (const auto& [kind, share] : use->as_object()) {
        EXPECT_GT(share.as_number(), 0.0) << kind;
        EXPECT_LE(share.as_number(), 1.0) << kind;
    }
    RunResult audited =
        run_visorder({"fuzz", "--self-test", "--cases", "6", "--sizes", "12", "--max-cells", "100",
                      "--audit", "--mutants", "mutant-arrows"});
    EXPECT_EXIT_CODE(audited, 0);
    EXPECT_NE(audited.out.find("bound use of sxmpvo's audited cases"), std::string::npos)
        << audited.out;
    RunResult text = run_visorder({"fuzz", "--self-test", "--cases", "6", "--sizes", "12",
                                   "--max-cells", "100", "--families", "block", "--views",
                                   "perspective", "--mutants", "mutant-topleft"});
    EXPECT_EXIT_CODE(text, 1);
    EXPECT_NE(text.out.find("SURVIVED"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("mutation score 0/1"), std::string::npos) << text.out;
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--self-test", "--mutants", "mutant-bogus"}), 2);
}

TEST(FuzzCmd, BadUsage) {
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--cases", "2"}), 2); // no --out
    for (std::vector<std::string> extra :
         std::vector<std::vector<std::string>>{{"--shard", "2/2"},
                                               {"--families", "nope"},
                                               {"--sizes", "0"},
                                               {"--sorter", "bogus"},
                                               {"--views", "sideways"},
                                               {"--max-cells", "0"},
                                               {"--sorter", "mpvo", "--order-cmd", "a {order}"}}) {
        SCOPED_TRACE(extra[0]);
        EXPECT_EXIT_CODE(run_visorder(campaign(scratch("b"), 1, extra)), 2);
    }
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--merge"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--merge", scratch("nothing")}), 3);
    EXPECT_EXIT_CODE(run_visorder({"fuzz", "--replay", scratch("nothing")}), 3);
    RunResult help = run_visorder({"fuzz", "--help"});
    EXPECT_EXIT_CODE(help, 0);
    EXPECT_NE(help.out.find("--order-cmd"), std::string::npos);
}

#endif
