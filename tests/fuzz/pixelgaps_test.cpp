// The `pixelgaps` family: exact rotation, exact gaps down to far below a pixel.
#include "core/error.h"
#include "families/pixelgaps.h"
#include "families/registry.h"
#include "families/views.h"
#include "family_cases.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::families;

namespace {

PixelGapsParams small(uint64_t seed) {
    PixelGapsParams p;
    p.nx = 3, p.ny = 2, p.layers = 2, p.slabs = 3, p.seed = seed;
    return p;
}

// The exact world point of lattice point (i, j, k) of slab s, from the layout alone.
Vec3 lattice_point(const PixelGapsLayout& l, const PixelGapsParams& p, int s, int i, int j, int k) {
    const int64_t u = l.unit_cells, g = l.unit_gap, nz = int64_t(p.layers) * p.slabs;
    const int64_t x[3] = {u * i - u * p.nx / 2, u * j - u * p.ny / 2,
                          u * (s * p.layers + k) + g * s - (u * nz + g * (p.slabs - 1)) / 2};
    Vec3 out;
    for (int r = 0; r < 3; ++r)
        out[r] = std::ldexp(static_cast<double>(l.matrix[r][0] * x[0] + l.matrix[r][1] * x[1] +
                                                l.matrix[r][2] * x[2]),
                            l.exponent);
    return out;
}

struct Less {
    bool operator()(const Vec3& a, const Vec3& b) const {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    }
};

} // namespace

TEST(PixelGaps, RotationIsExactlyOrthogonal) {
    for (uint64_t seed = 0; seed < 20; ++seed) {
        PixelGapsLayout l = pixelgaps_layout(small(seed));
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                int64_t d = 0;
                for (int r = 0; r < 3; ++r) d += l.matrix[r][a] * l.matrix[r][b];
                EXPECT_EQ(d, a == b ? l.norm * l.norm : 0);
            }
        const auto& m = l.matrix;
        int64_t det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        EXPECT_EQ(det, l.norm * l.norm * l.norm); // a proper rotation
        EXPECT_GE(l.norm, 3);
    }
}

TEST(PixelGaps, GapsAreExactTranslationsAlongTheNormal) {
    for (double gap : {0.0, 1e-7, 0.01, 2.5}) {
        PixelGapsParams p = small(7);
        p.gap = gap;
        PixelGapsLayout l = pixelgaps_layout(p);
        EXPECT_NEAR(l.gap, gap, 4e-9);
        EXPECT_NEAR(l.cell, 1.0, 4e-9);
        Mesh m = make_pixelgaps(p);
        // Every point is the exact image of its lattice point; slab s's top plane and slab
        // s + 1's bottom plane are the same lattice points moved by exactly M (0, 0, gap) 2^e.
        std::set<Vec3, Less> points(m.points.begin(), m.points.end());
        EXPECT_EQ(points.size(), m.points.size() - (gap == 0 ? (p.slabs - 1) * 12u : 0u));
        for (int s = 0; s < p.slabs; ++s)
            for (int k = 0; k <= p.layers; ++k)
                for (int j = 0; j <= p.ny; ++j)
                    for (int i = 0; i <= p.nx; ++i)
                        ASSERT_TRUE(points.count(lattice_point(l, p, s, i, j, k)));
        Vec3 shift;
        for (int r = 0; r < 3; ++r)
            shift[r] = std::ldexp(static_cast<double>(l.matrix[r][2] * l.unit_gap), l.exponent);
        for (int s = 0; s + 1 < p.slabs; ++s)
            for (int j = 0; j <= p.ny; ++j)
                for (int i = 0; i <= p.nx; ++i) {
                    Vec3 top = lattice_point(l, p, s, i, j, p.layers);
                    Vec3 bottom = lattice_point(l, p, s + 1, i, j, 0);
                    EXPECT_EQ(bottom - top, shift);
                }
        EXPECT_NEAR(length(shift), l.gap, 1e-15 + 1e-12 * l.gap);
        TopologyReport r = test::check_family_topology(m);
        EXPECT_EQ(r.components, p.slabs);
        EXPECT_EQ(r.exterior_tris,
                  4 * p.nx * p.ny * p.slabs + 4 * (p.nx + p.ny) * p.layers * p.slabs);
    }
}

TEST(PixelGaps, GapBelowOnePixelOfAFramedView) {
    // The intended use: a gap of a tenth of a pixel of a 512-pixel framed view.
    PixelGapsParams p = small(3);
    Mesh probe = make_pixelgaps(p);
    double pixel = framed_pixel_size(probe.bounds(), {1, 1, 1}, 512, 512, Projection::orthographic);
    p.gap = 0.1 * pixel;
    PixelGapsLayout l = pixelgaps_layout(p);
    EXPECT_GT(l.gap, 0.0);
    EXPECT_LT(l.gap, 0.11 * pixel);
    test::check_family_topology(make_pixelgaps(p));
}

TEST(PixelGaps, AxisOrientationIsTheIdentity) {
    PixelGapsParams p = small(1);
    p.random_orientation = false, p.cell = 0.5;
    PixelGapsLayout l = pixelgaps_layout(p);
    EXPECT_EQ(l.norm, 1);
    EXPECT_EQ(l.normal, (Vec3{0, 0, 1}));
    Mesh m = make_pixelgaps(p);
    for (const Vec3& q : m.points) // the identity: x, y are multiples of half a cell
        for (int a = 0; a < 2; ++a) EXPECT_EQ(q[a] / 0.25, std::floor(q[a] / 0.25));
    EXPECT_EQ(lattice_point(l, p, 0, 1, 0, 0) - lattice_point(l, p, 0, 0, 0, 0), (Vec3{0.5, 0, 0}));
}

TEST(PixelGaps, BadGapsAreUsageErrors) {
    PixelGapsParams p = small(1);
    p.gap = 17;
    EXPECT_THROW(make_pixelgaps(p), UsageError); // more than 16 cells
    p.gap = 1e-10;
    EXPECT_THROW(make_pixelgaps(p), UsageError); // below the resolution
    EXPECT_THROW(generate("pixelgaps", {{"slabs", "1"}}, 0), UsageError);
}
