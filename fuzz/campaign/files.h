#pragma once
// File helpers of the campaign's outputs: whole files written to a temporary name and renamed
// (never half written under their own name), whole files read with a size limit, and an
// append-only log whose every line reaches the operating system in one write() call, so that a
// campaign killed at any moment loses no line it finished.
#include <cstddef>
#include <string>

namespace vo::campaign {

// core/file_io.h's write_file_atomically (ResourceError "cannot write PATH: why").
void write_text_atomic(const std::string& path, const std::string& text);
// InputError(path, "", why) when it cannot be read or exceeds max_bytes.
std::string read_text(const std::string& path, std::size_t max_bytes = std::size_t(1) << 30);
bool file_exists(const std::string& path);
// Creates the folder and its parents; ResourceError when it cannot.
void make_dirs(const std::string& path);

class AppendLog {
  public:
    // Opens (creating) `path` for appending; ResourceError when it cannot.
    explicit AppendLog(const std::string& path);
    ~AppendLog();
    AppendLog(const AppendLog&) = delete;
    AppendLog& operator=(const AppendLog&) = delete;
    // Appends `line` and a newline in one write (thread-safe: O_APPEND, one call per line).
    void append(const std::string& line);
    // The descriptor, for a crash handler's one async-signal-safe write().
    int fd() const { return fd_; }

  private:
    std::string path_;
    int fd_ = -1;
};

} // namespace vo::campaign
