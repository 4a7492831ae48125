// The integration sweep (stability.h): integrate_segment and the naive textbook formulas
// (naive_integrator.h) against the 50-digit reference (reference_integral.h).
#include "core/timer.h"
#include "render/integrator.h"
#include "stability/naive_integrator.h"
#include "stability/reference_integral.h"
#include "stability/stability.h"
#include "stability/sweep_util.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace vo::stability {

namespace {

struct SegmentSpec {
    std::string group, name, param;
    const TransferFunction* tf;
    double s0, s1, length;
};

TransferFunction tf_of(std::vector<ControlPoint> pts, const char* name) {
    TransferFunction tf(std::move(pts), name);
    tf.set_name(name);
    return tf;
}

// Linear extinction 1 .. 3; steep 1e-3 .. 1e3; a jump at 0.5 in colour and extinction; zero
// extinction below 0.5.
struct Tfs {
    TransferFunction linear = tf_of({{0, 0.2, 0.5, 0.9, 1}, {1, 0.9, 0.4, 0.1, 3}}, "linear");
    TransferFunction steep = tf_of({{0, 0.2, 0.5, 0.9, 1e-3}, {1, 0.9, 0.4, 0.1, 1e3}}, "steep");
    TransferFunction jump = tf_of({{0, 0.1, 0.8, 0.3, 0.5},
                                   {0.5, 0.2, 0.7, 0.3, 0.5},
                                   {0.5, 0.9, 0.1, 0.6, 8},
                                   {1, 1, 0.2, 0.1, 2}},
                                  "jump");
    TransferFunction zero = tf_of(
        {{0, 0.5, 0.5, 0.5, 0}, {0.5, 0.5, 0.5, 0.5, 0}, {1, 0.9, 0.3, 0.2, 4}}, "zero below 0.5");
};

std::string exact_text(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// Optical depth per segment 10^k: constant (s0 == s1), rising and falling linear extinction,
// and a steep extinction (1e-3 .. 1e3 over the segment).
void depth_cases(const Tfs& t, bool quick, std::vector<SegmentSpec>& out) {
    for (int k = -12; k <= 4; k += quick ? 2 : 1) {
        const double D = std::strtod(("1e" + std::to_string(k)).c_str(), nullptr);
        const std::string p = "D " + real_text(D);
        out.push_back({"depth", "constant", p, &t.linear, 0.5, 0.5, D / 2});
        out.push_back({"depth", "rising", p, &t.linear, 0.25, 0.75, D / 2});
        out.push_back({"depth", "falling", p, &t.linear, 0.75, 0.25, D / 2});
        out.push_back({"depth", "steep rising", p, &t.steep, 0, 1, D / 500.0005});
        out.push_back({"depth", "steep falling", p, &t.steep, 1, 0, D / 500.0005});
    }
}

// Entry and exit scalars equal, or one ulp apart either way, at several depths.
void last_digit_cases(const Tfs& t, bool quick, std::vector<SegmentSpec>& out) {
    for (double x : {0.3, 0.75}) {
        for (double D : quick ? std::vector<double>{1e-9, 1, 1e3}
                              : std::vector<double>{1e-12, 1e-9, 1e-3, 1, 30, 1e3}) {
            const double up = std::nextafter(x, 2.0), down = std::nextafter(x, -1.0);
            const double len = D / t.linear.tau(x);
            const std::string p = "s " + real_text(x) + ", D " + real_text(D);
            out.push_back({"last-digit", "equal", p, &t.linear, x, x, len});
            out.push_back({"last-digit", "one ulp up", p, &t.linear, x, up, len});
            out.push_back({"last-digit", "one ulp down", p, &t.linear, x, down, len});
            out.push_back({"last-digit", "one ulp steep", p, &t.steep, x, up, D / t.steep.tau(x)});
        }
    }
}

// Segments across, from, to and at the jump of `jump`, and through the zero-extinction range.
void jump_cases(const Tfs& t, bool quick, std::vector<SegmentSpec>& out) {
    const double below = std::nextafter(0.5, 0.0), above = std::nextafter(0.5, 1.0);
    const std::pair<double, double> ends[] = {{0.2, 0.8},   {0.8, 0.2},    {0.5, 0.8}, {0.5, 0.2},
                                              {0.2, 0.5},   {0.8, 0.5},    {0.5, 0.5}, {below, 0.5},
                                              {0.5, below}, {above, below}};
    for (double L : quick ? std::vector<double>{1e-6, 1, 100}
                          : std::vector<double>{1e-9, 1e-6, 1e-2, 1, 10, 100}) {
        for (auto [a, b] : ends)
            out.push_back({"jumps", exact_text(a) + " -> " + exact_text(b), "L " + real_text(L),
                           &t.jump, a, b, L});
        out.push_back({"jumps", "zero tau then rising", "L " + real_text(L), &t.zero, 0.1, 0.9, L});
        out.push_back({"jumps", "zero tau only", "L " + real_text(L), &t.zero, 0.1, 0.4, L});
        out.push_back({"jumps", "into zero tau", "L " + real_text(L), &t.zero, 0.9, 0.5, L});
    }
}

void zero_length_cases(const Tfs& t, std::vector<SegmentSpec>& out) {
    for (double L : {0.0, 5e-324}) {
        const std::string p = "L " + real_text(L);
        out.push_back({"zero-length", "constant", p, &t.linear, 0.5, 0.5, L});
        out.push_back({"zero-length", "rising", p, &t.linear, 0.2, 0.8, L});
        out.push_back({"zero-length", "steep falling", p, &t.steep, 1, 0, L});
        out.push_back({"zero-length", "across the jump", p, &t.jump, 0.2, 0.8, L});
    }
}

bool finite(const SegmentRGBA& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

// The largest relative error over r, g, b, a (against max(|reference|, 1e-300)); a NaN
// counts as an infinite error.
double max_rel_error(const SegmentRGBA& got, const ref::RefRGBA& want) {
    double e = 0;
    for (auto [g, w] :
         {std::pair{got.r, &want.r}, {got.g, &want.g}, {got.b, &want.b}, {got.a, &want.a}}) {
        if (!std::isfinite(g)) return INFINITY;
        e = std::max(e, ref::rel_error(g, *w));
    }
    return e;
}

double ns_per_call(const std::function<SegmentRGBA()>& f, int reps) {
    Stopwatch clock;
    volatile double sink = 0;
    for (int i = 0; i < reps; ++i) sink = sink + f().a;
    return clock.seconds() / reps * 1e9;
}

IntegrationCase run_case(const SegmentSpec& s, int reps) {
    IntegrationCase c{s.group, s.name, s.param};
    const ref::RefRGBA want = ref::reference_segment(*s.tf, s.s0, s.s1, s.length);
    ref::Real depth = 0;
    if (s.length > 0)
        for (const ref::RefPiece& p : ref::reference_pieces(*s.tf, s.s0, s.s1, s.length))
            depth += p.l * (p.tau_f + p.tau_b) / 2;
    c.optical_depth = ref::to_double(depth);
    auto ours = [&] { return integrate_segment(*s.tf, s.s0, s.s1, s.length); };
    auto naive = [&] { return naive_segment(*s.tf, s.s0, s.s1, s.length); };
    const SegmentRGBA a = ours(), b = naive();
    c.ours_finite = finite(a), c.naive_finite = finite(b);
    c.ours_rel_error = max_rel_error(a, want), c.naive_rel_error = max_rel_error(b, want);
    c.ours_ns = ns_per_call(ours, reps), c.naive_ns = ns_per_call(naive, reps);
    return c;
}

} // namespace

std::vector<IntegrationCase> integration_sweep(const Options& opt) {
    const Tfs tfs;
    std::vector<SegmentSpec> specs;
    depth_cases(tfs, opt.quick, specs);
    last_digit_cases(tfs, opt.quick, specs);
    jump_cases(tfs, opt.quick, specs);
    zero_length_cases(tfs, specs);
    std::vector<IntegrationCase> out;
    for (const SegmentSpec& s : specs) out.push_back(run_case(s, opt.quick ? 20 : 200));
    return out;
}

} // namespace vo::stability
