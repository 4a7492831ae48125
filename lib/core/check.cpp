#include "core/check.h"

#include <cstdio>
#include <cstdlib>

namespace vo::detail {

void check_failed(const char* cond, const char* file, int line, const char* msg) {
    std::fprintf(stderr, "visorder: internal invariant failed: %s (%s:%d)%s%s\n", cond, file, line,
                 msg[0] ? ": " : "", msg);
    std::fflush(stderr);
    std::abort();
}

} // namespace vo::detail
