#include "raster/pixel_grid.h"

namespace vo {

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
}

// Inverse of x = ((2 (i + 0.5) / w - 1) aspect) scale: approximate, for bounding boxes only.
double PixelGrid::column_at(double x) const {
    return (x / (cam_->aspect() * cam_->scale()) + 1.0) * 0.5 * width() - 0.5;
}
double PixelGrid::row_at(double y) const {
    return (1.0 - y / cam_->scale()) * 0.5 * height() - 0.5;
}

}  // namespace vo
