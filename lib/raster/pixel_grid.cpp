#include "raster/pixel_grid.h"

#include "predicates/error_bounds.h"

#include <cmath>

namespace vo {

namespace {

constexpr double kU = bounds::kUnitRoundoff;

// max over k of the exact |v[k] - (v[0] + k s)|, bounded from the computed residuals:
// m = fl(v0 + fl(k s)) errs by at most gamma2 (|v0| + k |s|), and |v[k] - m| <= |fl(v[k] - m)|
// (1 + 2u); the sum is rounded up by the final factor.
Vec3 affine_deviation(const std::vector<Vec3>& v, const Vec3& s) {
    Vec3 dev;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const double kd = static_cast<double>(k);
        Vec3 m = v[0] + kd * s;
        Vec3 r = abs(v[k] - m) * (1.0 + 2.0 * kU) + bounds::gamma(2) * (abs(v[0]) + kd * abs(s));
        dev = max(dev, r);
    }
    return dev * (1.0 + 8.0 * kU);
}

} // namespace

PixelGrid::PixelGrid(const Camera& cam) : cam_(&cam) {
    col_.resize(static_cast<std::size_t>(cam.width()));
    row_.resize(static_cast<std::size_t>(cam.height()));
    for (int i = 0; i < cam.width(); ++i) {
        col_[static_cast<std::size_t>(i)] = cam.column_base(i);
        col_max_ = max(col_max_, abs(col_[static_cast<std::size_t>(i)]));
    }
    for (int j = 0; j < cam.height(); ++j) {
        row_[static_cast<std::size_t>(j)] = cam.row_offset(j);
        row_max_ = max(row_max_, abs(row_[static_cast<std::size_t>(j)]));
    }
    build_model();
}

// origin = v(0, 0); steps from the first and last column and row. The deviation adds to the
// columns' and rows' own deviations the rounding of origin (u |origin|) and of the sum
// v = fl(column + row) (u (|column| + |row|)), each at most u (col_max + row_max) (1 + u).
void PixelGrid::build_model() {
    const std::size_t w = col_.size(), h = row_.size();
    PixelModel& m = model_;
    m.origin = col_[0] + row_[0];
    m.step_i = w > 1 ? (col_[w - 1] - col_[0]) / static_cast<double>(w - 1) : Vec3{};
    m.step_j = h > 1 ? (row_[h - 1] - row_[0]) / static_cast<double>(h - 1) : Vec3{};
    Vec3 sum_dev = affine_deviation(col_, m.step_i) + affine_deviation(row_, m.step_j);
    m.deviation = (sum_dev + 3.0 * kU * (col_max_ + row_max_)) * (1.0 + 8.0 * kU);
    m.extent = (abs(m.origin) + static_cast<double>(w - 1) * abs(m.step_i) +
                static_cast<double>(h - 1) * abs(m.step_j)) *
               (1.0 + 8.0 * kU);
}

// Inverse of x = ((2 (i + 0.5) / w - 1) aspect) scale: approximate, for bounding boxes only.
double PixelGrid::column_at(double x) const {
    return (x / (cam_->aspect() * cam_->scale()) + 1.0) * 0.5 * width() - 0.5;
}
double PixelGrid::row_at(double y) const {
    return (1.0 - y / cam_->scale()) * 0.5 * height() - 0.5;
}

// The projection of a point with depth z > 1e-6 |p - e| has relative error below ~1e-9 (the
// depth's absolute error is ~1e-16 |p - e|); widening by 1e-6 (1 + |v|) pixels covers it.
PixelRect projected_rect(const Camera& cam, const Vec3* pts, int n, bool& exact) {
    const PixelRect screen{0, 0, cam.width() - 1, cam.height() - 1};
    exact = false;
    if (cam.perspective()) {
        int front = 0, behind = 0;
        for (int k = 0; k < n; ++k) {
            double z = cam.depth(pts[k]), margin = 1e-6 * max_abs(pts[k] - cam.eye());
            front += z > margin, behind += z < -margin;
        }
        if (behind == n) return {};
        if (front < n) return screen;
    }
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int k = 0; k < n; ++k) {
        Vec2 q = cam.project(pts[k]);
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
        y1 = std::max(y1, q.y);
    }
    // Also catches NaN (std::min/max may drop one; a NaN projection fails every comparison).
    if (!(x1 - x0 < 1e8 && y1 - y0 < 1e8 && std::fabs(x0) < 1e8 && std::fabs(y0) < 1e8 &&
          std::fabs(x1) < 1e8 && std::fabs(y1) < 1e8))
        return screen;
    // Pixel i's centre is at i + 0.5: centres in [x0, x1] are i in [x0 - 0.5, x1 - 0.5].
    auto lo = [](double v) { return static_cast<int>(centre_lo(v)); };
    auto hi = [](double v) { return static_cast<int>(centre_hi(v)); };
    exact = true;
    return PixelRect{lo(x0), lo(y0), hi(x1), hi(y1)}.intersect(screen);
}

} // namespace vo
