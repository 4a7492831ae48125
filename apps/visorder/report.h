#pragma once
// Report pieces shared by the commands: sort statistics (the paper's Tables 1 and 3), exact
// fallback counters, and cycles with their evidence, as text and as JSON. Cells are named by the
// mesh file's own ids (Mesh::file_id), triangles by their point ids (0-based).
#include "core/json.h"
#include "mesh/overlap_check.h"
#include "mesh/topology.h"
#include "sort/sorter.h"

#include <string>
#include <vector>

namespace vo::cli {

// "0" or "12 (orient3d 10, arrow 2)".
std::string exact_text(const ExactStats& s);
void write_exact_json(JsonWriter& w, const ExactStats& s); // {"total": , "orient3d": , ...}

// Table 1 / Table 3 rows of one run.
std::string sort_stats_text(const SortStats& s);
void write_sort_stats_json(JsonWriter& w, const SortStats& s);

// One relation "A < B" with its evidence, in one line.
std::string relation_text(const Topology& topo, const Relation& r);
void write_relation_json(JsonWriter& w, const Topology& topo, const Relation& r);

// A cycle: a header line and one indented line per step.
std::string cycle_text(const Topology& topo, const Cycle& c, std::size_t index);
void write_cycle_json(JsonWriter& w, const Topology& topo, const Cycle& c);

// Cycles found and relations broken in one run, as text ("cycles: none\n" when acyclic) or as
// the JSON members "cyclic", "cyclic_components", "cycles", "broken_relations", "broken".
std::string cycles_text(const Topology& topo, const SortResult& r);
void write_cycles_members(JsonWriter& w, const Topology& topo, const SortResult& r);

// The exact overlap check (info --check, render --check): rows of text, and its JSON object.
std::string overlaps_text(const Mesh& m, const OverlapReport& r,
                          const std::string& label = "overlapping cells");
void write_overlaps_json(JsonWriter& w, const Mesh& m, const OverlapReport& o);

} // namespace vo::cli
