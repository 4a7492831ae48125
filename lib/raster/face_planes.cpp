#include "raster/face_planes.h"

#include <cmath>
#include <limits>

namespace vo {

namespace {

constexpr double kU = bounds::kUnitRoundoff;
constexpr double kUf = 0x1p-24; // float unit roundoff

// The smallest float >= v (v >= 0).
float up(double v) {
    auto f = static_cast<float>(v);
    if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

// Plane of (a, b, c) relative to ref, with the bounds of PlaneF (derivation inline).
PlaneF make_plane(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& ref) {
    Vec3 a1 = a - ref, b1 = b - ref, c1 = c - ref; // each off by <= u |x1|
    Vec3 B = b1 - a1, C = c1 - a1;
    // |B - (b - a)| <= u (|B| + |a1| + |b1|), likewise C.
    Vec3 eB = kU * (abs(B) + abs(a1) + abs(b1)), eC = kU * (abs(C) + abs(a1) + abs(c1));
    Vec3 N = cross(B, C);
    Vec3 aB = abs(B) + eB, aC = abs(C) + eC;
    // |N~ - N| <= gamma2 (|B_y C_z| + |B_z C_y|) + the propagated input errors.
    Vec3 dN{bounds::gamma(2) * (std::fabs(B.y * C.z) + std::fabs(B.z * C.y)) + eB.y * aC.z +
                aB.y * eC.z + eB.z * aC.y + aB.z * eC.y,
            bounds::gamma(2) * (std::fabs(B.z * C.x) + std::fabs(B.x * C.z)) + eB.z * aC.x +
                aB.z * eC.x + eB.x * aC.z + aB.x * eC.z,
            bounds::gamma(2) * (std::fabs(B.x * C.y) + std::fabs(B.y * C.x)) + eB.x * aC.y +
                aB.x * eC.y + eB.y * aC.x + aB.y * eC.x};
    double m = max_abs(N);
    double s = m > 0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0; // exact power-of-two scale
    PlaneF p{};
    Vec3 sN = s * N, sdN = s * dN;
    double w = -dot(sN, a1);
    for (int k = 0; k < 3; ++k) p.n[k] = static_cast<float>(sN[k]);
    p.w = static_cast<float>(w);
    Vec3 nf{p.n[0], p.n[1], p.n[2]};
    // Coefficient error: rounding to float, the exact normal's error, e' rounding (u |s N|),
    // and the evaluation of n . e' + w (gamma4 |n|).
    Vec3 dnf = sdN + kUf * abs(nf) + kU * (abs(sN) + sdN) + bounds::gamma(4) * abs(nf);
    // w: float rounding, its double evaluation, the normal's error times |a1|, a1's rounding.
    double dw = kUf * std::fabs(static_cast<double>(p.w)) +
                bounds::gamma(3) * dot(abs(sN), abs(a1)) + dot(sdN, abs(a1)) +
                kU * dot(abs(sN) + sdN, abs(a1));
    p.kappa = up((dnf.x + dnf.y + dnf.z) * (1.0 + 64 * kU));
    p.lambda = up((dw + bounds::gamma(4) * std::fabs(static_cast<double>(p.w))) * (1.0 + 64 * kU) +
                  0x1p-1000);
    if (!std::isfinite(p.kappa) || !std::isfinite(p.lambda) || !std::isfinite(p.w))
        p.kappa = p.lambda = std::numeric_limits<float>::infinity(); // always exact
    return p;
}

} // namespace

FacePlanes::FacePlanes(const Topology& topo) {
    const auto& pts = topo.mesh().points;
    ref_ = topo.mesh().bounds().center();
    auto P = [&](int32_t v) -> const Vec3& { return pts[static_cast<std::size_t>(v)]; };
    interior_.reserve(topo.interior_tris().size());
    for (const InteriorTri& t : topo.interior_tris())
        interior_.push_back(make_plane(P(t.v[0]), P(t.v[1]), P(t.v[2]), ref_));
    exterior_.reserve(topo.exterior_tris().size());
    for (const ExteriorTri& t : topo.exterior_tris())
        exterior_.push_back(make_plane(P(t.v[0]), P(t.v[1]), P(t.v[2]), ref_));
}

std::size_t FacePlanes::memory_bytes() const {
    return (interior_.capacity() + exterior_.capacity()) * sizeof(PlaneF);
}

FacingTest::FacingTest(const Camera& cam, const Vec3& ref)
    : perspective_(cam.perspective()), e_(cam.eye() - ref), f_(cam.forward()), eye_(cam.eye()) {
    emax_ = max_abs(e_);
    fmax_ = max_abs(f_);
}

Sign FacingTest::slow(double v, const Vec3& a, const Vec3& b, const Vec3& c,
                      ExactContext& ctx) const {
    ++ctx.stats[PredicateKind::arrow];
    if (!ctx.exact()) return sign_of(v);
    return perspective_ ? exact::orient3d(a, b, c, eye_) : -exact::orient_dir(a, b, c, f_);
}

} // namespace vo
