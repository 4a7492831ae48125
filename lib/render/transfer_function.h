#pragma once
// Transfer functions of SPEC §4: the scalar s maps to a colour c(s) (RGB, each in [0, 1]) and an
// extinction tau(s) >= 0 (per unit world length), piecewise linear between control points
// sorted by s and clamped (constant) outside [smin, smax]. Two control points at the same s make
// a jump; evaluation at a jump takes the value on its right (the function is right-continuous),
// while the segment integrator uses the one-sided values in the direction of travel.
//
// JSON form: {"points": [[s, r, g, b, tau], ...], "name": "optional"}.
#include "core/json.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vo {

struct Rgb {
    double r = 0, g = 0, b = 0;
};

struct ControlPoint {
    double s = 0, r = 0, g = 0, b = 0, tau = 0;
};

// Colour and extinction at one scalar (on one side of a jump).
struct TfSample {
    Rgb c;
    double tau = 0;
};

class TransferFunction {
  public:
    // Validates the points (throws InputError(source, "point N", what) on: an empty list,
    // a non-finite number, s decreasing, more than two points at one s, a colour component
    // outside [0, 1], a negative tau) and builds the per-interval slopes.
    explicit TransferFunction(std::vector<ControlPoint> points,
                              const std::string& source = "transfer function");

    // Parses {"points": [[s, r, g, b, tau], ...]}; errors are InputErrors naming `source`.
    static TransferFunction parse(std::string_view json_text, const std::string& source);
    static TransferFunction from_json(const Json& j, const std::string& source);
    // Reads and parses a file (InputError if it cannot be read).
    static TransferFunction load(const std::string& path);
    std::string to_json() const;

    const std::vector<ControlPoint>& points() const { return points_; }
    const std::string& name() const { return name_; }
    void set_name(std::string n) { name_ = std::move(n); }
    int size() const { return static_cast<int>(points_.size()); }
    double smin() const { return s_.front(); }
    double smax() const { return s_.back(); }
    double max_tau() const { return max_tau_; }

    // c(s) and tau(s), right-continuous at jumps, clamped outside. Approximate: linear
    // interpolation in double (a few ulps), never negative, colour within [0, 1] up to an ulp.
    TfSample sample(double s) const { return sample_in(count_at_or_below(s), s); }
    double tau(double s) const { return sample(s).tau; }
    Rgb color(double s) const { return sample(s).c; }

    // The distinct control-point scalars strictly between sa and sb, ordered from sa to sb
    // (descending when sa > sb). Exact (comparisons only).
    std::vector<double> breakpoints_between(double sa, double sb) const;

    // Checks the invariants (VO_CHECK): sorted, finite, in range, at most two points per s.
    void validate() const;

    // --- Interval access for the segment integrator -------------------------------------
    // Interval p (0 <= p <= size()) is the open range between points p-1 and p; interval 0
    // is (-inf, s_0) and interval size() is (s_last, inf), where the function is constant.
    // Number of points with s_p <= s (the interval holding s from the right) ...
    int count_at_or_below(double s) const;
    // ... and with s_p < s (the interval holding s from the left).
    int count_below(double s) const;
    // The interval holding s on the side a ray travels into: count_at_or_below(s) when the
    // scalar increases along the ray (up), count_below(s) otherwise. Branch-free for small
    // transfer functions.
    int interval_toward(double s, bool up) const;
    // The ends of interval p: s_{p-1} and s_p, -inf and +inf for the clamped outer intervals.
    double interval_lo(int p) const { return s_ext_[static_cast<size_t>(p)]; }
    double interval_hi(int p) const { return s_ext_[static_cast<size_t>(p) + 1]; }
    double point_s(int i) const { return s_[static_cast<size_t>(i)]; }
    // The function of interval p evaluated at s (s clamped to the interval's closure).
    TfSample sample_in(int p, double s) const;

  private:
    std::vector<ControlPoint> points_;
    std::vector<double> s_;         // points_[i].s, contiguous for the searches
    std::vector<double> s_ext_;     // -inf, s_0 .. s_{n-1}, +inf
    std::vector<double> inv_width_; // 1 / (s_p - s_{p-1}), 0 for a jump and for p = 0, n
    double max_tau_ = 0;
    std::string name_;
};

// Built-in presets (each validates). Scalars map linearly onto [smin, smax]; tau_max is the
// largest extinction (per unit world length; pick it from the mesh size, e.g. 4 / diagonal).
// smin == smax gives a constant function (a field without variation). Requires smin <= smax.
//
// default_tf: cool-to-warm colour ramp (blue, grey, red) with tau rising from tau_max / 10 to
// tau_max.
TransferFunction default_tf(double smin, double smax, double tau_max = 1.0);
// grey_ramp_tf: grey level and tau both rising linearly from 0 to 1 and 0 to tau_max.
TransferFunction grey_ramp_tf(double smin, double smax, double tau_max = 1.0);
// helix_two_tone_tf: for the helix family, whose scalar puts the inner tube in [0, 0.4] and the
// outer in [0.6, 1]: green (tau_inner) below 0.5, pink (tau_outer) from 0.5 up, a jump at 0.5.
TransferFunction helix_two_tone_tf(double tau_inner = 4.0, double tau_outer = 1.0);
// By name: "default", "grey", "helix" (helix ignores the range). Throws UsageError otherwise.
TransferFunction preset_tf(std::string_view name, double smin, double smax, double tau_max = 1.0);

// ---- inline: the integrator calls these once or twice per fragment -------------------------

inline int TransferFunction::interval_toward(double s, bool up) const {
    if (s_.size() > 16) return up ? count_at_or_below(s) : count_below(s);
    int at_or_below = 0, below = 0;
    for (double v : s_) {
        at_or_below += v <= s;
        below += v < s;
    }
    return up ? at_or_below : below;
}

inline TfSample TransferFunction::sample_in(int p, double s) const {
    const size_t i = static_cast<size_t>(p);
    const double inv = inv_width_[i]; // 0 for the outer intervals and for jumps
    if (inv == 0) {
        const ControlPoint& c = points_[p == 0 ? 0 : i - 1];
        return TfSample{{c.r, c.g, c.b}, c.tau};
    }
    const ControlPoint& a = points_[i - 1];
    const ControlPoint& b = points_[i];
    // Each weight from its own distance, so both keep full relative accuracy (1 - w would lose
    // it next to a point); both are >= 0, so the result is never negative.
    const double x = s < a.s ? a.s : (s > b.s ? b.s : s);
    const double wb = (x - a.s) * inv, wa = (b.s - x) * inv;
    return TfSample{{wa * a.r + wb * b.r, wa * a.g + wb * b.g, wa * a.b + wb * b.b},
                    wa * a.tau + wb * b.tau};
}

} // namespace vo
