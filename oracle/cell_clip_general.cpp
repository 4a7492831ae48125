// The general ray-cell algorithm (README.md, "non-convex cells"): the winding number of the cell
// surface along the perturbed ray, from its exactly sorted triangle crossings, is positive on
// the open stretches of the ray inside the cell; the stretches where the ray lies in one of the
// cell's triangles (boundary, not interior) are then removed. Segments separated only by a point
// where the ray touches the boundary from inside are kept as one.
#include "oracle/cell_work.h"
#include "oracle/exact_params.h"

#include <vector>

namespace vo::oracle_detail {

namespace {

struct Crossing {
    int32_t tri;
    Sign sigma;
};

struct Piece {
    EndCode in, out;
};

// Crossings at one exact parameter: their net winding change and the lowest entering and
// exiting triangles (the ends a segment takes there).
struct Group {
    int jump = 0;
    int32_t enter = -1, exit = -1;
};

Sign compare_crossings(CellWork& w, const Crossing& a, const Crossing& b) {
    return w.g.compare(a.tri, a.sigma, b.tri, b.sigma, w.f, w.ctx);
}

std::vector<Group> sorted_groups(CellWork& w, std::vector<Crossing>& c) {
    for (std::size_t i = 1; i < c.size(); ++i) // insertion sort: a handful of crossings
        for (std::size_t j = i; j > 0 && compare_crossings(w, c[j - 1], c[j]) == Sign::positive;
             --j)
            std::swap(c[j - 1], c[j]);
    std::vector<Group> groups;
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (i == 0 || compare_crossings(w, c[i - 1], c[i]) != Sign::zero) groups.emplace_back();
        Group& g = groups.back();
        int32_t& end = c[i].sigma == Sign::negative ? g.enter : g.exit;
        g.jump += c[i].sigma == Sign::negative ? 1 : -1;
        if (end < 0 || c[i].tri < end) end = c[i].tri;
    }
    return groups;
}

// The stretches of positive winding, computed from the far end (winding 0 beyond the last
// crossing), so that perspective rays need no crossing at or behind the eye.
std::vector<Piece> winding_pieces(const std::vector<Group>& groups, bool perspective,
                                  ClipCounters& cnt) {
    std::vector<int> after(groups.size());
    int wv = 0;
    for (std::size_t g = groups.size(); g-- > 0;) {
        after[g] = wv;
        wv -= groups[g].jump;
    }
    if (!perspective && wv != 0) ++cnt.winding_inconsistent;
    std::vector<Piece> pieces;
    bool open = perspective && wv > 0;
    EndCode start = kEyeEnd;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        if (!open && after[g] > 0 && groups[g].enter >= 0) {
            open = true;
            start = groups[g].enter;
        } else if (open && after[g] <= 0 && groups[g].exit >= 0) {
            pieces.push_back({start, groups[g].exit});
            open = false;
        }
    }
    return pieces;
}

// Removes the closed stretch [lo, hi] (the ray lying in a face triangle) from every piece.
void subtract(CellWork& w, std::vector<Piece>& pieces, EndCode lo, EndCode hi) {
    auto cmp = [&](EndCode a, Sign sa, EndCode b, Sign sb) {
        return w.g.compare(a, sa, b, sb, w.f, w.ctx);
    };
    const Sign in = Sign::negative, out = Sign::positive, none = Sign::zero;
    std::vector<Piece> kept;
    for (const Piece& p : pieces) {
        if (cmp(p.out, out, lo, none) != Sign::positive ||
            cmp(p.in, in, hi, none) != Sign::negative) {
            kept.push_back(p);
            continue;
        }
        if (cmp(p.in, in, lo, none) == Sign::negative) kept.push_back({p.in, lo});
        if (cmp(hi, none, p.out, out) == Sign::negative) kept.push_back({hi, p.out});
    }
    pieces.swap(kept);
}

RayHit end_hit(const CellWork& w, EndCode code) {
    return code >= 0 ? w.g.plane_hit(code, w.f) : w.g.edge_line_hit(code, w.f);
}

void emit(CellWork& w, const std::vector<Piece>& pieces, int32_t behind, ClipCounters& cnt,
          std::vector<RawSegment>& out) {
    for (const Piece& p : pieces) {
        RayHit hout = end_hit(w, p.out);
        RayHit hin{0.0, hout.s};
        if (p.in == kEyeEnd) {
            ++cnt.eye_clipped;
            if (behind >= 0) hin.s = eye_scalar(w.g.plane_hit(behind, w.f), hout);
        } else {
            hin = end_hit(w, p.in);
        }
        out.push_back({w.cell, p.in, p.out, hin.t, hout.t, hin.s, hout.s});
    }
}

} // namespace

void clip_general(CellWork& w, ClipCounters& cnt, std::vector<RawSegment>& out) {
    ++cnt.general_tests;
    std::vector<Crossing> crossings;
    std::vector<int32_t> coplanar;
    int32_t behind = -1; // perspective: the nearest entering crossing at or behind the eye
    bool touched_edge = false;
    for (uint32_t k = 0; k < w.geom.ntri; ++k) {
        const LocalTri& t = w.g.cells().tris[w.geom.tri_begin + k];
        if (t.degenerate) continue;
        auto tri = static_cast<int32_t>(w.geom.tri_begin + k);
        TriClass cl = classify(w, t);
        if (cl.coplanar) coplanar.push_back(tri);
        if (!cl.crossed) continue;
        touched_edge = touched_edge || !cl.strict;
        if (w.f.perspective &&
            (cl.star || w.g.plane_sign(tri, cl.sigma, w.f, w.ctx) != Sign::positive)) {
            if (cl.sigma == Sign::negative &&
                (behind < 0 ||
                 w.g.compare(tri, cl.sigma, behind, cl.sigma, w.f, w.ctx) == Sign::positive))
                behind = tri;
            continue;
        }
        crossings.push_back({tri, cl.sigma});
    }
    if (touched_edge) ++cnt.edge_vertex;
    if (!coplanar.empty()) ++cnt.coplanar;
    std::vector<Piece> pieces = winding_pieces(sorted_groups(w, crossings), w.f.perspective, cnt);
    for (int32_t tri : coplanar) {
        if (pieces.empty()) break;
        oracle_exact::Overlap ov = oracle_exact::coplanar_overlap(
            w.g.point(tri, 0), w.g.point(tri, 1), w.g.point(tri, 2), w.f.ray.origin, w.f.ray.dir);
        if (ov.positive)
            subtract(w, pieces, edge_line_end(tri, ov.lo_edge), edge_line_end(tri, ov.hi_edge));
    }
    if (pieces.empty() && !crossings.empty()) ++cnt.grazes;
    emit(w, pieces, behind, cnt, out);
}

} // namespace vo::oracle_detail
