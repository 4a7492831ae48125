#pragma once
// Image files of the commands, chosen by extension: .png (8-bit RGB composited over a
// background, for people; needs libpng), .npy (float32 premultiplied RGBA, SPEC §3, for
// comparisons), .pfm (float RGB over black). Written to a temporary file, then renamed.
#include "render/image.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vo::cli {

// UsageError for an unknown extension (or .png without libpng), ResourceError on failure.
void write_image(const Image& img, const std::string& path, const float background[3]);
// An 8-bit RGB image (row 0 at the top) as PNG.
void write_png_rgb8(const std::vector<uint8_t>& rgb, int width, int height,
                    const std::string& path);
// Whether `path` names an image format write_image knows (checked before long computations).
void check_image_path(const std::string& path, const std::string& command);

} // namespace vo::cli
