#include "mesh/topology.h"

#include "core/check.h"
#include "core/error.h"
#include "mesh/topology_detail.h"

#include <algorithm>
#include <numeric>

namespace vo {

namespace detail {

// The face polygon of a cell, in the cell's outward orientation, with repeated vertex ids removed
// (cyclically). n < 3 means the face collapsed to an edge or a point.
CellPoly cell_face(const Mesh& m, std::size_t c, int f, bool flipped) {
    const CellFaceTable& tab = face_table(m.cell_types[c]);
    auto ids = m.cell(c);
    int size = tab.face_size[f];
    int32_t raw[4];
    for (int k = 0; k < size; ++k) raw[k] = ids[tab.face[f][flipped ? (size - k) % size : k]];
    CellPoly p;
    for (int k = 0; k < size; ++k) {
        int32_t v = raw[k];
        if (p.n > 0 && p.v[p.n - 1] == v) continue;
        p.v[p.n++] = v;
    }
    while (p.n > 1 && p.v[p.n - 1] == p.v[0]) --p.n;
    return p;
}

std::string poly_name(const CellPoly& p) {
    std::string s = "(";
    for (int k = 0; k < p.n; ++k) {
        if (k) s += ' ';
        s += std::to_string(p.v[k]);
    }
    s += ')';
    return s;
}

// Canonical triangles of a polygon (1 or 2), keeping its orientation.
int poly_triangles(const CellPoly& p, int32_t out[2][3]) {
    if (p.n == 3) {
        std::copy(p.v, p.v + 3, out[0]);
        return 1;
    }
    int tri[2][3];
    split_quad(p.v, tri);
    for (int t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k) out[t][k] = p.v[tri[t][k]];
    return 2;
}

} // namespace detail

using detail::CellPoly;
using detail::poly_name;

namespace {

std::string cell_name(const Mesh& m, std::size_t c) {
    return "cell " + std::to_string(m.file_id(c));
}

// Insertion sort of n <= 4 ids (std::sort trips GCC 12's -Warray-bounds on tiny arrays).
void sort_small(int32_t* s, int n) {
    for (int i = 1; i < n; ++i)
        for (int j = i; j > 0 && s[j - 1] > s[j]; --j) std::swap(s[j - 1], s[j]);
}

// One (cell, face) with its key: the vertex ids other than the smallest, sorted (-1 padded).
struct FaceEntry {
    int32_t key[3];
    int32_t cell;
    int32_t local;
    bool operator<(const FaceEntry& o) const {
        return std::lexicographical_compare(key, key + 3, o.key, o.key + 3);
    }
    bool same_key(const FaceEntry& o) const { return std::equal(key, key + 3, o.key); }
};

// B's polygon is A's reversed, up to rotation: the two cells lie on opposite sides.
bool opposite_orientation(const CellPoly& a, const CellPoly& b) {
    int j = 0;
    while (j < b.n && b.v[j] != a.v[0]) ++j;
    if (j == b.n || a.n != b.n) return false;
    for (int k = 0; k < a.n; ++k)
        if (a.v[k] != b.v[((j - k) % b.n + b.n) % b.n]) return false;
    return true;
}

} // namespace

class TopologyBuilder {
  public:
    TopologyBuilder(Topology& t, const Mesh& m, ExactContext& ctx) : t_(t), m_(m), ctx_(ctx) {}

    void run() {
        check_ids();
        orient_cells();
        match_faces();
        build_links();
        find_components();
        find_nonconvex_cells();
        detail::decide_convexity(t_, ctx_);
        t_.stats_ = ctx_.stats;
    }

  private:
    void check_ids();
    void orient_cells();
    void match_faces();
    void add_face(const FaceEntry& a, const FaceEntry* b);
    void build_links();
    void find_components();
    void find_nonconvex_cells();
    CellPoly poly(int32_t cell, int32_t local) const {
        return detail::cell_face(m_, static_cast<std::size_t>(cell), local,
                                 t_.status_[static_cast<std::size_t>(cell)] ==
                                     CellStatus::reoriented);
    }

