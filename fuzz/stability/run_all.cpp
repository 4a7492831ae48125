#include "core/timer.h"
#include "stability/stability.h"

namespace vo::stability {

Report run_all(const Options& opt) {
    Stopwatch clock;
    Report r;
    r.options = opt;
    r.geometry = geometry_sweep(opt);
    r.views = view_sweep(opt);
    r.integration = integration_sweep(opt);
    r.seconds = clock.seconds();
    return r;
}

} // namespace vo::stability
