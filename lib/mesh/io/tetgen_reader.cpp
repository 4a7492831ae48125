// TetGen .node / .ele pairs (TetGen manual, "File formats"): '#' comments; .node starts with
// "npoints dim nattr nmarkers" then "id x y z [attributes] [marker]"; .ele with
// "ntets nodes_per_tet nattr" then "id v0 v1 v2 v3 [...] [attributes]". Node ids run
// consecutively from the first one, which is 0 or 1; element vertices use the same base.
// 10-node (quadratic) tetrahedra list their 4 corners first: those are kept.
#include "mesh/io/cells.h"
#include "mesh/io/field.h"
#include "mesh/io/mesh_io.h"
#include "mesh/io/scanner.h"

#include <cmath>
#include <string>

namespace vo::io {

namespace {

class TetgenReader {
  public:
    TetgenReader(std::string_view node, std::string_view ele, const std::string& source,
                 const ReadOptions& options)
        : node_name_(source + ".node"), ele_name_(source + ".ele"), ns_(node, node_name_, '#'),
          es_(ele, ele_name_, '#'), options_(options), budget_(options.limits),
          picker_(options.scalar) {
        mesh_.source = source;
    }
    Mesh read();

  private:
    void node_header();
    void node_lines();
    void ele_header();
    void ele_lines();
    // Parses the next record of `sc` into tok_, which must hold `fields` fields (0: any);
    // `kind` and `index` name the record in messages.
    void record(Scanner& sc, std::size_t fields, std::string_view kind, int64_t index = -1);
    // The first attribute of `n` that the FieldPicker wants, or -1.
    int64_t wanted_attribute(const Scanner& sc, Location loc, int64_t n, const char* prefix);
    int64_t header_value(Scanner& sc, std::size_t i, const char* what, uint64_t cap);
    double value(Scanner& sc, std::size_t i, const char* what);