    Topology& t_;
    const Mesh& m_;
    ExactContext& ctx_;
};

void TopologyBuilder::check_ids() {
    const auto np = static_cast<int64_t>(m_.num_points());
    for (std::size_t c = 0; c < m_.num_cells(); ++c)
        for (int32_t id : m_.cell(c))
            if (id < 0 || id >= np)
                throw InputError(m_.source, cell_name(m_, c),
                                 "refers to point " + std::to_string(id) + ", but the mesh has " +
                                     std::to_string(np) + " points");
}

// Exact orientation of every cell (mesh/cell_types.h face tables are outward for positive cells).
void TopologyBuilder::orient_cells() {
    const std::size_t n = m_.num_cells();
    t_.status_.assign(n, CellStatus::ok);
    TopologyReport& r = t_.report_;
    r.cells = static_cast<int64_t>(n);
    for (std::size_t c = 0; c < n; ++c) {
        Sign s = detail::cell_volume_sign(m_, c, ctx_);
        if (s == Sign::zero) {
            t_.status_[c] = CellStatus::degenerate;
            if (r.first_degenerate.size() < 10) r.first_degenerate.push_back(m_.file_id(c));
            ++r.degenerate;
        } else if (s == Sign::negative) {
            t_.status_[c] = CellStatus::reoriented;
            if (r.first_reoriented.size() < 10) r.first_reoriented.push_back(m_.file_id(c));
            ++r.reoriented;
        }
    }
}

// Faces found by their sorted vertex ids: entries bucketed by smallest vertex (counting sort),
// sorted within each bucket, equal keys grouped.
void TopologyBuilder::match_faces() {
    const std::size_t np = m_.num_points(), n = m_.num_cells();
    std::vector<int64_t> bucket(np + 1, 0);
    auto for_each_face = [&](auto&& fn) {
        for (std::size_t c = 0; c < n; ++c) {
            if (t_.status_[c] == CellStatus::degenerate) continue;
            int nf = face_table(m_.cell_types[c]).face_count;
            for (int f = 0; f < nf; ++f) {
                CellPoly p = poly(static_cast<int32_t>(c), f);
                if (p.n >= 3) fn(c, f, p);
            }
        }
    };
    for_each_face([&](std::size_t, int, const CellPoly& p) {
        ++bucket[static_cast<std::size_t>(*std::min_element(p.v, p.v + p.n)) + 1];
    });
    std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
    std::vector<FaceEntry> entries(static_cast<std::size_t>(bucket.back()));
    std::vector<int64_t> fill(bucket.begin(), bucket.end() - 1);
    for_each_face([&](std::size_t c, int f, const CellPoly& p) {
        int32_t s[4] = {p.v[0], p.v[1], p.v[2], p.n == 4 ? p.v[3] : 0};
        sort_small(s, p.n);
        FaceEntry e{{s[1], s[2], p.n == 4 ? s[3] : -1}, static_cast<int32_t>(c), f};
        entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(s[0])]++)] = e;
    });
    t_.interior_.reserve(entries.size() / 2 + entries.size() / 8);
    for (std::size_t v = 0; v < np; ++v) {
        auto b = entries.begin() + bucket[v], e = entries.begin() + bucket[v + 1];
        std::sort(b, e);
        for (auto it = b; it != e;) {
            auto next = it + 1;
            while (next != e && next->same_key(*it)) ++next;
            if (next - it > 2) {
                std::string cells = cell_name(m_, static_cast<std::size_t>(it->cell));
                for (auto k = it + 1; k != next; ++k)
                    cells += ", " + std::to_string(m_.file_id(static_cast<std::size_t>(k->cell)));
                throw InputError(m_.source, "face " + poly_name(poly(it->cell, it->local)),
                                 "shared by " + std::to_string(next - it) + " cells (" + cells +
                                     ")");
            }
            add_face(*it, next - it == 2 ? &*(it + 1) : nullptr);
            it = next;
        }
    }
}

void TopologyBuilder::add_face(const FaceEntry& ea, const FaceEntry* eb) {
    CellPoly a = poly(ea.cell, ea.local);
    if (a.n == 4) detail::check_face_convex(m_, static_cast<std::size_t>(ea.cell), a, ctx_);
    int32_t tris[2][3];
    int nt = detail::poly_triangles(a, tris);
    const auto face = static_cast<int32_t>(t_.report_.faces++);
    if (!eb) {
        ++t_.report_.exterior_faces;
        for (int k = 0; k < nt; ++k)
            t_.exterior_.push_back({{tris[k][0], tris[k][1], tris[k][2]}, ea.cell, face});
        return;
    }
    if (eb->cell == ea.cell)
        throw InputError(m_.source, cell_name(m_, static_cast<std::size_t>(ea.cell)),
                         "two of its faces have the same vertices " + poly_name(a));
    CellPoly b = poly(eb->cell, eb->local);
    if (!opposite_orientation(a, b))
        throw InputError(m_.source, cell_name(m_, static_cast<std::size_t>(ea.cell)),
                         "and cell " +
                             std::to_string(m_.file_id(static_cast<std::size_t>(eb->cell))) +
                             " share face " + poly_name(a) +
                             " but lie on the same side of it (overlapping cells, or the face's "
                             "vertices in a different order)");
    ++t_.report_.interior_faces;
    for (int k = 0; k < nt; ++k)
        t_.interior_.push_back({{tris[k][0], tris[k][1], tris[k][2]}, ea.cell, eb->cell});
}

