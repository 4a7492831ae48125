#include "progress.h"

#include <ostream>

namespace vo::cli {

void Progress::update(const std::string& line) {
    if (!enabled_) return;
    std::string padded = line;
    if (padded.size() < width_) padded.resize(width_, ' '); // erase a longer previous line
    width_ = line.size();
    io_.err << '\r' << padded << std::flush;
    open_ = true;
}

void Progress::finish() {
    if (!open_) return;
    io_.err << '\n' << std::flush;
    open_ = false;
}

} // namespace vo::cli
