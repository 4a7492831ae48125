// AVS UCD (.inp, ASCII), as ../shared/data/spx.inp: '#' comment lines, a header
// "npoints ncells ndata_point ndata_cell ndata_model", node lines "id x y z" (ids are arbitrary
// labels), cell lines "id material type ids..." with type pt, line, tri, quad, tet, pyr, prism,
// hex, then the node data and cell data sections: "ncomp size1 size2 ...", one "label, unit"
// line per component, and one line "id values..." per node (cell). Model data is ignored.
//
// Vertex orders: UCD lists a pyramid's apex first and its base after, VTK the base first and
// the apex last; tet, prism and hex corners are taken in the file's order. This is what VTK's
// own vtkAVSucdReader (and so ParaView) does, so cell vertex lists match what ParaView shows.
// meshio instead mirrors UCD tets, prisms and hexes (it reads UCD's convention as the mirror
// image of VTK's); mirror images only flip orientation, which the topology corrects exactly,
// and keep the face structure: a prism's two triangles and a hex's two opposite quads stay
// the first and last three (four) corners.

#include "mesh/io/cells.h"
#include "mesh/io/field.h"
#include "mesh/io/mesh_io.h"
#include "mesh/io/scanner.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

namespace vo::io {

namespace {

struct UcdType {
    const char* name;
    int vtk_type;
    int vertices;
};
constexpr UcdType kUcdTypes[] = {{"pt", 1, 1},   {"line", 3, 2}, {"tri", 5, 3},    {"quad", 9, 4},
                                 {"tet", 10, 4}, {"pyr", 14, 5}, {"prism", 13, 6}, {"hex", 12, 8}};

// Node or cell labels to 0-based indices: arithmetic when consecutive, else a sorted table.
class IdMap {
  public:
    void build(const std::vector<int64_t>& ids, const Scanner& at, const std::string& what) {
        n_ = ids.size();
        first_ = n_ > 0 ? ids[0] : 0;
        consecutive_ = true;
        for (std::size_t i = 0; i < n_ && consecutive_; ++i)
            consecutive_ = ids[i] >= first_ && offset(ids[i]) == i;
        if (consecutive_) return;
        sorted_.resize(n_);
        for (std::size_t i = 0; i < n_; ++i) sorted_[i] = {ids[i], static_cast<int64_t>(i)};
        std::sort(sorted_.begin(), sorted_.end());
        for (std::size_t i = 1; i < n_; ++i) {
            if (sorted_[i].first == sorted_[i - 1].first) {
                at.fail_at(what + " " + std::to_string(sorted_[i].second),
                           "duplicate " + what + " id " + std::to_string(sorted_[i].first));
            }
        }
    }
    int64_t find(int64_t id) const {
        if (consecutive_) {
            if (id < first_ || offset(id) >= n_) return -1;
            return static_cast<int64_t>(offset(id));
        }
        auto it = std::lower_bound(sorted_.begin(), sorted_.end(),
                                   std::pair<int64_t, int64_t>{id, INT64_MIN});
        return it != sorted_.end() && it->first == id ? it->second : -1;
    }

  private:
    // id - first_ for id >= first_, exact in unsigned arithmetic (it may not fit in int64).
    uint64_t offset(int64_t id) const {
        return static_cast<uint64_t>(id) - static_cast<uint64_t>(first_);
    }
    bool consecutive_ = true;
    int64_t first_ = 0;
    std::size_t n_ = 0;
    std::vector<std::pair<int64_t, int64_t>> sorted_;
};

class UcdReader {
  public:
    UcdReader(std::string_view bytes, const std::string& source, const ReadOptions& options)
        : sc_(bytes, source, '#'), options_(options), budget_(options.limits),
          picker_(options.scalar) {
        mesh_.source = source;
    }
    Mesh read();

  private:
    void header();
    void nodes();
    void cells();
    void cell_line(std::size_t k);
    void data(Location loc, int64_t nvalues);
    std::vector<std::string> data_labels(Location loc, int64_t nvalues, int64_t& keep,
                                         int64_t& keep_column);
    // The next record, split into tok_; at the end of the file fails with "missing KIND
    // [INDEX [of OF]]" (the message is only built then).
    std::string_view next_record(std::string_view kind, int64_t index = -1, int64_t of = -1);
    int64_t int_token(std::string_view t, std::string_view what) {
        int64_t v = 0;
        if (!parse_int(t, v)) sc_.fail("malformed " + std::string(what) + " " + quoted(t));
        return v;
    }
    double finite_token(std::string_view t, std::string_view what) {
        double v = 0;
        if (!parse_real(t, v)) sc_.fail("malformed " + std::string(what) + " " + quoted(t));
        if (!std::isfinite(v)) sc_.fail("non-finite " + std::string(what) + " " + quoted(t));
        return v;
    }

