// The oracle's mesh walk (walk.h, README.md "The walk").
#include "oracle/walk.h"

#include "oracle/cell_work.h"
#include "oracle/tet_links.h"

#include <algorithm>
#include <climits>

namespace vo::oracle_detail {

namespace {

using Crossing = WalkScratch::Crossing;

// Filtered exact: how the perturbed line crosses oracle triangle `tri`, from its own edge signs
// (the same exact signs a CellWork of its cell computes).
TriClass classify_alone(const EndGeometry& g, int32_t tri, const RayFrame& f, ExactContext& ctx) {
    const Vec3* p[3] = {&g.point(tri, 0), &g.point(tri, 1), &g.point(tri, 2)};
    Sign s[3];
    bool pos = false, neg = false;
    for (int k = 0; k < 3; ++k) {
        s[k] = ray_side(*p[k], *p[(k + 1) % 3], f.ray.origin, f.ray.dir, ctx);
        pos = pos || s[k] == Sign::positive;
        neg = neg || s[k] == Sign::negative;
        if (pos && neg) return {};
    }
    return classify_crossing(s, f.perspective, [&](int k) {
        return perturbed_edge_sign(*p[k], *p[(k + 1) % 3], f, ctx);
    });
}

// The walk of one ray: its state and the steps through one cell.
class Walker {
  public:
    Walker(const EndGeometry& g, const RayFrame& f, bool force_general, WalkScratch& s,
           ExactContext& ctx, ClipCounters& cc, WalkCounters& wc, std::vector<RawSegment>& out)
        : g_(g), f_(f), s_(s), ctx_(ctx), cc_(cc), wc_(wc), out_(out),
          links_(g.links() && !g.links()->empty() ? g.links() : nullptr),
          max_steps_(4 * g.cells().cells.size() + 64), force_general_(force_general) {}

    // Walks from entering triangle `tri` until the ray leaves the mesh; returns the exterior
    // triangle it leaves through, or -1 when the walk cannot go on consistently.
    int32_t from(int32_t tri, bool strict, const RayHit* carried);
    // The segment that starts at the eye in one of `eye_cells`, then its walk. Returns the
    // exterior exit (-1: no such segment; -2: inconsistent).
    int32_t from_eye(const std::vector<int32_t>& eye_cells);

  private:
    struct Exit {
        int32_t tri = -1;
        bool strict = true;
        RayHit hit{};
        FaceSeed seed;           // for the next cell
        int32_t next = kViaTwin; // TetLink::next of the exit, or kViaTwin: CellTable::twin
    };
    static constexpr int32_t kViaTwin = INT32_MIN;
    bool convex_step(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin,
                     const FaceSeed* seed, Exit& e);
    bool tet_step(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin,
                  const FaceSeed& seed, Exit& e);
    void emit(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin, Exit& e);
    void emit_with_hit(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin,
                       const Exit& e);
    bool general_step(int32_t cell, int32_t in_tri, const FaceSeed* seed, Exit& e);
    RayHit entry_hit(int32_t tri, const RayHit* carried) const {
        return carried ? *carried : g_.plane_hit(tri, f_);
    }

