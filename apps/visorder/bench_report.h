#pragma once
// The reports of `visorder bench`: the aggregated table (text), the JSON document (aggregated
// and per view) and the CSV (one aggregated row per method, the input of scripts/plot_bench.py).
#include "core/json.h"
#include "oracle/bench_runner.h"

#include <array>
#include <string>
#include <vector>

namespace vo::cli {

struct BenchViewCase {
    std::string label; // "auto:1,1,1", "sphere 3/8"
    View view;
};

// Everything a report shows besides the measurements.
struct BenchRun {
    std::string mesh_path;
    int64_t cells = 0;
    std::vector<BenchViewCase> views;
    BenchOptions options;
    std::string tf_label;
    std::array<double, 3> load_start{}, load_end{}; // 1, 5, 15 minute load averages (-1: unknown)
    double read_s = 0, topology_s = 0, oracle_build_s = 0, total_s = 0;
};

// The load averages of the machine (getloadavg), -1 where unknown.
std::array<double, 3> load_average();

std::string bench_text(const BenchRun& run, const std::vector<ViewBench>& views,
                       const std::vector<MethodSummary>& summary, const BenchWorst& worst);
void write_bench_json(JsonWriter& w, const BenchRun& run, const std::vector<ViewBench>& views,
                      const std::vector<MethodSummary>& summary, const BenchWorst& worst);
// Header line and one line per method; numbers in shortest round-trip form, unknown fields empty.
std::string bench_csv(const std::vector<MethodSummary>& summary);
// The CSV header's column names, in order.
const std::vector<std::string>& bench_csv_columns();

} // namespace vo::cli
