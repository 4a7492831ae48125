#pragma once
// The pixel rays of a view, decomposed for scanning: the ray of pixel (i, j) varies as
// column(i) + row(j) (Camera::pixel_ray evaluates exactly that sum), so per-triangle edge
// functions can be evaluated as one per-column and one per-row dot product. Also the maps
// between image-plane coordinates and pixel indices used for conservative bounding boxes.
#include "core/vec.h"
#include "view/view.h"

#include <cmath>
#include <vector>

namespace vo {

// An inclusive rectangle of pixels; empty when x0 > x1 or y0 > y1.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool empty() const { return x0 > x1 || y0 > y1; }
    long long area() const {
        return empty() ? 0 : static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1);
    }
    PixelRect intersect(const PixelRect& o) const {
        return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
    }
    void extend(const PixelRect& o) {
        if (o.empty()) return;
        if (empty())
            *this = o;
        else
            x0 = std::min(x0, o.x0), y0 = std::min(y0, o.y0), x1 = std::max(x1, o.x1),
            y1 = std::max(y1, o.y1);
    }
};

// A conservative rectangle of the pixel centres the projection of the convex hull of `pts`
// may cover: the projected points, widened far beyond the projection's rounding, when all lie
// safely in front of the eye (always, orthographic); then `exact` is true. Near the eye plane
// it is the whole screen with `exact` false (clip in the image plane instead); empty when
// all lie safely behind the eye. Approximate, conservative.
PixelRect projected_rect(const Camera& cam, const Vec3* pts, int n, bool& exact);

// projected_rect's bounds for a projected coordinate range [v0, v1] (pixel k's centre at
// k + 0.5): the pixels centre_lo(v0) to centre_hi(v1), widened by 1e-6 (1 + |v|) pixels (far
// beyond the projection's rounding). Integral values; monotone in v.
inline double centre_lo(double v) {
    return std::ceil(v - 0.5 - 1e-6 * (1 + std::fabs(v)));
}
inline double centre_hi(double v) {
    return std::floor(v - 0.5 + 1e-6 * (1 + std::fabs(v)));
}

// The varying part of the pixel rays as an affine function of the pixel indices, with a bound on
// how far the rays of doubles lie from it: for every pixel (i, j) of the image, componentwise and
// in exact arithmetic,
//   |v(i, j) - (origin + i step_i + j step_j)| <= deviation,   v(i, j) = fl(column(i) + row(j)),
// and |origin| + i |step_i| + j |step_j| <= extent. The A-buffer's edge functions are affine
// functions of (i, j) on this model, their error bounds derived from these two vectors
// (raster/face_scan.h).
struct PixelModel {
    Vec3 origin, step_i, step_j;
    Vec3 deviation, extent;
};

class PixelGrid {
  public:
    explicit PixelGrid(const Camera& cam);

    const Camera& camera() const { return *cam_; }
    int width() const { return cam_->width(); }
    int height() const { return cam_->height(); }
    PixelRect screen() const { return {0, 0, width() - 1, height() - 1}; }
    bool perspective() const { return cam_->perspective(); }

    // column(i) + row(j), componentwise in that order, is the varying part of the pixel ray:
    // its direction (perspective) or its origin (orthographic). Bit-identical to pixel_ray.
    const Vec3& column(int i) const { return col_[static_cast<std::size_t>(i)]; }
    const Vec3& row(int j) const { return row_[static_cast<std::size_t>(j)]; }
    Ray ray(int i, int j) const { return cam_->pixel_ray(i, j); }
    // The fixed part: the eye (perspective origin) or f (orthographic direction).
    const Vec3& fixed() const { return cam_->perspective() ? cam_->eye() : cam_->forward(); }

    // Componentwise maxima of |column(i)| and |row(j)| over the whole image (error bounds).
    const Vec3& column_max() const { return col_max_; }
    const Vec3& row_max() const { return row_max_; }

    // Image-plane coordinates: the pixel ray's varying part is base + X r + Y u with
    // X = column_factor(i), Y = row_factor(j). Approximate inverse maps to pixel indices.
    double x_of(int i) const { return cam_->column_factor(i); }
    double y_of(int j) const { return cam_->row_factor(j); }
    double column_at(double x) const; // continuous column index (centres at integers)
    double row_at(double y) const;

    const PixelModel& model() const { return model_; }

  private:
    void build_model();
    const Camera* cam_;
    std::vector<Vec3> col_, row_;
    Vec3 col_max_, row_max_;
    PixelModel model_;
};

} // namespace vo