    std::string node_name_, ele_name_;
    Scanner ns_, es_;
    const ReadOptions& options_;
    ByteBudget budget_;
    FieldPicker picker_;
    Mesh mesh_;
    int64_t npoints_ = 0, node_attrs_ = 0, node_markers_ = 0, base_ = 0;
    int64_t ntets_ = 0, per_tet_ = 4, ele_attrs_ = 0;
    std::vector<std::string_view> tok_;
};

void TetgenReader::record(Scanner& sc, std::size_t fields, std::string_view kind, int64_t index) {
    auto what = [&] {
        std::string w(kind);
        if (index >= 0) w.append(" ").append(std::to_string(index));
        return w;
    };
    std::string_view r = sc.record();
    if (r.empty()) sc.fail("unexpected end of file: missing " + what());
    split_blanks(r, tok_);
    if (fields > 0 && tok_.size() != fields) {
        sc.fail(what() + " must hold " + std::to_string(fields) + " fields, found " +
                std::to_string(tok_.size()));
    }
}

int64_t TetgenReader::header_value(Scanner& sc, std::size_t i, const char* what, uint64_t cap) {
    int64_t v = 0;
    if (i >= tok_.size()) return 0;
    if (!parse_int(tok_[i], v)) sc.fail(std::string("malformed ") + what + " " + quoted(tok_[i]));
    if (v < 0) sc.fail(std::string(what) + " " + std::to_string(v) + " is negative");
    if (static_cast<uint64_t>(v) > cap) {
        sc.fail(std::string(what) + " " + std::to_string(v) + " is above the limit of " +
                std::to_string(cap));
    }
    return v;
}

double TetgenReader::value(Scanner& sc, std::size_t i, const char* what) {
    double v = 0;
    if (!parse_real(tok_[i], v)) sc.fail(std::string("malformed ") + what + " " + quoted(tok_[i]));
    if (!std::isfinite(v)) sc.fail(std::string("non-finite ") + what + " " + quoted(tok_[i]));
    return v;
}

int64_t TetgenReader::wanted_attribute(const Scanner& sc, Location loc, int64_t n,
                                       const char* prefix) {
    int64_t keep = -1;
    for (int64_t a = 0; a < n; ++a)
        if (picker_.wants(sc, loc, prefix + std::to_string(a), 1) && keep < 0) keep = a;
    return keep;
}

void TetgenReader::node_header() {
    record(ns_, 0, "the header line");
    if (tok_.size() < 2 || tok_.size() > 4)
        ns_.fail("the header must hold 'points dimension [attributes] [markers]'");
    npoints_ = header_value(ns_, 0, "point count", options_.limits.max_points);
    if (header_value(ns_, 1, "dimension", 3) != 3) ns_.fail("the dimension must be 3");
    node_attrs_ = header_value(ns_, 2, "attribute count", 1u << 16);
    node_markers_ = header_value(ns_, 3, "boundary marker count", 1);
    ns_.check_fits(static_cast<uint64_t>(npoints_), 8, "nodes");
}

void TetgenReader::node_lines() {
    const auto n = static_cast<std::size_t>(npoints_);
    const int64_t keep = wanted_attribute(ns_, Location::point, node_attrs_, "node_attr_");
    budget_.charge(ns_, n, sizeof(Vec3) + (keep >= 0 ? 8 : 0), "nodes");
    mesh_.points.resize(n);
    std::vector<double> values(keep >= 0 ? n : 0);
    const auto fields = static_cast<std::size_t>(4 + node_attrs_ + node_markers_);
    for (std::size_t i = 0; i < n; ++i) {
        record(ns_, fields, "node", static_cast<int64_t>(i));
        int64_t id = 0;
        if (!parse_int(tok_[0], id)) ns_.fail("malformed node id " + quoted(tok_[0]));
        if (i == 0 && id != 0 && id != 1)
            ns_.fail("the first node id must be 0 or 1, found " + std::to_string(id));
        if (i == 0) base_ = id;
        if (id != base_ + static_cast<int64_t>(i)) {
            ns_.fail("node id " + std::to_string(id) + " out of sequence (expected " +
                     std::to_string(base_ + static_cast<int64_t>(i)) + ")");
        }
        for (int a = 0; a < 3; ++a)
            mesh_.points[i][a] = value(ns_, 1 + static_cast<std::size_t>(a), "coordinate");
        for (int64_t a = 0; a < node_attrs_; ++a) {
            double v = value(ns_, static_cast<std::size_t>(4 + a), "attribute");
            if (a == keep) values[i] = v;
        }
    }
    if (keep >= 0)
        picker_.keep(Location::point, "node_attr_" + std::to_string(keep), std::move(values));
}

void TetgenReader::ele_header() {
    record(es_, 0, "the header line");
    if (tok_.size() < 2 || tok_.size() > 3)
        es_.fail("the header must hold 'tetrahedra nodes-per-tetrahedron [attributes]'");
    ntets_ = header_value(es_, 0, "tetrahedron count", options_.limits.max_cells);
    per_tet_ = header_value(es_, 1, "nodes per tetrahedron", 10);
    if (per_tet_ != 4 && per_tet_ != 10) es_.fail("nodes per tetrahedron must be 4 or 10");
    ele_attrs_ = header_value(es_, 2, "attribute count", 1u << 16);
    es_.check_fits(static_cast<uint64_t>(ntets_), 10, "tetrahedra");
}

void TetgenReader::ele_lines() {
    const auto n = static_cast<std::size_t>(ntets_);
    const int64_t keep = wanted_attribute(es_, Location::cell, ele_attrs_, "ele_attr_");
    budget_.charge(es_, n, 8 + 16 + 4 + (keep >= 0 ? 8 : 0), "tetrahedra");
    RawCells raw;
    raw.offsets.resize(n + 1);
    raw.conn.resize(4 * n);
    std::vector<double> values(keep >= 0 ? n : 0);
    const auto fields = static_cast<std::size_t>(1 + per_tet_ + ele_attrs_);
    for (std::size_t k = 0; k < n; ++k) {
        record(es_, fields, "tetrahedron", static_cast<int64_t>(k));
        for (int v = 0; v < 4; ++v) {
            int64_t id = 0;
            if (!parse_int(tok_[1 + static_cast<std::size_t>(v)], id))
                es_.fail("malformed node index " + quoted(tok_[1 + static_cast<std::size_t>(v)]));
            if (id < base_ || id - base_ >= npoints_) {
                es_.fail("node index " + std::to_string(id) + " out of range (" +
                         std::to_string(npoints_) + " nodes from " + std::to_string(base_) + ")");
            }
            raw.conn[4 * k + static_cast<std::size_t>(v)] = static_cast<int32_t>(id - base_);
        }
        for (int64_t a = 0; a < ele_attrs_; ++a) {
            double x = value(es_, static_cast<std::size_t>(1 + per_tet_ + a), "attribute");
            if (a == keep) values[k] = x;
        }
        raw.offsets[k + 1] = static_cast<int64_t>(4 * (k + 1));
    }
    if (keep >= 0)
        picker_.keep(Location::cell, "ele_attr_" + std::to_string(keep), std::move(values));
    std::vector<int32_t> types(n, 10);
    assemble_cells(es_, std::move(raw), types, mesh_);
    if (per_tet_ == 10) mesh_.notices.push_back("10-node tetrahedra: kept their 4 corner nodes");
}

Mesh TetgenReader::read() {
    node_header();
    node_lines();
    if (!ns_.at_end()) {
        ns_.token();
        ns_.fail("unexpected content after the last node");
    }
    ele_header();
    ele_lines();
    if (!es_.at_end()) {
        es_.token();
        es_.fail("unexpected content after the last tetrahedron");
    }
    picker_.apply(mesh_);
    return std::move(mesh_);
}

} // namespace

} // namespace vo::io

namespace vo {

Mesh read_tetgen(std::string_view node, std::string_view ele, const std::string& source,
                 const ReadOptions& options) {
    return io::TetgenReader(node, ele, source, options).read();
}

} // namespace vo