    const EndGeometry& g_;
    const RayFrame& f_;
    WalkScratch& s_;
    ExactContext& ctx_;
    ClipCounters& cc_;
    WalkCounters& wc_;
    std::vector<RawSegment>& out_;
    const TetLinks* links_;
    std::size_t max_steps_;
    bool force_general_;
    // The entry triangle that continues the last segment pushed (the twin of its exit), or -1.
    int32_t joins_ = -1;
};

// A convex cell entered through in_tri leaves through its one crossed back triangle (the
// perturbed line is generic: README.md); t > 0 throughout, so crossings at the eye are not exits.
bool Walker::convex_step(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin,
                         const FaceSeed* seed, Exit& e) {
    CellWork w(g_, f_, ctx_, cell, seed);
    bool coplanar = false;
    for (uint32_t k = 0; k < w.geom.ntri; ++k) {
        const auto tri = static_cast<int32_t>(w.geom.tri_begin + k);
        const LocalTri& t = g_.cells().tris[static_cast<std::size_t>(tri)];
        if (tri == in_tri || t.degenerate) continue;
        TriClass cl = classify(w, t);
        coplanar = coplanar || cl.coplanar;
        if (!cl.crossed || cl.sigma != Sign::positive || cl.at_eye || cl.star) continue;
        if (e.tri >= 0 &&
            g_.compare(tri, Sign::positive, e.tri, Sign::positive, f_, ctx_) != Sign::negative)
            continue;
        e.tri = tri, e.strict = cl.strict;
        if (cl.strict) break; // a strict crossing of a convex cell is its only exit
    }
    if (coplanar) ++cc_.coplanar;
    if (e.tri < 0) return false;
    w.fill_seed(g_.cells().tris[static_cast<std::size_t>(e.tri)], e.seed);
    emit(cell, in_tri, in_strict, hin, e);
    return true;
}

// The segment of a convex cell from its entry to exit e (and e's hit values).
void Walker::emit(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin, Exit& e) {
    e.hit = g_.plane_hit(e.tri, f_);
    emit_with_hit(cell, in_tri, in_strict, hin, e);
}

// The same with e.hit already set.
void Walker::emit_with_hit(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin,
                           const Exit& e) {
    if (!(in_strict && e.strict)) ++cc_.edge_vertex;
    // Two strict crossings are distinct points; otherwise equal plane parameters are a graze.
    if ((in_strict && e.strict) ||
        g_.compare(in_tri, Sign::negative, e.tri, Sign::positive, f_, ctx_) == Sign::negative)
        out_.push_back({cell, plane_end(in_tri), plane_end(e.tri), hin.t, e.hit.t, hin.s, e.hit.s,
                        in_tri == joins_});
    else
        ++cc_.grazes;
}

// A tetrahedron entered through in_tri, whose three vertices, ray values and edge signs the
// previous cell handed over (seed): only the fourth vertex and its three edges are new. Every
// sign is the one CellWork would compute (the same filter and exact fallback, the same stored
// orientation: smaller global id first), so the walk stays the same walk, only cheaper. All of
// the cell comes from its TetLink and its vertices' WalkVertex records (tet_links.h).
bool Walker::tet_step(int32_t cell, int32_t in_tri, bool in_strict, const RayHit& hin,
                      const FaceSeed& seed, Exit& e) {
    const TetLink& L = links_->cell(cell);
    // The walk is a chain of dependent loads (a cell's record, then its new vertex): fetch the
    // records the ray may go on to, and their new vertices, while this cell's signs are computed.
    for (int k = 0; k < 4; ++k)
        if (L.next[k] >= 0) {
            __builtin_prefetch(&links_->cell(TetLinks::cell_of(L.next[k])));
            __builtin_prefetch(&links_->vertex(L.across[k]));
        }
    const auto vert = [&](int k) -> const WalkVertex& { return links_->vertex(L.id[k]); };
    VertexRay vr[4];
    int loc_of_seed[3] = {-1, -1, -1}, fourth = -1;
    for (int k = 0; k < 4; ++k) {
        int j = 0;
        while (j < 3 && seed.id[j] != L.id[k]) ++j;
        if (j == 3)
            fourth = k;
        else
            loc_of_seed[j] = k, vr[k] = seed.vr[j];
    }
    if (fourth < 0 || loc_of_seed[0] < 0 || loc_of_seed[1] < 0 || loc_of_seed[2] < 0) return false;
    auto id = [&](int k) { return L.id[k]; };
    auto pt = [&](int k) -> const Vec3& { return vert(k).p; };
    vr[fourth] = vertex_ray(pt(fourth), f_);
    // s[a][b]: the sign of det(p_a, p_b, d) oriented a -> b (local vertex indices); sp likewise
    // for the perturbed sign, computed only where s is zero.
    int8_t sg[4][4], spt[4][4];
    auto set = [&](int a, int b, int8_t stored, int8_t(&table)[4][4]) { // smaller id first
        int8_t v = id(a) < id(b) ? stored : static_cast<int8_t>(-stored);
        if (stored == kUnknown) v = kUnknown;
        table[a][b] = v;
        table[b][a] = v == kUnknown ? kUnknown : static_cast<int8_t>(-v);
    };
    for (int j = 0; j < 3; ++j)
        for (int l = j + 1; l < 3; ++l) {
            const int pr = FaceSeed::pair(j, l);
            set(loc_of_seed[j], loc_of_seed[l], seed.s0[pr], sg);
            set(loc_of_seed[j], loc_of_seed[l], seed.sp[pr], spt);
        }
    const double dmax = detail::max_abs3(f_.ray.dir);
    auto edge_sign = [&](int a, int b) {
        if (id(a) > id(b)) std::swap(a, b);
        Sign sv = ray_edge_sign(vr[a], vr[b], pt(a), pt(b), id(a), id(b), dmax, f_, ctx_);
        set(a, b, static_cast<int8_t>(to_int(sv)), sg);
        return std::pair{a, b};
    };
    for (int j = 0; j < 3; ++j) // a sign the previous cell did not need (defensive)
        for (int l = j + 1; l < 3; ++l)
            if (sg[loc_of_seed[j]][loc_of_seed[l]] == kUnknown)
                edge_sign(loc_of_seed[j], loc_of_seed[l]);
    for (int j = 0; j < 3; ++j) {
        auto [a, b] = edge_sign(loc_of_seed[j], fourth);
        set(a, b, kUnknown, spt);
    }
    auto perturbed = [&](int a, int b) {
        if (spt[a][b] == kUnknown) {
            int lo = id(a) < id(b) ? a : b, hi = lo == a ? b : a;
            EdgeSignCache::Entry* c = f_.cache ? f_.cache->entry(id(lo), id(hi)) : nullptr;
            int8_t v =
                c && c->sp != EdgeSignCache::kNone
                    ? c->sp
                    : static_cast<int8_t>(to_int(perturbed_edge_sign(pt(lo), pt(hi), f_, ctx_)));
            if (c) c->sp = v;
            set(lo, hi, v, spt);
        }
        return static_cast<Sign>(spt[a][b]);
    };
    bool coplanar = false;
    int exit_local = -1;
    for (int k = 0; k < 4; ++k) {
        const auto tri = static_cast<int32_t>(L.tri_begin) + k;
        if (tri == in_tri) continue;
        const int v[3] = {L.corner(k, 0), L.corner(k, 1), L.corner(k, 2)};
        Sign s3[3];
        for (int q = 0; q < 3; ++q) s3[q] = static_cast<Sign>(sg[v[q]][v[(q + 1) % 3]]);
        TriClass cl = classify_crossing(s3, f_.perspective,
                                        [&](int q) { return perturbed(v[q], v[(q + 1) % 3]); });
        coplanar = coplanar || cl.coplanar;
        if (!cl.crossed || cl.sigma != Sign::positive || cl.at_eye || cl.star) continue;
        if (e.tri >= 0 &&
            g_.compare(tri, Sign::positive, e.tri, Sign::positive, f_, ctx_) != Sign::negative)
            continue;
        e.tri = tri, e.strict = cl.strict, exit_local = k;
        if (cl.strict) break;
    }
    if (coplanar) ++cc_.coplanar;
    if (e.tri < 0) return false;
    const int x[3] = {L.corner(exit_local, 0), L.corner(exit_local, 1), L.corner(exit_local, 2)};
    for (int j = 0; j < 3; ++j) e.seed.id[j] = id(x[j]), e.seed.vr[j] = vr[x[j]];
    for (int j = 0; j < 3; ++j)
        for (int l = j + 1; l < 3; ++l) {
            int a = x[j], b = x[l];
            if (id(a) > id(b)) std::swap(a, b);
            const int pr = FaceSeed::pair(j, l);
            e.seed.s0[pr] = sg[a][b], e.seed.sp[pr] = spt[a][b];
        }
    e.next = L.next[exit_local];
    // The exit's hit in canonical (ascending id) vertex order, as EndGeometry::plane_hit.
    int32_t c3[3] = {id(x[0]), id(x[1]), id(x[2])};
    std::sort(c3, c3 + 3);
    const WalkVertex* w3[3];
    for (int j = 0; j < 3; ++j) w3[j] = &links_->vertex(c3[j]);
    e.hit = ray_triangle_hit(f_.ray, w3[0]->p, w3[1]->p, w3[2]->p, w3[0]->s, w3[1]->s, w3[2]->s);
    emit_with_hit(cell, in_tri, in_strict, hin, e);
    return true;
}

// A non-convex cell: its pieces along the perturbed line (the general algorithm); the walk takes
// the one that starts where it entered. A graze (entry and exit at one parameter) leaves
// through the crossed back triangle at the entry's parameter.
bool Walker::general_step(int32_t cell, int32_t in_tri, const FaceSeed* seed, Exit& e) {
    CellWork w(g_, f_, ctx_, cell, seed);
    s_.pieces.clear();
    clip_general(w, cc_, s_.pieces);
    for (const RawSegment& p : s_.pieces) {
        if (p.in == kEyeEnd || p.out < 0 ||
            g_.compare(p.in, Sign::negative, in_tri, Sign::negative, f_, ctx_) != Sign::zero)
            continue;
        out_.push_back(p);
        e.tri = p.out, e.strict = false, e.hit = {p.t_out, p.s_out};
        w.fill_seed(g_.cells().tris[static_cast<std::size_t>(e.tri)], e.seed);
        return true;
    }
    for (uint32_t k = 0; k < w.geom.ntri; ++k) {
        const auto tri = static_cast<int32_t>(w.geom.tri_begin + k);
        const LocalTri& t = g_.cells().tris[static_cast<std::size_t>(tri)];
        if (tri == in_tri || t.degenerate) continue;
        TriClass cl = classify(w, t);
        if (!cl.crossed || cl.sigma != Sign::positive || cl.at_eye || cl.star) continue;
        if (g_.compare(tri, Sign::positive, in_tri, Sign::negative, f_, ctx_) != Sign::zero)
            continue;
        ++cc_.grazes;
        e.tri = tri, e.strict = false, e.hit = g_.plane_hit(tri, f_);
        w.fill_seed(t, e.seed);
        return true;
    }
    return false;
}

int32_t Walker::from(int32_t tri, bool strict, const RayHit* carried) {
    const CellTable& cells = g_.cells();
    RayHit hin = entry_hit(tri, carried);
    Exit e[2];
    const FaceSeed* seed = nullptr;
    int32_t cell = cells.tri_cell[static_cast<std::size_t>(tri)];
    for (std::size_t step = 0; step < max_steps_; ++step) {
        Exit& x = e[step & 1];
        x.tri = -1, x.strict = true, x.next = kViaTwin;
        const std::size_t pushed = out_.size();
        ++wc_.steps;
        bool ok;
        if (links_ && seed && !force_general_ && links_->cell(cell).walkable) {
            ok = tet_step(cell, tri, strict, hin, *seed, x);
        } else {
            const CellGeom& geom = cells.cells[static_cast<std::size_t>(cell)];
            if (force_general_ || !geom.convex)
                ok = general_step(cell, tri, seed, x);
            else
                ok = convex_step(cell, tri, strict, hin, seed, x);
        }
        if (!ok) return -1;
        const bool pushed_exit = out_.size() == pushed + 1 && out_.back().out == plane_end(x.tri);
        // The same triangle: the same exact signs, values and hit in the next cell.
        if (x.next >= 0) {
            cell = TetLinks::cell_of(x.next), tri = links_->tri_of(x.next);
        } else {
            const int32_t next = x.next == kViaTwin ? cells.twin[static_cast<std::size_t>(x.tri)]
                                 : x.next == TetLink::kExterior ? -1
                                                                : TetLink::kOther - x.next;
            if (next < 0) {
                joins_ = -1;
                return x.tri;
            }
            tri = next, cell = cells.tri_cell[static_cast<std::size_t>(tri)];
        }
        joins_ = pushed_exit ? tri : -1;
        strict = x.strict, hin = x.hit, seed = &x.seed;
    }
    return -1;
}

int32_t Walker::from_eye(const std::vector<int32_t>& eye_cells) {
    const RawSegment* start = nullptr;
    s_.pieces.clear();
    for (int32_t c : eye_cells) clip_cell(g_, c, f_, force_general_, ctx_, cc_, s_.pieces);
    for (const RawSegment& p : s_.pieces) {
        if (p.in != kEyeEnd) continue;
        if (start) return -2; // two cells around the eye hold the ray's start: they overlap
        start = &p;
    }
    if (!start) return -1;
    const RawSegment seg = *start;
    out_.push_back(seg);
    const int32_t next = g_.cells().twin[static_cast<std::size_t>(seg.out)];
    if (next < 0) return seg.out;
    const RayHit carried{seg.t_out, seg.s_out};
    joins_ = next;
    const int32_t x = from(next, false, &carried);
    return x >= 0 ? x : -2;
}

// The exterior triangles the perturbed line crosses, with t > 0 for perspective rays, sorted by
// exact parameter.
void exterior_crossings(const EmbreeScene& scene, const EndGeometry& g, const RayFrame& f,
                        WalkScratch& s, ExactContext& ctx, ClipCounters& cc, WalkCounters& wc) {
    s.candidates.clear(), s.crossings.clear();
    scene.candidates(f.ray, s.candidates);
    std::sort(s.candidates.begin(), s.candidates.end());
    s.candidates.erase(std::unique(s.candidates.begin(), s.candidates.end()), s.candidates.end());
    wc.exterior_candidates += s.candidates.size();
    for (int32_t tri : s.candidates) {
        TriClass cl = classify_alone(g, tri, f, ctx);
        cc.coplanar += cl.coplanar ? 1 : 0;
        if (!cl.crossed) continue;
        if (f.perspective &&
            (cl.at_eye || cl.star || g.plane_sign(tri, cl.sigma, f, ctx) != Sign::positive))
            continue; // at or behind the eye: the cells around the eye start the ray there
        s.crossings.push_back({tri, cl.sigma, cl.strict});
    }
    auto& c = s.crossings;
    for (std::size_t i = 1; i < c.size(); ++i) // insertion sort: a handful of crossings
        for (std::size_t j = i; j > 0 && g.compare(c[j - 1].tri, c[j - 1].sigma, c[j].tri,
                                                   c[j].sigma, f, ctx) == Sign::positive;
             --j)
            std::swap(c[j - 1], c[j]);
}

} // namespace

std::vector<int32_t> cells_around_eye(const Mesh& mesh, const CellTable& cells, const Vec3& eye) {
    std::vector<int32_t> out;
    for (std::size_t c = 0; c < cells.cells.size(); ++c) {
        if (cells.cells[c].ntri == 0) continue;
        Bounds3 b;
        for (int32_t v : mesh.cell(c)) b.extend(mesh.points[static_cast<std::size_t>(v)]);
        if (b.lo.x <= eye.x && eye.x <= b.hi.x && b.lo.y <= eye.y && eye.y <= b.hi.y &&
            b.lo.z <= eye.z && eye.z <= b.hi.z)
            out.push_back(static_cast<int32_t>(c));
    }
    return out;
}

bool walk_ray(const EmbreeScene& exterior, const EndGeometry& g, const RayFrame& f,
              const std::vector<int32_t>& eye_cells, bool force_general, WalkScratch& s,
              ExactContext& ctx, ClipCounters& cc, WalkCounters& wc, std::vector<RawSegment>& out) {
    exterior_crossings(exterior, g, f, s, ctx, cc, wc);
    const auto& c = s.crossings;
    std::vector<uint8_t> used(c.size(), 0);
    auto same_t = [&](std::size_t a, std::size_t b) {
        return g.compare(c[a].tri, c[a].sigma, c[b].tri, c[b].sigma, f, ctx) == Sign::zero;
    };
    // The walk left through exterior triangle x: it must be the first open crossing, up to ties.
    auto consume_exit = [&](int32_t x) {
        std::size_t first = c.size();
        for (std::size_t k = 0; k < c.size(); ++k) {
            if (used[k]) continue;
            if (first == c.size()) first = k;
            if (c[k].tri != x) continue;
            if (k != first && !same_t(first, k)) return false; // a crossing skipped inside
            used[k] = 1;
            return true;
        }
        return false;
    };
    Walker walker(g, f, force_general, s, ctx, cc, wc, out);
    if (f.perspective && !eye_cells.empty()) {
        int32_t x = walker.from_eye(eye_cells);
        if (x == -2 || (x >= 0 && !consume_exit(x))) return false;
    }
    for (;;) {
        std::size_t first = c.size(), entry = c.size();
        for (std::size_t k = 0; k < c.size() && entry == c.size(); ++k) {
            if (used[k]) continue;
            if (first == c.size()) first = k;
            if (k != first && !same_t(first, k)) break;
            if (c[k].sigma == Sign::negative) entry = k;
        }
        if (first == c.size()) return true;
        if (entry == c.size()) return false; // leaving the mesh without having entered
        used[entry] = 1;
        int32_t x = walker.from(c[entry].tri, c[entry].strict, nullptr);
        if (x < 0 || !consume_exit(x)) return false;
    }
}

} // namespace vo::oracle_detail
