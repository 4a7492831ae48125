#pragma once
// Images of the renderer and the oracle: premultiplied RGBA in float, row 0 at the top (SPEC §3),
// their files (.npy float32 (height, width, 4) little-endian; PFM), an 8-bit conversion over a
// background for PNG writers, and the image error measures verify and bench report.
#include <cstdint>
#include <string>
#include <vector>

namespace vo {

struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba; // width * height * 4, premultiplied

    Image() = default;
    Image(int w, int h)
        : width(w), height(h),
          rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0.0f) {}
    float* at(int i, int j) {
        return rgba.data() + 4 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(i));
    }
    const float* at(int i, int j) const {
        return rgba.data() + 4 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(i));
    }
    void validate() const; // sizes, finite values, 0 <= alpha <= 1 (up to rounding)
};

// Writes NumPy's .npy format v1.0 ('<f4', shape (height, width, 4)) to a temporary file and
// renames it over `path`. ResourceError on failure.
void write_npy(const Image& img, const std::string& path);
// Reads an image written by write_npy (or NumPy: '<f4', C order, shape (h, w, 4)).
// InputError for anything else.
Image read_npy(const std::string& path);
// Portable float map, colour ('PF'), composited over black, bottom row first as PFM requires.
void write_pfm(const Image& img, const std::string& path);

// 8-bit RGB of the image composited over a background colour (components in [0, 1]).
std::vector<uint8_t> to_rgb8(const Image& img, const float background[3]);
// The paper's Fig. 8c: white where |a - b| > 1e-5 in some channel, grey where the images differ
// by less, and the image `frame` dimmed elsewhere as a frame of reference; RGB 8-bit.
std::vector<uint8_t> difference_rgb8(const Image& a, const Image& b, const Image& frame);

struct ImageError {
    double max_abs = 0;             // max over pixels and channels of |a - b|
    double rmse = 0;                // over pixels and channels
    int64_t over_1e5 = 0;           // pixels with some channel differing by more than 1e-5
    int64_t differing = 0;          // pixels not bit-identical
    int first_i = -1, first_j = -1; // the first pixel over 1e-5
};
// Both images must have the same size (InputError otherwise).
ImageError compare_images(const Image& a, const Image& b);

} // namespace vo
