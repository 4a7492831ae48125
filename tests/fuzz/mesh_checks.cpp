#include "mesh_checks.h"

#include "predicates/predicates.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace vo::test {

namespace {

// The outward triangles of cell c in local vertex indices (quads split canonically).
int cell_triangles(const Mesh& m, std::size_t c, int tris[12][3]) {
    auto ids = m.cell(c);
    const CellFaceTable& t = face_table(m.cell_types[c]);
    int n = 0;
    for (int f = 0; f < t.face_count; ++f) {
        if (t.face_size[f] == 3) {
            for (int k = 0; k < 3; ++k) tris[n][k] = t.face[f][k];
            ++n;
            continue;
        }
        int32_t q[4];
        for (int k = 0; k < 4; ++k) q[k] = ids[t.face[f][k]];
        int split[2][3];
        split_quad(q, split);
        for (int s = 0; s < 2; ++s, ++n)
            for (int k = 0; k < 3; ++k) tris[n][k] = t.face[f][split[s][k]];
    }
    return n;
}

struct FaceRecord {
    std::array<int32_t, 4> key; // sorted ids, -1 padded
    int32_t cell;
    int8_t face;
    bool operator<(const FaceRecord& o) const { return key < o.key; }
};

struct UnionFind {
    std::vector<int32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int32_t find(int32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(int32_t a, int32_t b) { parent[find(a)] = find(b); }
};

// The face's ids in outward cyclic order.
int face_ids(const Mesh& m, const std::vector<int8_t>* signs, int32_t c, int f, int32_t out[4]) {
    const CellFaceTable& t = face_table(m.cell_types[c]);
    auto ids = m.cell(c);
    int n = t.face_size[f];
    bool flip = signs && (*signs)[c] < 0;
    for (int k = 0; k < n; ++k) out[k] = ids[t.face[f][flip ? (n - k) % n : k]];
    return n;
}

// Whether two cyclic sequences of the same ids run in opposite directions.
bool opposite(const int32_t* a, const int32_t* b, int n) {
    int k = 0;
    while (b[k] != a[0]) ++k;
    return b[(k + n - 1) % n] == a[1];
}

} // namespace

OrientationCounts count_orientations(const Mesh& m, std::vector<int8_t>* signs) {
    OrientationCounts r;
    ExactContext ctx;
    if (signs) signs->assign(m.num_cells(), 0);
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        Vec3 p[8];
        auto ids = m.cell(c);
        for (std::size_t k = 0; k < ids.size(); ++k) p[k] = m.points[ids[k]];
        int tris[12][3];
        int n = cell_triangles(m, c, tris);
        Sign s = closed_volume(p, tris, n, ctx);
        if (s == Sign::positive) ++r.positive;
        if (s == Sign::negative) ++r.negative;
        if (s == Sign::zero) ++r.zero;
        if (signs) (*signs)[c] = static_cast<int8_t>(to_int(s));
    }
    return r;
}

FaceReport analyse_faces(const Mesh& m, const std::vector<int8_t>* signs) {
    std::size_t total = 0;
    for (CellType t : m.cell_types) total += static_cast<std::size_t>(face_table(t).face_count);
    std::vector<FaceRecord> recs(total);
    std::size_t next = 0;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        const CellFaceTable& t = face_table(m.cell_types[c]);
        auto ids = m.cell(c);
        for (int f = 0; f < t.face_count; ++f, ++next) {
            FaceRecord& r = recs[next];
            r.key = {-1, -1, -1, -1};
            r.cell = static_cast<int32_t>(c), r.face = static_cast<int8_t>(f);
            for (int k = 0; k < t.face_size[f]; ++k) r.key[k] = ids[t.face[f][k]];
            std::sort(r.key.data(), r.key.data() + t.face_size[f]);
        }
    }
    std::sort(recs.begin(), recs.end());
    FaceReport rep;
    UnionFind uf(m.num_cells());
    std::vector<std::pair<int32_t, int32_t>> edges;
    for (std::size_t i = 0; i < recs.size();) {
        std::size_t j = i;
        while (j < recs.size() && recs[j].key == recs[i].key) ++j;
        ++rep.faces;
        int32_t a[4], b[4];
        int n = face_ids(m, signs, recs[i].cell, recs[i].face, a);
        if (j - i == 1) {
            ++rep.exterior_faces;
            rep.exterior_tris += n - 2;
            for (int k = 0; k < n; ++k) edges.push_back({a[k], a[(k + 1) % n]});
        } else if (j - i == 2) {
            ++rep.interior_faces;
            face_ids(m, signs, recs[i + 1].cell, recs[i + 1].face, b);
            if (!opposite(a, b, n)) ++rep.same_side_faces;
            uf.unite(recs[i].cell, recs[i + 1].cell);
        } else {
            ++rep.overshared_faces;
        }
        i = j;
    }
    std::sort(edges.begin(), edges.end());
    for (auto [u, v] : edges)
        if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(v, u))) ++rep.open_edges;
    for (std::size_t c = 0; c < m.num_cells(); ++c)
        if (uf.find(static_cast<int32_t>(c)) == static_cast<int32_t>(c)) ++rep.components;
    return rep;
}

