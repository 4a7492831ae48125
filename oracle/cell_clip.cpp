#include "oracle/cell_clip.h"

#include "core/check.h"
#include "oracle/cell_work.h"
#include "oracle/depth.h"
#include "oracle/exact_params.h"
#include "raster/ray_hit.h"

#include <algorithm>

namespace vo::oracle_detail {

// ---------------------------------------------------------------------------------------------
// Segment ends.
// ---------------------------------------------------------------------------------------------

const Vec3& EndGeometry::point(int32_t tri, int corner) const {
    const LocalTri& t = cells_.tris[static_cast<std::size_t>(tri)];
    auto ids = mesh_.cell(static_cast<std::size_t>(cells_.tri_cell[static_cast<std::size_t>(tri)]));
    return mesh_.points[static_cast<std::size_t>(ids[t.v[corner]])];
}

Sign EndGeometry::plane_sign(EndCode a, Sign sigma, const RayFrame& f, ExactContext& ctx) const {
    // t = N.(a - o) / (N.d) and orient3d(a, b, c, o) = N.(o - a).
    return -orient3d(point(a, 0), point(a, 1), point(a, 2), f.ray.origin, ctx) * sigma;
}

namespace {

oracle_exact::ParamDef param_def(const EndGeometry& g, EndCode code) {
    SegmentEnd e = decode_end(code);
    oracle_exact::ParamDef p;
    if (e.kind == SegmentEnd::Kind::eye) return p;
    p.kind = e.kind == SegmentEnd::Kind::plane ? oracle_exact::ParamDef::Kind::plane
                                               : oracle_exact::ParamDef::Kind::edge_line;
    p.a = g.point(e.tri, e.edge);
    p.b = g.point(e.tri, (e.edge + 1) % 3);
    p.c = g.point(e.tri, (e.edge + 2) % 3);
    return p;
}

} // namespace

Sign EndGeometry::compare(EndCode a, Sign sigma_a, EndCode b, Sign sigma_b, const RayFrame& f,
                          ExactContext& ctx) const {
    if (a == b) return Sign::zero;
    if (a >= 0 && b >= 0) {
        if (cells_.tri_geo[static_cast<std::size_t>(a)] ==
            cells_.tri_geo[static_cast<std::size_t>(b)])
            return Sign::zero; // the two copies of one interior triangle
        return compare_plane_hits(point(a, 0), point(a, 1), point(a, 2), sigma_a, point(b, 0),
                                  point(b, 1), point(b, 2), sigma_b, f.ray.origin, f.ray.dir,
                                  scale_, ctx);
    }
    if (a == kEyeEnd && b >= 0) return -plane_sign(b, sigma_b, f, ctx);
    if (a >= 0 && b == kEyeEnd) return plane_sign(a, sigma_a, f, ctx);
    // An edge-line end is involved: exact rationals (rare path), counted as a depth adjudication.
    ++ctx.stats[PredicateKind::hit_depth];
    return oracle_exact::compare(param_def(*this, a), param_def(*this, b), f.ray.origin, f.ray.dir);
}

RayHit EndGeometry::plane_hit(int32_t tri, const RayFrame& f) const {
    auto ids = cells_.canonical_ids(mesh_, tri);
    const auto& p = mesh_.points;
    return ray_triangle_hit(
        f.ray, p[static_cast<std::size_t>(ids[0])], p[static_cast<std::size_t>(ids[1])],
        p[static_cast<std::size_t>(ids[2])], scalar(ids[0]), scalar(ids[1]), scalar(ids[2]));
}

RayHit EndGeometry::edge_line_hit(EndCode code, const RayFrame& f) const {
    SegmentEnd e = decode_end(code);
    double t = oracle_exact::value(param_def(*this, code), f.ray.origin, f.ray.dir);
    auto ids = cells_.vertex_ids(mesh_, e.tri);
    int32_t va = ids[static_cast<std::size_t>(e.edge)],
            vb = ids[static_cast<std::size_t>((e.edge + 1) % 3)];
    const Vec3& a = mesh_.points[static_cast<std::size_t>(va)];
    Vec3 ab = mesh_.points[static_cast<std::size_t>(vb)] - a;
    Vec3 x = f.ray.origin + t * f.ray.dir;
    double len2 = dot(ab, ab);
    double lambda = len2 > 0 ? std::clamp(dot(x - a, ab) / len2, 0.0, 1.0) : 0.0;
    return {t, scalar(va) + lambda * (scalar(vb) - scalar(va))};
}

// ---------------------------------------------------------------------------------------------
// Convex cells.
// ---------------------------------------------------------------------------------------------

namespace {

struct Crossed {
    int32_t tri = -1;
    bool strict = true;
};

// Keeps the crossed front triangle with the largest plane parameter (entry) or the crossed back
// triangle with the smallest (exit); several exist only when an edge's line passes through the
// eye. Ties keep the lower triangle index.
void keep_extreme(CellWork& w, Crossed& cur, int32_t tri, const TriClass& cl) {
    if (cur.tri >= 0) {
        Sign s = w.g.compare(tri, cl.sigma, cur.tri, cl.sigma, w.f, w.ctx);
        bool better = cl.sigma == Sign::negative ? s == Sign::positive : s == Sign::negative;
        if (!better) return;
    }
    cur = {tri, cl.strict};
}

// A convex cell is met iff the perturbed ray crosses a front and a back triangle whose plane
// parameters are strictly ordered, and the ray lies in none of its face planes (README.md).
void clip_convex(CellWork& w, ClipCounters& cnt, std::vector<RawSegment>& out) {
    Crossed front, back;
    bool touched_edge = false;
    for (uint32_t k = 0; k < w.geom.ntri; ++k) {
        const LocalTri& t = w.g.cells().tris[w.geom.tri_begin + k];
        if (t.degenerate) continue;
        TriClass cl = classify(w, t);
        if (cl.coplanar) { // in a supporting plane: no interior point on the line
            ++cnt.coplanar;
            return;
        }
        if (!cl.crossed) continue;
        touched_edge = touched_edge || !cl.strict;
        keep_extreme(w, cl.sigma == Sign::negative ? front : back,
                     static_cast<int32_t>(w.geom.tri_begin + k), cl);
        // Strict entry and exit found: a line through a convex cell crosses its boundary only
        // there, and lies in none of its face planes (README.md), so the rest cannot matter.
        if (front.tri >= 0 && back.tri >= 0 && front.strict && back.strict) break;
    }
    if (touched_edge) ++cnt.edge_vertex;
    if (front.tri < 0 || back.tri < 0) {
        if (front.tri >= 0 || back.tri >= 0) ++cnt.grazes;
        return;
    }
    const RayFrame& f = w.f;
    bool clipped = false;
    if (f.perspective) {
        if (w.g.plane_sign(back.tri, Sign::positive, f, w.ctx) != Sign::positive) return;
        clipped = w.g.plane_sign(front.tri, Sign::negative, f, w.ctx) != Sign::positive;
    }
    // Two strict crossings of a convex cell are its entry and exit, distinct points; otherwise
    // the ray may only touch the cell at an edge or vertex (a graze).
    if (!clipped && !(front.strict && back.strict) &&
        w.g.compare(front.tri, Sign::negative, back.tri, Sign::positive, f, w.ctx) !=
            Sign::negative) {
        ++cnt.grazes;
        return;
    }
    RayHit hin = w.g.plane_hit(front.tri, f), hout = w.g.plane_hit(back.tri, f);
    RawSegment s{w.cell, plane_end(front.tri), plane_end(back.tri), hin.t, hout.t, hin.s, hout.s};
    if (clipped) {
        ++cnt.eye_clipped;
        s.in = kEyeEnd;
        s.t_in = 0.0;
        s.s_in = eye_scalar(hin, hout);
    }
    out.push_back(s);
}

} // namespace

void clip_cell(const EndGeometry& g, int32_t c, const RayFrame& f, bool force_general,
               ExactContext& ctx, ClipCounters& counters, std::vector<RawSegment>& out) {
    CellWork w(g, f, ctx, c);
    if (w.geom.ntri == 0) return; // degenerate cell: no interior
    if (w.geom.convex && !force_general)
        clip_convex(w, counters, out);
    else
        clip_general(w, counters, out);
}

} // namespace vo::oracle_detail
