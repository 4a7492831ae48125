// The power sort (Max, Hanrahan, Crawfis 1990; Cignoni et al.; paper section 3.3).
#include "core/check.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "sort/baselines.h"

#include <cmath>

namespace vo {

namespace {

double det3(Vec3 a, Vec3 b, Vec3 c) {
    return dot(a, cross(b, c));
}

PowerSphere point_sphere(Vec3 centroid) {
    return {centroid, 0.0};
}

// The circumsphere of a tetrahedron from its edge vectors q_i = p_i - p_0:
// x = (|q1|^2 q2 x q3 + |q2|^2 q3 x q1 + |q3|^2 q1 x q2) / (2 q1 . (q2 x q3)), centre p0 + x.
bool tet_circumsphere(const Vec3 p[4], PowerSphere& out) {
    Vec3 q1 = p[1] - p[0], q2 = p[2] - p[0], q3 = p[3] - p[0];
    double den = 2.0 * det3(q1, q2, q3);
    if (den == 0) return false;
    Vec3 x =
        (dot(q1, q1) * cross(q2, q3) + dot(q2, q2) * cross(q3, q1) + dot(q3, q3) * cross(q1, q2)) /
        den;
    out = {p[0] + x, dot(x, x)};
    return is_finite(out.centre) && std::isfinite(out.radius2);
}

// Least squares about the vertex centroid m (q_i = p_i - m, sum q_i = 0): minimising
// sum (|q_i|^2 - 2 q_i . x - k)^2 decouples into k = mean |q_i|^2 and S x = (1/2) sum |q_i|^2 q_i
// with S = sum q_i q_i^T (solved by Cramer's rule); centre m + x, radius^2 = |x|^2 + k.
bool least_squares_sphere(const Vec3* p, std::size_t n, Vec3 m, PowerSphere& out) {
    double S[3][3] = {}, k = 0;
    Vec3 rhs;
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 q = p[i] - m;
        double q2 = dot(q, q);
        k += q2, rhs += (0.5 * q2) * q;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) S[r][c] += q[r] * q[c];
    }
    k /= static_cast<double>(n);
    Vec3 c0{S[0][0], S[1][0], S[2][0]}, c1{S[0][1], S[1][1], S[2][1]},
        c2{S[0][2], S[1][2], S[2][2]};
    double d = det3(c0, c1, c2);
    if (!(d > 0)) return false; // S is positive semidefinite: 0 when the points are coplanar
    Vec3 x{det3(rhs, c1, c2) / d, det3(c0, rhs, c2) / d, det3(c0, c1, rhs) / d};
    out = {m + x, dot(x, x) + k};
    return is_finite(out.centre) && std::isfinite(out.radius2);
}

} // namespace

PowerSphere power_sphere(const Mesh& mesh, std::size_t cell, bool degenerate) {
    auto ids = mesh.cell(cell);
    Vec3 p[8], m;
    const std::size_t n = ids.size();
    VO_CHECK(n >= 4 && n <= 8);
    for (std::size_t i = 0; i < n; ++i)
        p[i] = mesh.points[static_cast<std::size_t>(ids[i])], m += p[i];
    m = m / static_cast<double>(n);
    PowerSphere s;
    if (degenerate) return point_sphere(m);
    bool ok = n == 4 ? tet_circumsphere(p, s) : least_squares_sphere(p, n, m, s);
    return ok ? s : point_sphere(m);
}

PowerSorter::PowerSorter(const Topology& topo) : topo_(topo), spheres_(topo.num_cells()) {
    for (std::size_t c = 0; c < spheres_.size(); ++c)
        spheres_[c] = power_sphere(topo.mesh(), c, topo.status(c) == CellStatus::degenerate);
}

std::string PowerSorter::guarantee() const {
    return "exact (image and object space, acyclic) for strictly Delaunay meshes: every cell's "
           "vertices on a sphere excluding all other vertices; a heuristic otherwise (ties of "
           "cospherical cells by index); spheres approximate in double";
}

SortResult PowerSorter::sort(const Camera& cam, const SortOptions& opt) const {
    SortResult res;
    Stopwatch clock;
    std::vector<double> keys(spheres_.size());
    const Vec3 e = cam.eye(), f = cam.forward();
    const bool persp = cam.perspective();
    parallel_for(keys.size(), opt.threads, [&](std::size_t b, std::size_t end, unsigned) {
        for (std::size_t c = b; c < end; ++c) {
            Vec3 d = spheres_[c].centre - e;
            // Perspective: the power of the eye; orthographic: the circumcentre depth.
            keys[c] = persp ? dot(d, d) - spheres_[c].radius2 : dot(d, f);
        }
    });
    std::size_t scratch = 0;
    res.order = order_by_decreasing(keys, &scratch);
    res.stats.times.dfs = clock.lap();
    res.stats.n = static_cast<int64_t>(topo_.num_cells());
    res.stats.peak_bytes =
        keys.capacity() * sizeof(double) + scratch + res.order.capacity() * sizeof(int32_t);
    return res;
}

} // namespace vo