bool strictly_inside(const Mesh& m, std::size_t c, const Vec3& q, int sign) {
    ExactContext ctx;
    auto ids = m.cell(c);
    int tris[12][3];
    int n = cell_triangles(m, c, tris);
    for (int t = 0; t < n; ++t) {
        Sign s = orient3d(m.points[ids[tris[t][0]]], m.points[ids[tris[t][1]]],
                          m.points[ids[tris[t][2]]], q, ctx);
        if (to_int(s) * sign >= 0) return false;
    }
    return true;
}

int64_t centroid_overlaps(const Mesh& m) {
    std::vector<Bounds3> boxes(m.num_cells());
    for (std::size_t c = 0; c < m.num_cells(); ++c)
        for (int32_t id : m.cell(c)) boxes[c].extend(m.points[id]);
    std::vector<int8_t> signs;
    count_orientations(m, &signs);
    int64_t overlaps = 0;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        Vec3 g{};
        for (int32_t id : m.cell(c)) g += m.points[id];
        g = g / static_cast<double>(m.cell(c).size());
        if (!strictly_inside(m, c, g, signs[c])) continue;
        for (std::size_t d = 0; d < m.num_cells(); ++d) {
            const Bounds3& b = boxes[d];
            if (d == c || g.x < b.lo.x || g.x > b.hi.x || g.y < b.lo.y || g.y > b.hi.y ||
                g.z < b.lo.z || g.z > b.hi.z)
                continue;
            if (strictly_inside(m, d, g, signs[d])) ++overlaps;
        }
    }
    return overlaps;
}

namespace {

std::vector<std::pair<int, int>> cell_edges(CellType type) {
    const CellFaceTable& t = face_table(type);
    std::vector<std::pair<int, int>> e;
    for (int f = 0; f < t.face_count; ++f)
        for (int k = 0; k < t.face_size[f]; ++k) {
            int a = t.face[f][k], b = t.face[f][(k + 1) % t.face_size[f]];
            e.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    return e;
}

// Signs of all vertices of cell c against a plane given by side(x).
template <typename Side>
bool all_sides(const Mesh& m, std::size_t c, Side side, int want, bool strict) {
    for (int32_t id : m.cell(c)) {
        int s = to_int(side(m.points[id]));
        if (strict ? s != want : s == -want) return false;
    }
    return true;
}

template <typename Side>
bool separates(const Mesh& m, std::size_t a, std::size_t b, Side side) {
    for (int want : {1, -1})
        if (all_sides(m, a, side, -want, false) && all_sides(m, b, side, want, true)) return true;
    return false;
}

} // namespace

bool strictly_separated(const Mesh& m, std::size_t a, std::size_t b) {
    ExactContext ctx;
    for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
        auto ids = m.cell(x);
        const CellFaceTable& t = face_table(m.cell_types[x]);
        for (int f = 0; f < t.face_count; ++f) {
            Vec3 p0 = m.points[ids[t.face[f][0]]], p1 = m.points[ids[t.face[f][1]]],
                 p2 = m.points[ids[t.face[f][2]]];
            auto side = [&](const Vec3& q) { return orient3d(p0, p1, p2, q, ctx); };
            if (separates(m, x, y, side)) return true;
        }
    }
    auto ia = m.cell(a), ib = m.cell(b);
    for (auto [a0, a1] : cell_edges(m.cell_types[a]))
        for (auto [b0, b1] : cell_edges(m.cell_types[b])) {
            Vec3 o = m.points[ia[a0]], e = m.points[ia[a1]];
            Vec3 d = m.points[ib[b1]] - m.points[ib[b0]]; // exact for dyadic coordinates
            auto side = [&](const Vec3& q) { return ray_side(e, q, o, d, ctx); };
            if (separates(m, a, b, side)) return true;
        }
    return false;
}

} // namespace vo::test
