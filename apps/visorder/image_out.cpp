#include "image_out.h"

#include "core/error.h"
#include "core/file_io.h"

#include <cstdio>
#include <string_view>

#ifdef VISORDER_WITH_PNG
#include <png.h>
#endif

namespace vo::cli {

namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

} // namespace

void check_image_path(const std::string& path, const std::string& command) {
    if (ends_with(path, ".npy") || ends_with(path, ".pfm")) return;
    if (ends_with(path, ".png")) {
#ifdef VISORDER_WITH_PNG
        return;
#else
        throw UsageError(command + ": " + path + ": this build has no libpng; write .npy or .pfm");
#endif
    }
    throw UsageError(command + ": " + path + ": unknown image format (use .png, .npy or .pfm)");
}

#ifdef VISORDER_WITH_PNG
namespace {
void append_bytes(png_structp png, png_bytep data, png_size_t n) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    out->append(reinterpret_cast<const char*>(data), n);
}
void no_flush(png_structp) {}

// Encodes into memory. libpng reports errors by longjmp: nothing here is modified between
// setjmp and a longjmp.
bool png_encode(std::string& out, const std::vector<uint8_t>& rgb, int width, int height) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png)) != 0) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, &out, append_bytes, no_flush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int j = 0; j < height; ++j)
        png_write_row(png, rgb.data() +
                               static_cast<std::size_t>(j) * static_cast<std::size_t>(width) * 3);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}
} // namespace
#endif

void write_png_rgb8(const std::vector<uint8_t>& rgb, int width, int height,
                    const std::string& path) {
#ifdef VISORDER_WITH_PNG
    std::string bytes;
    if (!png_encode(bytes, rgb, width, height))
        throw ResourceError("cannot encode the PNG image " + path);
    write_file_atomically(path, bytes);
#else
    (void)rgb, (void)width, (void)height;
    throw UsageError(path + ": this build has no libpng; write .npy or .pfm");
#endif
}

void write_image(const Image& img, const std::string& path, const float background[3]) {
    if (ends_with(path, ".npy")) return write_npy(img, path);
    if (ends_with(path, ".pfm")) return write_pfm(img, path);
    if (ends_with(path, ".png"))
        return write_png_rgb8(to_rgb8(img, background), img.width, img.height, path);
    throw UsageError(path + ": unknown image format (use .png, .npy or .pfm)");
}

} // namespace vo::cli
