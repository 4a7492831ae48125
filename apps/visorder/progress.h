#pragma once
// A one-line progress display on standard error, rewritten in place with '\r'. Enabled only when
// standard error is a terminal or when asked for (--progress); finish() ends the line.
#include "cli.h"

#include <string>

namespace vo::cli {

class Progress {
  public:
    Progress(Io& io, bool enabled) : io_(io), enabled_(enabled) {}
    ~Progress() { finish(); }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void update(const std::string& line);
    void finish();

  private:
    Io& io_;
    bool enabled_;
    bool open_ = false;
    std::size_t width_ = 0;
};

} // namespace vo::cli