void TopologyBuilder::build_links() {
    const std::size_t n = m_.num_cells();
    t_.link_offset_.assign(n + 1, 0);
    for (const InteriorTri& tri : t_.interior_) {
        ++t_.link_offset_[static_cast<std::size_t>(tri.inner) + 1];
        ++t_.link_offset_[static_cast<std::size_t>(tri.outer) + 1];
    }
    std::partial_sum(t_.link_offset_.begin(), t_.link_offset_.end(), t_.link_offset_.begin());
    t_.links_.resize(static_cast<std::size_t>(t_.link_offset_.back()));
    std::vector<int64_t> fill(t_.link_offset_.begin(), t_.link_offset_.end() - 1);
    for (std::size_t k = 0; k < t_.interior_.size(); ++k) {
        const InteriorTri& tri = t_.interior_[k];
        auto id = static_cast<int32_t>(k);
        t_.links_[static_cast<std::size_t>(fill[static_cast<std::size_t>(tri.inner)]++)] = {
            id, tri.outer};
        t_.links_[static_cast<std::size_t>(fill[static_cast<std::size_t>(tri.outer)]++)] = {
            ~id, tri.inner};
    }
    t_.ext_offset_.assign(n + 1, 0);
    for (const ExteriorTri& tri : t_.exterior_)
        ++t_.ext_offset_[static_cast<std::size_t>(tri.cell) + 1];
    std::partial_sum(t_.ext_offset_.begin(), t_.ext_offset_.end(), t_.ext_offset_.begin());
    t_.ext_of_cell_.resize(t_.exterior_.size());
    fill.assign(t_.ext_offset_.begin(), t_.ext_offset_.end() - 1);
    for (std::size_t k = 0; k < t_.exterior_.size(); ++k)
        t_.ext_of_cell_[static_cast<std::size_t>(
            fill[static_cast<std::size_t>(t_.exterior_[k].cell)]++)] = static_cast<int32_t>(k);
    t_.report_.interior_tris = static_cast<int64_t>(t_.interior_.size());
    t_.report_.exterior_tris = static_cast<int64_t>(t_.exterior_.size());
}

// Connected components over shared faces (union-find with path halving).
void TopologyBuilder::find_components() {
    const std::size_t n = m_.num_cells();
    std::vector<int32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int32_t x) {
        while (parent[static_cast<std::size_t>(x)] != x)
            x = parent[static_cast<std::size_t>(x)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        return x;
    };
    for (const InteriorTri& tri : t_.interior_) {
        int32_t a = find(tri.inner), b = find(tri.outer);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
    t_.component_.assign(n, -1);
    std::vector<int32_t> label(n, -1);
    int32_t next = 0;
    for (std::size_t c = 0; c < n; ++c) {
        if (t_.status_[c] == CellStatus::degenerate) continue;
        auto root = static_cast<std::size_t>(find(static_cast<int32_t>(c)));
        if (label[root] < 0) label[root] = next++;
        t_.component_[c] = label[root];
    }
    t_.report_.components = next;
}

// A cell is non-convex when a vertex lies strictly outside the plane of one of its (canonical)
// boundary triangles: possible for warped quads bent inward. Counted, not rejected.
void TopologyBuilder::find_nonconvex_cells() {
    std::vector<std::array<int32_t, 3>> tris;
    for (std::size_t c = 0; c < m_.num_cells(); ++c) {
        if (m_.cell_types[c] == CellType::tetra || t_.status_[c] == CellStatus::degenerate)
            continue;
        t_.cell_triangles(c, tris);
        bool convex = true;
        for (const auto& tri : tris) {
            for (int32_t v : m_.cell(c)) {
                if (v == tri[0] || v == tri[1] || v == tri[2]) continue;
                const auto& p = m_.points;
                if (orient3d(p[static_cast<std::size_t>(tri[0])],
                             p[static_cast<std::size_t>(tri[1])],
                             p[static_cast<std::size_t>(tri[2])], p[static_cast<std::size_t>(v)],
                             ctx_) == Sign::positive)
                    convex = false;
            }
        }
        if (!convex) {
            if (t_.report_.first_nonconvex.size() < 10)
                t_.report_.first_nonconvex.push_back(m_.file_id(c));
            ++t_.report_.nonconvex_cells;
        }
    }
}

Topology::Topology(const Mesh& mesh, ExactContext* ctx) : mesh_(&mesh) {
    ExactContext local;
    TopologyBuilder(*this, mesh, ctx ? *ctx : local).run();
}

void Topology::cell_triangles(std::size_t c, std::vector<std::array<int32_t, 3>>& out) const {
    out.clear();
    for (const CellLink* l = links_begin(c); l != links_end(c); ++l) {
        const InteriorTri& t = interior_[static_cast<std::size_t>(l->tri())];
        if (l->inner())
            out.push_back({t.v[0], t.v[1], t.v[2]});
        else
            out.push_back({t.v[0], t.v[2], t.v[1]});
    }
    for (const int32_t* e = exterior_begin(c); e != exterior_end(c); ++e) {
        const ExteriorTri& t = exterior_[static_cast<std::size_t>(*e)];
        out.push_back({t.v[0], t.v[1], t.v[2]});
    }
}

std::size_t Topology::memory_bytes() const {
    return status_.capacity() * sizeof(CellStatus) + component_.capacity() * sizeof(int32_t) +
           interior_.capacity() * sizeof(InteriorTri) + exterior_.capacity() * sizeof(ExteriorTri) +
           links_.capacity() * sizeof(CellLink) + link_offset_.capacity() * sizeof(int64_t) +
           ext_of_cell_.capacity() * sizeof(int32_t) + ext_offset_.capacity() * sizeof(int64_t);
}

} // namespace vo
