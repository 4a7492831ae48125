#include "campaign/files.h"

#include "core/error.h"
#include "core/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace vo::campaign {

void write_text_atomic(const std::string& path, const std::string& text) {
    write_file_atomically(path, text);
}

std::string read_text(const std::string& path, std::size_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open");
    std::error_code ec;
    auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
        throw InputError(path, "", "larger than " + std::to_string(max_bytes) + " bytes");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool file_exists(const std::string& path) {
    std::error_code ec;
    return std::filesystem::exists(path, ec);
}

void make_dirs(const std::string& path) {
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec || !std::filesystem::is_directory(path))
        throw ResourceError("cannot create folder " + path + (ec ? ": " + ec.message() : ""));
}

AppendLog::AppendLog(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw ResourceError("cannot open " + path + " for appending: " + std::strerror(errno));
}

AppendLog::~AppendLog() {
    if (fd_ >= 0) ::close(fd_);
}

void AppendLog::append(const std::string& line) {
    std::string buf = line + "\n";
    const char* p = buf.data();
    std::size_t left = buf.size();
    while (left > 0) {
        ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw ResourceError("cannot append to " + path_ + ": " + std::strerror(errno));
        p += n, left -= static_cast<std::size_t>(n);
    }
}

} // namespace vo::campaign
