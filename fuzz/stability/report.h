#pragma once
// The stability report as text (one table per sweep, then the checks), JSON and CSV.
#include "core/json.h"
#include "stability/stability.h"

#include <string>
#include <vector>

namespace vo::stability {

// The human-readable report: per sweep a table (one row per case: parameter, order violations
// and image error against the oracle, exact-fallback counts of the sorter and the renderer,
// verdict and time, for the exact and the float-only variant), then the checks.
std::string format_text(const Report& r, const std::vector<Check>& checks);
// {"options", "geometry": [...], "views": [...], "integration": [...], "checks": [...], "ok"}.
void write_json(JsonWriter& w, const Report& r, const std::vector<Check>& checks);
// One row per case with every number (for plots and spreadsheets).
std::string format_csv(const std::vector<OrderCase>& cases);
std::string format_csv(const std::vector<IntegrationCase>& cases);

} // namespace vo::stability
