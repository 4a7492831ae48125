#pragma once
// Invariant checks. VO_CHECK is always on (release builds included): a failed invariant is a bug
// in visorder, never bad input, and aborts with the condition and location. Bad input is
// reported with the exceptions of core/error.h at I/O and API edges instead.
namespace vo::detail {
[[noreturn]] void check_failed(const char* cond, const char* file, int line, const char* msg);
}

#define VO_CHECK(cond)                                                                             \
    ((cond) ? static_cast<void>(0) : ::vo::detail::check_failed(#cond, __FILE__, __LINE__, ""))
#define VO_CHECK_MSG(cond, msg)                                                                    \
    ((cond) ? static_cast<void>(0) : ::vo::detail::check_failed(#cond, __FILE__, __LINE__, (msg)))
#ifndef NDEBUG
#define VO_DCHECK(cond) VO_CHECK(cond)
#else
#define VO_DCHECK(cond) static_cast<void>(0)
#endif
