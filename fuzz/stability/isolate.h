#pragma once
// Internal: run a computation in a child process so that a crash (a failed VO_CHECK aborts, a
// segmentation fault) becomes an error message instead of ending the sweep. POSIX fork; the
// child inherits the parent's memory (copy on write), so the computation may read any data the
// parent prepared.
#include <functional>
#include <string>

namespace vo::stability {

struct IsolatedRun {
    bool ok = false;     // the child returned normally
    std::string payload; // what it returned (when ok)
    std::string error;   // otherwise: the exception's message, "crash (signal N): ...", "timeout"
};

// Runs fn() in a child (or in this process when isolate is false, catching exceptions only).
// The child is killed after timeout_s seconds.
IsolatedRun run_isolated(const std::function<std::string()>& fn, bool isolate, int timeout_s = 120);

} // namespace vo::stability
