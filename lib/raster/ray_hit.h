#pragma once
// Where a pixel ray meets a triangle, in double (approximate): the ray parameter of the hit with
// the triangle's plane and the linearly interpolated scalar there. The renderer and the oracle
// both call these, so that for the same ray and triangle they composite bit-identical segments;
// which triangles a ray meets is decided exactly elsewhere (raster/coverage.h, oracle/).
#include "core/vec.h"
#include "view/view.h"

namespace vo {

struct RayHit {
    double t;  // ray parameter: point = origin + t * dir
    double s;  // scalar interpolated at the hit
};

// Approximate: t = N.(a - o) / (N.d) with N = (b - a) x (c - a); the scalar by barycentric
// weights from the three edge functions det(x - o, y - o, d), normalised by their sum.
inline RayHit ray_triangle_hit(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c,
                               double sa, double sb, double sc) {
    Vec3 n = cross(b - a, c - a);
    double t = dot(n, a - ray.origin) / dot(n, ray.dir);
    Vec3 pa = a - ray.origin, pb = b - ray.origin, pc = c - ray.origin;
    double wa = dot(cross(pb, pc), ray.dir);  // weight of a: the edge opposite a
    double wb = dot(cross(pc, pa), ray.dir);
    double wc = dot(cross(pa, pb), ray.dir);
    double sum = wa + wb + wc;
    double s = sum != 0 ? (wa * sa + wb * sb + wc * sc) / sum : (sa + sb + sc) / 3.0;
    return {t, s};
}

}  // namespace vo
