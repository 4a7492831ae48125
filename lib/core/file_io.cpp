#include "core/file_io.h"

#include "core/error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vo {

namespace {

void write_stream(const std::string& target, std::string_view bytes, const std::string& path) {
    std::ofstream out(target, std::ios::binary | std::ios::trunc);
    if (!out) throw ResourceError("cannot write " + path + ": " + std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw ResourceError("cannot write " + path + " (disk full?)");
}

} // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
        return write_stream(path, bytes, path);
    static std::atomic<unsigned> counter{0};
    std::string tmp =
        path + ".tmp-visorder-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    try {
        write_stream(tmp, bytes, path);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw ResourceError("cannot write " + path + ": " + ec.message());
    }
}

} // namespace vo
