#include "render/image.h"

#include "core/check.h"
#include "core/error.h"
#include "core/file_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace vo {

void Image::validate() const {
    VO_CHECK(width >= 0 && height >= 0);
    VO_CHECK(rgba.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    for (std::size_t k = 0; k < rgba.size(); ++k) {
        VO_CHECK(std::isfinite(rgba[k]));
        if (k % 4 == 3) VO_CHECK(rgba[k] >= 0.0f && rgba[k] <= 1.0f + 1e-6f);
    }
}

namespace {

std::string npy_header(int w, int h) {
    std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(h) +
                       ", " + std::to_string(w) + ", 4), }";
    std::size_t total = 10 + dict.size() + 1;
    std::size_t pad = (64 - total % 64) % 64;
    dict.append(pad, ' ');
    dict += '\n';
    std::string hdr = "\x93NUMPY";
    hdr += '\x01';
    hdr += '\x00';
    auto len = static_cast<uint16_t>(dict.size());
    hdr += static_cast<char>(len & 0xFF);
    hdr += static_cast<char>(len >> 8);
    return hdr + dict;
}

void put_le_floats(std::string& out, const float* v, std::size_t n) {
    std::size_t at = out.size();
    out.resize(at + 4 * n);
    for (std::size_t k = 0; k < n; ++k) {
        uint32_t u;
        std::memcpy(&u, &v[k], 4);
        for (int b = 0; b < 4; ++b)
            out[at + 4 * k + static_cast<std::size_t>(b)] =
                static_cast<char>((u >> (8 * b)) & 0xFF);
    }
}

} // namespace

void write_npy(const Image& img, const std::string& path) {
    std::string bytes = npy_header(img.width, img.height);
    put_le_floats(bytes, img.rgba.data(), img.rgba.size());
    write_file_atomically(path, bytes);
}

Image read_npy(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the file");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0)
        throw InputError(path, "byte 0", "not a .npy file");
    if (bytes[6] != 1) throw InputError(path, "byte 6", "only .npy version 1.0 is supported");
    std::size_t hlen = static_cast<unsigned char>(bytes[8]) |
                       (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    if (10 + hlen > bytes.size()) throw InputError(path, "byte 8", "truncated header");
    std::string dict = bytes.substr(10, hlen);
    if (dict.find("'<f4'") == std::string::npos ||
        dict.find("'fortran_order': False") == std::string::npos)
        throw InputError(path, "header", "expected little-endian float32 in C order");
    long h = 0, w = 0, c = 0;
    std::size_t sp = dict.find("'shape': (");
    if (sp == std::string::npos ||
        std::sscanf(dict.c_str() + sp + 10, "%ld, %ld, %ld", &h, &w, &c) != 3 || c != 4 || h < 1 ||
        w < 1 || h > 65536 || w > 65536)
        throw InputError(path, "header", "expected a shape (height, width, 4)");
    std::size_t n = static_cast<std::size_t>(h) * static_cast<std::size_t>(w) * 4;
    if (bytes.size() != 10 + hlen + 4 * n)
        throw InputError(path, "", "file size does not match its shape");
    Image img(static_cast<int>(w), static_cast<int>(h));
    for (std::size_t k = 0; k < n; ++k) {
        uint32_t u = 0;
        for (int b = 0; b < 4; ++b)
            u |= static_cast<uint32_t>(static_cast<unsigned char>(
                     bytes[10 + hlen + 4 * k + static_cast<std::size_t>(b)]))
                 << (8 * b);
        std::memcpy(&img.rgba[k], &u, 4);
    }
    return img;
}

void write_pfm(const Image& img, const std::string& path) {
    std::string bytes =
        "PF\n" + std::to_string(img.width) + " " + std::to_string(img.height) + "\n-1.0\n";
    std::vector<float> row(static_cast<std::size_t>(img.width) * 3);
    for (int j = img.height - 1; j >= 0; --j) {
        for (int i = 0; i < img.width; ++i)
            for (int ch = 0; ch < 3; ++ch)
                row[static_cast<std::size_t>(3 * i + ch)] = img.at(i, j)[ch];
        put_le_floats(bytes, row.data(), row.size());
    }
    write_file_atomically(path, bytes);
}

std::vector<uint8_t> to_rgb8(const Image& img, const float background[3]) {
    std::vector<uint8_t> out(static_cast<std::size_t>(img.width) *
                             static_cast<std::size_t>(img.height) * 3);
    for (std::size_t p = 0; p < out.size() / 3; ++p) {
        const float* c = img.rgba.data() + 4 * p;
        for (int ch = 0; ch < 3; ++ch) {
            float v = c[ch] + (1.0f - c[3]) * background[ch];
            out[3 * p + static_cast<std::size_t>(ch)] =
                static_cast<uint8_t>(std::lround(255.0f * std::fmin(1.0f, std::fmax(0.0f, v))));
        }
    }
    return out;
}

std::vector<uint8_t> difference_rgb8(const Image& a, const Image& b, const Image& frame) {
    std::vector<uint8_t> out(static_cast<std::size_t>(a.width) *
                             static_cast<std::size_t>(a.height) * 3);
    const float black[3] = {0, 0, 0};
    std::vector<uint8_t> dim = to_rgb8(frame, black);
    for (std::size_t p = 0; p < out.size() / 3; ++p) {
        double d = 0;
        for (std::size_t ch = 0; ch < 4; ++ch)
            d = std::fmax(d, std::fabs(static_cast<double>(a.rgba[4 * p + ch]) -
                                       static_cast<double>(b.rgba[4 * p + ch])));
        for (std::size_t ch = 0; ch < 3; ++ch)
            out[3 * p + ch] =
                d > 1e-5 ? 255 : (d > 0 ? 128 : static_cast<uint8_t>(dim[3 * p + ch] / 4));
    }
    return out;
}

ImageError compare_images(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw InputError("image", "",
                         "sizes differ: " + std::to_string(a.width) + "x" +
                             std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                             std::to_string(b.height));
    ImageError e;
    double sum = 0;
    for (int j = 0; j < a.height; ++j)
        for (int i = 0; i < a.width; ++i) {
            const float *pa = a.at(i, j), *pb = b.at(i, j);
            double m = 0;
            bool same = true;
            for (int ch = 0; ch < 4; ++ch) {
                double d = std::fabs(static_cast<double>(pa[ch]) - static_cast<double>(pb[ch]));
                same = same && pa[ch] == pb[ch];
                m = std::fmax(m, d);
                sum += d * d;
            }
            e.max_abs = std::fmax(e.max_abs, m);
            e.differing += !same;
            if (m > 1e-5) {
                if (e.over_1e5 == 0) e.first_i = i, e.first_j = j;
                ++e.over_1e5;
            }
        }
    std::size_t n = a.rgba.size();
    e.rmse = n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
    return e;
}

} // namespace vo
