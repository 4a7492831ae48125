#pragma once
// An independent exact reference for the predicate tests: GMP rationals (gmpxx), which hold any
// double exactly (mpq_set_d) — a different code path from the CGAL Mpzf fallbacks under test.
#include "core/sign.h"
#include "core/vec.h"

#include <gmpxx.h>

namespace vo::test {

struct Q3 {
    mpq_class x, y, z;
};
inline Q3 q3(const Vec3& v) {
    return {mpq_class(v.x), mpq_class(v.y), mpq_class(v.z)};
}
inline Q3 operator-(const Q3& a, const Q3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Q3 cross(const Q3& a, const Q3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline mpq_class dot(const Q3& a, const Q3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Sign sgn(const mpq_class& q) {
    return sign_of(mpq_sgn(q.get_mpq_t()));
}

inline Sign ref_orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    Q3 qa = q3(a);
    return test::sgn(dot(cross(q3(b) - qa, q3(c) - qa), q3(d) - qa));
}
inline Sign ref_orient2d(Vec2 a, Vec2 b, Vec2 c) {
    mpq_class r = (mpq_class(b.x) - a.x) * (mpq_class(c.y) - a.y) -
                  (mpq_class(b.y) - a.y) * (mpq_class(c.x) - a.x);
    return test::sgn(r);
}
inline Sign ref_ray_side(const Vec3& a, const Vec3& b, const Vec3& o, const Vec3& d) {
    Q3 qo = q3(o);
    return test::sgn(dot(cross(q3(a) - qo, q3(b) - qo), q3(d)));
}
inline Sign ref_orient_dir(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& v) {
    Q3 qa = q3(a);
    return test::sgn(dot(cross(q3(b) - qa, q3(c) - qa), q3(v)));
}

} // namespace vo::test
