#include "raster/coverage.h"

#include <gmpxx.h>
#include <gtest/gtest.h>
#include <random>

using namespace vo;

namespace {

// An orthographic view along -z whose pixel centres sit exactly on half-integer x, y:
// width = height = ortho_height = n, so pixel (i, j) has its ray at x = i + 0.5 - n/2,
// y = n/2 - 0.5 - j.
View exact_ortho(int n) {
    View v;
    v.width = v.height = n;
    v.eye = {0, 0, 10};
    v.target = {0, 0, 0};
    v.up = {0, 1, 0};
    v.projection = Projection::orthographic;
    v.ortho_height = n;
    return v;
}

// How many of the triangles cover each pixel.
std::vector<int> coverage_counts(const PixelGrid& g, const std::vector<std::array<Vec3, 3>>& tris,
                                 ExactContext& ctx, Sign want_facing) {
    std::vector<int> count(static_cast<std::size_t>(g.width() * g.height()), 0);
    TriangleScan s;
    for (const auto& t : tris) {
        if (!s.setup(g, t[0], t[1], t[2], g.screen(), ctx)) continue;
        EXPECT_EQ(s.facing(), want_facing);
        s.scan(ctx, [&](int i, int j, const PixelHit&) {
            ++count[static_cast<std::size_t>(j * g.width() + i)];
        });
    }
    return count;
}

// A triangulated square grid of (n+1)^2 vertices spanning [-s, s]^2 at height z, vertices on a
// lattice of pitch `step` (so that edges and vertices pass exactly through pixel centres),
// diagonals chosen at random. Counter-clockwise seen from +z.
std::vector<std::array<Vec3, 3>> lattice_triangulation(int n, double s, double step, double z,
                                                       std::mt19937& rng) {
    std::vector<std::array<Vec3, 3>> tris;
    auto P = [&](int i, int j) { return Vec3{-s + i * step, -s + j * step, z}; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            Vec3 a = P(i, j), b = P(i + 1, j), c = P(i + 1, j + 1), d = P(i, j + 1);
            if (rng() & 1)
                tris.push_back({a, b, c}), tris.push_back({a, c, d});
            else
                tris.push_back({a, b, d}), tris.push_back({b, c, d});
        }
    return tris;
}

} // namespace

// A fan of triangles around a vertex placed exactly on a pixel centre, spokes through pixel
// centres: every centre the fan covers is covered exactly once (HARD-PARTS §3).
TEST(Coverage, FanAroundVertexOnPixelCentreCoversOnce) {
    Camera cam(exact_ortho(16));
    PixelGrid g(cam);
    ExactContext ctx;
    Vec3 c{0.5, 0.5, 0}; // the centre of pixel (8, 7)
    std::vector<Vec3> ring = {{6.5, 0.5, 0},  {6.5, 6.5, 0},   {0.5, 6.5, 0},  {-5.5, 4.5, 0},
                              {-5.5, 0.5, 0}, {-3.5, -5.5, 0}, {0.5, -5.5, 0}, {4.5, -3.5, 0}};
    std::vector<std::array<Vec3, 3>> fan;
    for (std::size_t k = 0; k < ring.size(); ++k)
        fan.push_back({c, ring[k], ring[(k + 1) % ring.size()]});
    auto count = coverage_counts(g, fan, ctx, Sign::positive);
    EXPECT_EQ(count[7 * 16 + 8], 1);
    for (int n : count) EXPECT_LE(n, 1);
    EXPECT_GT(ctx.stats[PredicateKind::pixel_edge], 0u); // the on-edge centres went exact
}

// A square triangulated with vertices and edges on pixel centres, larger than the screen:
// every pixel exactly once, front faces and back faces alike.
TEST(Coverage, LatticeTriangulationCoversEveryPixelOnce) {
    for (int seed = 0; seed < 8; ++seed) {
        std::mt19937 rng(static_cast<unsigned>(seed));
        Camera cam(exact_ortho(24));
        PixelGrid g(cam);
        ExactContext ctx;
        auto tris = lattice_triangulation(14, 14.0, 2.0, 0.0, rng);
        auto count = coverage_counts(g, tris, ctx, Sign::positive);
        for (int n : count) ASSERT_EQ(n, 1) << "seed " << seed;
        for (auto& t : tris) std::swap(t[1], t[2]); // the same surface seen from behind
        count = coverage_counts(g, tris, ctx, Sign::negative);
        for (int n : count) ASSERT_EQ(n, 1) << "seed " << seed;
    }
}

