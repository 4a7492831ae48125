#include "report.h"

#include "format.h"

#include <cmath>

namespace vo::cli {

namespace {

int64_t file_id(const Topology& topo, int32_t cell) {
    return topo.mesh().file_id(static_cast<std::size_t>(cell));
}

std::string tri_text(const int32_t v[3]) {
    std::string s(1, '(');
    for (int k = 0; k < 3; ++k) (s += k ? " " : "") += std::to_string(v[k]);
    return s += ')';
}

void write_tri_json(JsonWriter& w, const int32_t v[3]) {
    w.begin_array().value(v[0]).value(v[1]).value(v[2]).end_array();
}

const char* kind_name(Relation::Kind k) {
    return k == Relation::Kind::mpvo ? "mpvo" : "pn";
}

} // namespace

std::string exact_text(const ExactStats& s) {
    std::string parts;
    for (int k = 0; k < kPredicateKinds; ++k) {
        if (s.uncertain[static_cast<std::size_t>(k)] == 0) continue;
        parts += (parts.empty() ? "" : ", ") +
                 std::string(to_string(static_cast<PredicateKind>(k))) + " " +
                 group(static_cast<int64_t>(s.uncertain[static_cast<std::size_t>(k)]));
    }
    std::string total = group(static_cast<int64_t>(s.total()));
    return parts.empty() ? total : total + " (" + parts + ")";
}

void write_exact_json(JsonWriter& w, const ExactStats& s) {
    w.begin_object().field("total", s.total());
    for (int k = 0; k < kPredicateKinds; ++k)
        w.field(to_string(static_cast<PredicateKind>(k)), s.uncertain[static_cast<std::size_t>(k)]);
    w.end_object();
}

std::string sort_stats_text(const SortStats& s) {
    double nlog = s.n > 1 ? static_cast<double>(s.n) / std::log2(static_cast<double>(s.n)) : 0;
    std::string t;
    t += row("n (cells)", group(s.n));
    t += row("n / log2 n", group(std::llround(nlog)));
    if (s.abuffer_skipped) {
        t += row("A-buffer", "skipped (convex connected mesh, or mpvo: MPVO arrows only)");
    } else {
        t += row("b (exterior triangles)", group(s.b));
        t += row("a (fragments)", group(s.a));
        t += row("w*h (A-buffer pixels)", group(s.wh) + " in " + plural(s.tiles, "tile", "tiles"));
        t += row("PN relations", group(s.pn_relations) + " (" + group(s.pn_pairs) +
                                     " pairs before removing duplicates)");
        t += row("insertions at the head",
                 format_percent(s.head_insertions, s.a) + " (" + group(s.head_insertions) + ")");
    }
    t += row("MPVO arrows", group(s.arrows));
    t += row("I   create partial order", format_seconds(s.times.arrows));
    t += row("II  sort exterior faces", format_seconds(s.times.exterior));
    t += row("III scan faces, add PNs", format_seconds(s.times.abuffer));
    t += row("IV  DFS", format_seconds(s.times.dfs));
    if (s.times.cycles > 0) t += row("cycles (SCC, witnesses)", format_seconds(s.times.cycles));
    t += row("total", format_seconds(s.times.total()));
    t += row("peak memory (sorter)", format_bytes(s.peak_bytes));
    t += row("exact fallbacks", exact_text(s.exact));
    if (s.pix.anomalies > 0)
        t += row("PIX anomalies", group(s.pix.anomalies) + " lists do not alternate back/front");
    return t;
}

void write_sort_stats_json(JsonWriter& w, const SortStats& s) {
    w.begin_object();
    w.field("n", s.n).field("b", s.b).field("a", s.a).field("wh", s.wh).field("tiles", s.tiles);
    w.field("pn_relations", s.pn_relations).field("pn_pairs", s.pn_pairs);
    w.field("head_insertions", s.head_insertions);
    w.field("head_insertion_fraction",
            s.a > 0 ? static_cast<double>(s.head_insertions) / static_cast<double>(s.a) : 0.0);
    w.field("arrows", s.arrows).field("sinks", s.sinks);
    w.field("abuffer_skipped", s.abuffer_skipped);
    w.field("cyclic_components", s.cyclic_components).field("broken_relations", s.broken_relations);
    w.key("times_s").begin_object();
    w.field("arrows", s.times.arrows).field("exterior", s.times.exterior);
    w.field("abuffer", s.times.abuffer).field("dfs", s.times.dfs).field("cycles", s.times.cycles);
    w.field("total", s.times.total()).end_object();
    w.field("peak_bytes", static_cast<uint64_t>(s.peak_bytes));
    w.key("pix").begin_object().field("fragments", s.pix.fragments);
    w.field("head_insertions", s.pix.head_insertions).field("exact_depth", s.pix.exact_depth);
    w.field("tie_groups", s.pix.tie_groups).field("anomalies", s.pix.anomalies);
    w.field("pairs", s.pix.pairs).end_object();
    w.key("exact_fallbacks");
    write_exact_json(w, s.exact);
    w.end_object();
}

std::string relation_text(const Topology& topo, const Relation& r) {
    std::string head = "cell " + std::to_string(file_id(topo, r.behind)) + " < cell " +
                       std::to_string(file_id(topo, r.front));
    if (r.kind == Relation::Kind::mpvo) {
        if (r.tri < 0) return head + ": MPVO arrow";
        return head + ": MPVO arrow across their shared triangle " +
               tri_text(topo.interior_tris()[static_cast<std::size_t>(r.tri)].v);
    }
    std::string s = head + ": PN";
    if (r.i >= 0) s += " at pixel (" + std::to_string(r.i) + ", " + std::to_string(r.j) + ")";
    if (r.back_tri >= 0 && r.front_tri >= 0) {
        const auto& ext = topo.exterior_tris();
        s += ": its ray leaves cell " + std::to_string(file_id(topo, r.front)) +
             " through exterior triangle " + tri_text(ext[static_cast<std::size_t>(r.back_tri)].v) +
             " and enters cell " + std::to_string(file_id(topo, r.behind)) +
             " through exterior triangle " + tri_text(ext[static_cast<std::size_t>(r.front_tri)].v);
    }
    return s;
}

void write_relation_json(JsonWriter& w, const Topology& topo, const Relation& r) {
    w.begin_object().field("kind", kind_name(r.kind));
    w.field("behind", file_id(topo, r.behind)).field("front", file_id(topo, r.front));
    if (r.kind == Relation::Kind::mpvo) {
        if (r.tri >= 0) {
            w.key("triangle");
            write_tri_json(w, topo.interior_tris()[static_cast<std::size_t>(r.tri)].v);
        }
    } else {
        w.key("pixel").begin_array().value(r.i).value(r.j).end_array();
        const auto& ext = topo.exterior_tris();
        if (r.back_tri >= 0) {
            w.key("front_cell_exit_triangle");
            write_tri_json(w, ext[static_cast<std::size_t>(r.back_tri)].v);
        }
        if (r.front_tri >= 0) {
            w.key("behind_cell_entry_triangle");
            write_tri_json(w, ext[static_cast<std::size_t>(r.front_tri)].v);
        }
    }
    w.end_object();
}

std::string cycle_text(const Topology& topo, const Cycle& c, std::size_t index) {
    std::string cells;
    for (int32_t cell : c.cells) cells += std::to_string(file_id(topo, cell)) + " < ";
    if (!c.cells.empty()) cells += std::to_string(file_id(topo, c.cells.front()));
    std::string s = "  cycle " + std::to_string(index + 1) + ": " + cells + " (" +
                    plural(static_cast<int64_t>(c.cells.size()), "cell", "cells") +
                    ", component of " + group(c.component_size) + ", " +
                    (c.verified ? "verified exactly" : "NOT verified") + ")\n";
    for (const Relation& r : c.steps) s += "    " + relation_text(topo, r) + "\n";
    return s;
}

void write_cycle_json(JsonWriter& w, const Topology& topo, const Cycle& c) {
    w.begin_object().key("cells").begin_array();
    for (int32_t cell : c.cells) w.value(file_id(topo, cell));
    w.end_array().field("component_size", c.component_size).field("verified", c.verified);
    w.key("steps").begin_array();
    for (const Relation& r : c.steps) write_relation_json(w, topo, r);
    w.end_array().end_object();
}

std::string cycles_text(const Topology& topo, const SortResult& r) {
    if (!r.cyclic()) return "  cycles: none\n";
    const SortStats& s = r.stats;
    std::string t =
        "  cycles: " + plural(s.cyclic_components, "cyclic component", "cyclic components") + ", " +
        plural(static_cast<int64_t>(r.cycles.size()), "witness cycle", "witness cycles") +
        " shown\n";
    for (std::size_t k = 0; k < r.cycles.size(); ++k) t += cycle_text(topo, r.cycles[k], k);
    t += "  broken to complete the order: " + plural(s.broken_relations, "relation", "relations") +
         "\n";
    for (const Relation& b : r.broken) t += "    " + relation_text(topo, b) + "\n";
    if (s.broken_relations > static_cast<int64_t>(r.broken.size())) t += "    ...\n";
    return t;
}

void write_cycles_members(JsonWriter& w, const Topology& topo, const SortResult& r) {
    w.field("cyclic", r.cyclic()).field("cyclic_components", r.stats.cyclic_components);
    w.key("cycles").begin_array();
    for (const Cycle& c : r.cycles) write_cycle_json(w, topo, c);
    w.end_array().field("broken_relations", r.stats.broken_relations);
    w.key("broken").begin_array();
    for (const Relation& b : r.broken) write_relation_json(w, topo, b);
    w.end_array();
}

namespace {

std::string pair_text(const Mesh& m, const OverlapPair& p) {
    std::string a = std::to_string(m.file_id(static_cast<std::size_t>(p.a))),
                b = std::to_string(m.file_id(static_cast<std::size_t>(p.b)));
    std::string tri =
        std::to_string(p.tri[0]) + " " + std::to_string(p.tri[1]) + " " + std::to_string(p.tri[2]);
    if (p.kind == OverlapPair::Kind::coincident)
        return "cells " + a + " and " + b + ": the exterior face (points " + tri + ") of " + a +
               " lies on a face of " + b + ", both cells on the same side";
    return "cells " + a + " and " + b + ": the exterior face (points " + tri + ") of " + a +
           " enters the interior of " + b;
}

} // namespace

std::string overlaps_text(const Mesh& m, const OverlapReport& r, const std::string& label) {
    std::string t;
    if (r.ok()) {
        t = row(label, "none (exact: " + group(r.exterior_tris) + " exterior triangles against " +
                           group(r.candidates) + " nearby cells, " + format_seconds(r.seconds) +
                           ")");
    } else {
        t = row(label, plural(r.pairs, "pair", "pairs") + (r.pairs_truncated ? " or more" : "") +
                           ": the mesh is invalid (no order is right)");
        for (const OverlapPair& p : r.first) t += "    " + pair_text(m, p) + "\n";
    }
    if (r.unchecked_cells > 0)
        t += row("unchecked cells", group(r.unchecked_cells) +
                                        " non-convex cells not star-shaped from their vertex "
                                        "average (their interiors were not tested)");
    return t;
}

void write_overlaps_json(JsonWriter& w, const Mesh& m, const OverlapReport& o) {
    w.begin_object().field("pairs", o.pairs);
    w.field("pairs_truncated", o.pairs_truncated).field("exterior_triangles", o.exterior_tris);
    w.field("candidates", o.candidates).field("unchecked_cells", o.unchecked_cells);
    w.field("seconds", o.seconds).key("examples").begin_array();
    for (const OverlapPair& p : o.first) {
        w.begin_object().key("cells").begin_array();
        w.value(m.file_id(static_cast<std::size_t>(p.a)));
        w.value(m.file_id(static_cast<std::size_t>(p.b))).end_array();
        w.field("kind", OverlapPair::kind_name(p.kind));
        w.key("exterior_triangle").begin_array();
        for (int32_t v : p.tri) w.value(v);
        w.end_array().end_object();
    }
    w.end_array().end_object();
}

} // namespace vo::cli