    Scanner sc_;
    const ReadOptions& options_;
    ByteBudget budget_;
    FieldPicker picker_;
    Mesh mesh_;
    int64_t npoints_ = 0, ncells_ = 0, ndata_point_ = 0, ndata_cell_ = 0, ndata_model_ = 0;
    std::vector<int64_t> node_ids_, cell_ids_;
    IdMap node_map_;
    RawCells raw_;
    std::vector<int32_t> types_;
    std::vector<std::string_view> tok_;
};

std::string_view UcdReader::next_record(std::string_view kind, int64_t index, int64_t of) {
    std::string_view r = sc_.record();
    if (r.empty()) {
        std::string what(kind);
        if (index >= 0) what.append(" ").append(std::to_string(index));
        if (of >= 0) what.append(" of ").append(std::to_string(of));
        sc_.fail("unexpected end of file: missing " + what);
    }
    split_blanks(r, tok_);
    return r;
}

void UcdReader::header() {
    next_record("the header line");
    if (tok_.size() != 5) {
        sc_.fail("the header must hold 5 numbers (points cells point-data cell-data "
                 "model-data), found " +
                 std::to_string(tok_.size()) + " fields");
    }
    const Limits& lim = options_.limits;
    const uint64_t caps[5] = {lim.max_points, lim.max_cells, 1u << 20, 1u << 20, 1u << 20};
    const char* names[5] = {"point count", "cell count", "point data size", "cell data size",
                            "model data size"};
    int64_t* dst[5] = {&npoints_, &ncells_, &ndata_point_, &ndata_cell_, &ndata_model_};
    for (int i = 0; i < 5; ++i) {
        *dst[i] = int_token(tok_[i], names[i]);
        if (*dst[i] < 0)
            sc_.fail(std::string(names[i]) + " " + std::to_string(*dst[i]) + " is negative");
        if (static_cast<uint64_t>(*dst[i]) > caps[i]) {
            sc_.fail(std::string(names[i]) + " " + std::to_string(*dst[i]) +
                     " is above the limit of " + std::to_string(caps[i]));
        }
    }
    // A node line holds at least "i x y z\n", a cell line "i m pt j\n": 8 bytes each.
    sc_.check_fits(static_cast<uint64_t>(npoints_), 8, "nodes");
    sc_.check_fits(static_cast<uint64_t>(npoints_ + ncells_), 8, "nodes and cells");
}

void UcdReader::nodes() {
    const auto n = static_cast<std::size_t>(npoints_);
    budget_.charge(sc_, n, sizeof(Vec3) + sizeof(int64_t), "nodes");
    mesh_.points.resize(n);
    node_ids_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        next_record("node", static_cast<int64_t>(i), npoints_);
        if (tok_.size() != 4)
            sc_.fail("a node line holds 'id x y z', found " + std::to_string(tok_.size()) +
                     " fields");
        node_ids_[i] = int_token(tok_[0], "node id");
        for (int a = 0; a < 3; ++a) mesh_.points[i][a] = finite_token(tok_[1 + a], "coordinate");
    }
    node_map_.build(node_ids_, sc_, "node");
}

void UcdReader::cells() {
    const auto n = static_cast<std::size_t>(ncells_);
    budget_.charge(sc_, n, 8 + 4 + 8 + 8 * 4, "cells");
    raw_.offsets.reserve(n + 1);
    raw_.conn.reserve(4 * n);
    types_.resize(n);
    cell_ids_.resize(n);
    for (std::size_t k = 0; k < n; ++k) cell_line(k);
}

void UcdReader::cell_line(std::size_t k) {
    next_record("cell", static_cast<int64_t>(k), ncells_);
    if (tok_.size() < 3) sc_.fail("a cell line holds 'id material type node-ids...'");
    cell_ids_[k] = int_token(tok_[0], "cell id");
    int_token(tok_[1], "material id");
    const UcdType* type = nullptr;
    for (const UcdType& t : kUcdTypes)
        if (iequals(tok_[2], t.name)) type = &t;
    if (!type) sc_.fail("unknown UCD cell type " + quoted(tok_[2]));
    if (tok_.size() != static_cast<std::size_t>(3 + type->vertices)) {
        sc_.fail("a " + std::string(type->name) + " cell needs " + std::to_string(type->vertices) +
                 " node ids, found " + std::to_string(tok_.size() - 3));
    }
    int32_t ids[8];
    for (int v = 0; v < type->vertices; ++v) {
        const int64_t id = int_token(tok_[3 + v], "node id");
        const int64_t idx = node_map_.find(id);
        if (idx < 0)
            sc_.fail("node id " + std::to_string(id) + " is not defined (cell " +
                     std::to_string(k) + ")");
        ids[v] = static_cast<int32_t>(idx);
    }
    if (type->vtk_type == 14) std::rotate(ids, ids + 1, ids + 5); // apex first -> apex last
    raw_.conn.insert(raw_.conn.end(), ids, ids + type->vertices);
    raw_.offsets.push_back(static_cast<int64_t>(raw_.conn.size()));
    types_[k] = type->vtk_type;
}

// "ncomp size1 ... sizeN", then one "label, unit" line per component, each offered to the
// FieldPicker; returns the labels and sets `keep` / `keep_column` to the wanted component.
std::vector<std::string> UcdReader::data_labels(Location loc, int64_t nvalues, int64_t& keep,
                                                int64_t& keep_column) {
    next_record("the data component line");
    const int64_t ncomp = int_token(tok_[0], "component count");
    if (ncomp < 1 || ncomp > nvalues || static_cast<std::size_t>(ncomp) + 1 != tok_.size()) {
        sc_.fail("the component line must hold a count in [1, " + std::to_string(nvalues) +
                 "] and one size per component");
    }
    std::vector<int64_t> sizes;
    int64_t total = 0;
    for (std::size_t c = 1; c < tok_.size(); ++c) {
        sizes.push_back(int_token(tok_[c], "component size"));
        if (sizes.back() < 1 || sizes.back() > nvalues) sc_.fail("component size out of range");
        total += sizes.back();
    }
    if (total != nvalues) {
        sc_.fail("component sizes add up to " + std::to_string(total) + ", the header says " +
                 std::to_string(nvalues));
    }
    std::vector<std::string> labels;
    keep = -1;
    for (int64_t c = 0, column = 0; c < ncomp; column += sizes[static_cast<std::size_t>(c++)]) {
        std::string_view l = next_record("the label line of component", c);
        labels.emplace_back(trim(l.substr(0, l.find(','))));
        if (picker_.wants(sc_, loc, labels.back(), sizes[static_cast<std::size_t>(c)]) && keep < 0)
            keep = c, keep_column = column;
    }
    return labels;
}

// A node or cell data section: one line "id values..." per node (cell), in any order.
void UcdReader::data(Location loc, int64_t nvalues) {
    int64_t keep = -1, column = 0;
    const std::vector<std::string> labels = data_labels(loc, nvalues, keep, column);
    const bool points = loc == Location::point;
    const std::size_t n = points ? mesh_.points.size() : types_.size();
    IdMap cell_map;
    if (!points) cell_map.build(cell_ids_, sc_, "cell");
    const IdMap& map = points ? node_map_ : cell_map;
    budget_.charge(sc_, n, sizeof(double) + 1, "data section");
    std::vector<double> values(keep >= 0 ? n : 0);
    std::vector<char> seen(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        next_record(points ? "node data line" : "cell data line", static_cast<int64_t>(i));
        if (tok_.size() != static_cast<std::size_t>(1 + nvalues))
            sc_.fail("a data line holds an id and " + std::to_string(nvalues) + " values");
        const int64_t id = int_token(tok_[0], points ? "node id" : "cell id");
        const int64_t idx = map.find(id);
        if (idx < 0) sc_.fail("id " + std::to_string(id) + " is not defined");
        if (seen[static_cast<std::size_t>(idx)]++)
            sc_.fail("second data line for id " + std::to_string(id));
        for (std::size_t v = 1; v < tok_.size(); ++v) {
            double x = 0;
            if (!parse_real(tok_[v], x)) sc_.fail("malformed value " + quoted(tok_[v]));
            if (keep >= 0 && static_cast<int64_t>(v) == column + 1) {
                if (!std::isfinite(x))
                    sc_.fail("non-finite value of " +
                             quoted(labels[static_cast<std::size_t>(keep)]));
                values[static_cast<std::size_t>(idx)] = x;
            }
        }
    }
    if (keep >= 0) picker_.keep(loc, labels[static_cast<std::size_t>(keep)], std::move(values));
}

Mesh UcdReader::read() {
    header();
    nodes();
    cells();
    if (ndata_point_ > 0) data(Location::point, ndata_point_);
    if (ndata_cell_ > 0) data(Location::cell, ndata_cell_);
    if (ndata_model_ == 0 && !sc_.at_end()) {
        sc_.token();
        sc_.fail("unexpected content after the last section");
    }
    assemble_cells(sc_, std::move(raw_), types_, mesh_);
    picker_.apply(mesh_);
    return std::move(mesh_);
}

} // namespace

} // namespace vo::io

namespace vo {

Mesh read_ucd(std::string_view bytes, const std::string& source, const ReadOptions& options) {
    return io::UcdReader(bytes, source, options).read();
}

} // namespace vo