// Perspective: a vertex exactly on a pixel ray (the direction vector itself, with the eye at the
// origin) and a fan around it.
TEST(Coverage, PerspectiveFanThroughExactRayPoint) {
    View v;
    v.width = 32, v.height = 24;
    v.eye = {0, 0, 0};
    v.target = {0.1, 0.2, -1};
    v.up = {0, 1, 0};
    v.fovy_deg = 50;
    Camera cam(v);
    PixelGrid g(cam);
    ExactContext ctx;
    Vec3 c = cam.pixel_ray(13, 9).dir; // on the ray of pixel (13, 9) at t = 1
    std::vector<Vec3> ring;
    for (int k = 0; k < 7; ++k) {
        double a = 2 * M_PI * k / 7;
        ring.push_back(c + 0.3 * std::cos(a) * cam.right() + 0.3 * std::sin(a) * cam.up());
    }
    ring[0] = cam.pixel_ray(17, 9).dir;  // a spoke to the right, along the row of centres
    ring[5] = cam.pixel_ray(13, 14).dir; // one straight down, through the centres below
    std::vector<std::array<Vec3, 3>> fan;
    for (std::size_t k = 0; k < ring.size(); ++k)
        fan.push_back({c, ring[k], ring[(k + 1) % ring.size()]});
    // Facing: the fan is counter-clockwise in (r, u), its normal points to the eye: front.
    auto count = coverage_counts(g, fan, ctx, Sign::positive);
    EXPECT_EQ(count[9 * 32 + 13], 1);
    for (int n : count) EXPECT_LE(n, 1);
}

// Faces straddling the eye plane: no clipping is needed, and the scanned set equals a direct
// per-pixel test (all three edge signs exact, ties by the perturbation rule).
TEST(Coverage, ScanAgreesWithDirectTestEvenThroughTheEyePlane) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-3, 3);
    View v;
    v.width = 40, v.height = 30;
    v.eye = {0, 0, 0};
    v.target = {0, 0, -1};
    v.up = {0, 1, 0};
    v.fovy_deg = 70;
    Camera cam(v);
    PixelGrid g(cam);
    ExactContext ctx;
    TriangleScan s;
    int covered = 0;
    for (int trial = 0; trial < 60; ++trial) {
        Vec3 a{U(rng), U(rng), U(rng)}, b{U(rng), U(rng), U(rng)}, c{U(rng), U(rng), U(rng)};
        std::vector<char> hit(static_cast<std::size_t>(40 * 30), 0);
        if (s.setup(g, a, b, c, g.screen(), ctx))
            s.scan(ctx, [&](int i, int j, const PixelHit&) {
                hit[static_cast<std::size_t>(j * 40 + i)] = 1;
            });
        for (int j = 0; j < 30; ++j)
            for (int i = 0; i < 40; ++i) {
                // Direct: the ray eye + t d, t > 0, meets the triangle's interior.
                Ray r = cam.pixel_ray(i, j);
                Sign s0 = exact::ray_side(a, b, r.origin, r.dir),
                     s1 = exact::ray_side(b, c, r.origin, r.dir),
                     s2 = exact::ray_side(c, a, r.origin, r.dir);
                // All three signs equal to sign det(a - e, b - e, c - e): d in the positive cone.
                Sign cone = -exact::orient3d(a, b, c, r.origin);
                bool inside = s0 == cone && s1 == cone && s2 == cone;
                if (inside) ++covered;
                if (s0 != Sign::zero && s1 != Sign::zero && s2 != Sign::zero) {
                    ASSERT_EQ(hit[static_cast<std::size_t>(j * 40 + i)] != 0, inside)
                        << trial << " " << i << " " << j;
                }
            }
    }
    EXPECT_GT(covered, 100);
}

// The approximate ray parameter of every scanned hit lies within its error bound of the exact
// one (GMP rationals), for both projections and a mesh far from the origin.
TEST(Coverage, HitParameterBoundsHold) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> U(-1, 1);
    for (Projection proj : {Projection::perspective, Projection::orthographic}) {
        View v;
        v.width = v.height = 24;
        v.eye = {1e6 + 0.5, 2e6, 3e6 + 4};
        v.target = {1e6, 2e6, 3e6};
        v.projection = proj;
        if (proj == Projection::orthographic) v.ortho_height = 3;
        Camera cam(v);
        PixelGrid g(cam);
        ExactContext ctx;
        TriangleScan s;
        int checked = 0;
        for (int trial = 0; trial < 40; ++trial) {
            Vec3 a = v.target + Vec3{U(rng), U(rng), U(rng)},
                 b = v.target + Vec3{U(rng), U(rng), U(rng)},
                 c = v.target + Vec3{U(rng), U(rng), U(rng)};
            if (!s.setup(g, a, b, c, g.screen(), ctx)) continue;
            s.scan(ctx, [&](int i, int j, const PixelHit& h) {
                Ray r = cam.pixel_ray(i, j);
                auto Q = [](const Vec3& p) {
                    return std::array<mpq_class, 3>{mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)};
                };
                auto qa = Q(a), qb = Q(b), qc = Q(c), qo = Q(r.origin), qd = Q(r.dir);
                std::array<mpq_class, 3> B, C, N, A;
                for (int k = 0; k < 3; ++k)
                    B[k] = qb[k] - qa[k], C[k] = qc[k] - qa[k], A[k] = qa[k] - qo[k];
                N[0] = B[1] * C[2] - B[2] * C[1], N[1] = B[2] * C[0] - B[0] * C[2],
                N[2] = B[0] * C[1] - B[1] * C[0];
                mpq_class t = (N[0] * A[0] + N[1] * A[1] + N[2] * A[2]) /
                              (N[0] * qd[0] + N[1] * qd[1] + N[2] * qd[2]);
                mpq_class err = abs(t - mpq_class(h.t));
                ASSERT_LE(err, mpq_class(h.t_err)) << h.t << " +- " << h.t_err;
                ++checked;
            });
        }
        EXPECT_GT(checked, 500);
    }
}
