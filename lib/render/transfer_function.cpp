#include "render/transfer_function.h"

#include "core/check.h"
#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace vo {

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string point_where(size_t i) {
    return "point " + std::to_string(i);
}

// Input checks of one point and of its order after the previous ones (SPEC §4).
void check_point(const std::vector<ControlPoint>& pts, size_t i, const std::string& source) {
    const ControlPoint& p = pts[i];
    const double v[5] = {p.s, p.r, p.g, p.b, p.tau};
    static const char* const names[5] = {"s", "r", "g", "b", "tau"};
    for (int k = 0; k < 5; ++k) {
        if (!std::isfinite(v[k]))
            throw InputError(source, point_where(i), std::string(names[k]) + " is not finite");
    }
    for (int k = 1; k <= 3; ++k) {
        if (v[k] < 0 || v[k] > 1)
            throw InputError(source, point_where(i),
                             std::string("colour ") + names[k] + " = " + num(v[k]) +
                                 " is outside [0, 1]");
    }
    if (p.tau < 0) throw InputError(source, point_where(i), "negative tau " + num(p.tau));
    if (i == 0) return;
    if (p.s < pts[i - 1].s)
        throw InputError(source, point_where(i),
                         "s = " + num(p.s) + " after s = " + num(pts[i - 1].s) +
                             ": points must be sorted by s");
    if (i >= 2 && p.s == pts[i - 2].s)
        throw InputError(source, point_where(i),
                         "more than two points at s = " + num(p.s) + " (a jump takes exactly two)");
}

ControlPoint point_from_json(const Json& e, size_t i, const std::string& source) {
    if (!e.is_array())
        throw InputError(source, point_where(i),
                         std::string("expected an array [s, r, g, b, tau], found ") +
                             to_string(e.type()));
    const Json::Array& a = e.as_array();
    if (a.size() != 5)
        throw InputError(source, point_where(i),
                         "expected 5 numbers [s, r, g, b, tau], found " + std::to_string(a.size()));
    double v[5];
    for (size_t k = 0; k < 5; ++k) {
        if (!a[k].is_number())
            throw InputError(source, point_where(i),
                             "element " + std::to_string(k) + " is " + to_string(a[k].type()) +
                                 ", expected a number");
        v[k] = a[k].as_number();
    }
    return ControlPoint{v[0], v[1], v[2], v[3], v[4]};
}

} // namespace

TransferFunction::TransferFunction(std::vector<ControlPoint> points, const std::string& source)
    : points_(std::move(points)) {
    if (points_.empty()) throw InputError(source, "points", "empty list of control points");
    for (size_t i = 0; i < points_.size(); ++i) check_point(points_, i, source);
    s_.reserve(points_.size());
    inv_width_.assign(points_.size() + 1, 0.0);
    for (size_t i = 0; i < points_.size(); ++i) {
        s_.push_back(points_[i].s);
        max_tau_ = std::max(max_tau_, points_[i].tau);
        if (i > 0 && points_[i].s > points_[i - 1].s)
            inv_width_[i] = 1.0 / (points_[i].s - points_[i - 1].s);
    }
    s_ext_.push_back(-std::numeric_limits<double>::infinity());
    s_ext_.insert(s_ext_.end(), s_.begin(), s_.end());
    s_ext_.push_back(std::numeric_limits<double>::infinity());
}

TransferFunction TransferFunction::from_json(const Json& j, const std::string& source) {
    if (!j.is_object())
        throw InputError(source, "", "a transfer function must be a JSON object {\"points\": ...}");
    const Json* pts = nullptr;
    std::string name;
    for (const auto& [key, val] : j.as_object()) {
        if (key == "points") {
            pts = &val;
        } else if (key == "name") {
            if (!val.is_string()) throw InputError(source, "key 'name'", "expected a string");
            name = val.as_string();
        } else {
            throw InputError(source, "key '" + key + "'", "unknown key in a transfer function");
        }
    }
    if (pts == nullptr) throw InputError(source, "", "a transfer function needs \"points\"");
    if (!pts->is_array())
        throw InputError(source, "key 'points'",
                         std::string("expected an array, found ") + to_string(pts->type()));
    std::vector<ControlPoint> points;
    points.reserve(pts->as_array().size());
    for (size_t i = 0; i < pts->as_array().size(); ++i)
        points.push_back(point_from_json(pts->as_array()[i], i, source));
    TransferFunction tf(std::move(points), source);
    tf.set_name(std::move(name));
    return tf;
}

TransferFunction TransferFunction::parse(std::string_view json_text, const std::string& source) {
    return from_json(Json::parse(json_text, source), source);
}

TransferFunction TransferFunction::load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the transfer function file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "cannot read the transfer function file");
    return parse(text.str(), path);
}

std::string TransferFunction::to_json() const {
    JsonWriter w(false);
    w.begin_object();
    if (!name_.empty()) w.field("name", name_);
    w.key("points").begin_array();
    for (const ControlPoint& p : points_) {
        w.begin_array().value(p.s).value(p.r).value(p.g).value(p.b).value(p.tau).end_array();
    }
    w.end_array().end_object();
    return w.str();
}

int TransferFunction::count_at_or_below(double s) const {
    return static_cast<int>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
}

int TransferFunction::count_below(double s) const {
    return static_cast<int>(std::lower_bound(s_.begin(), s_.end(), s) - s_.begin());
}

std::vector<double> TransferFunction::breakpoints_between(double sa, double sb) const {
    std::vector<double> out;
    const double lo = std::min(sa, sb), hi = std::max(sa, sb);
    for (int i = count_at_or_below(lo); i < size() && s_[static_cast<size_t>(i)] < hi; ++i) {
        if (out.empty() || out.back() != s_[static_cast<size_t>(i)])
            out.push_back(s_[static_cast<size_t>(i)]);
    }
    if (sa > sb) std::reverse(out.begin(), out.end());
    return out;
}

void TransferFunction::validate() const {
    VO_CHECK(!points_.empty());
    VO_CHECK(s_.size() == points_.size() && inv_width_.size() == points_.size() + 1);
    VO_CHECK(s_ext_.size() == points_.size() + 2 && s_ext_.front() < s_.front() &&
             s_ext_.back() > s_.back());
    VO_CHECK(inv_width_.front() == 0 && inv_width_.back() == 0);
    double mt = 0;
    for (size_t i = 0; i < points_.size(); ++i) {
        const ControlPoint& p = points_[i];
        VO_CHECK(std::isfinite(p.s) && std::isfinite(p.tau) && p.tau >= 0);
        VO_CHECK(p.r >= 0 && p.r <= 1 && p.g >= 0 && p.g <= 1 && p.b >= 0 && p.b <= 1);
        VO_CHECK(s_[i] == p.s);
        if (i > 0) VO_CHECK(p.s >= points_[i - 1].s);
        if (i > 1) VO_CHECK(p.s != points_[i - 2].s);
        if (i > 0) VO_CHECK((inv_width_[i] == 0) == (p.s == points_[i - 1].s));
        mt = std::max(mt, p.tau);
    }
    VO_CHECK(mt == max_tau_);
}

// ---- presets ----------------------------------------------------------------------------

namespace {

TransferFunction ramp(double smin, double smax, const std::vector<ControlPoint>& unit,
                      const char* name) {
    VO_CHECK(std::isfinite(smin) && std::isfinite(smax) && smin <= smax);
    std::vector<ControlPoint> pts;
    if (smin == smax) {
        ControlPoint c = unit[unit.size() / 2];
        c.s = smin;
        pts.push_back(c);
    } else {
        for (ControlPoint c : unit) {
            c.s = c.s == 1.0 ? smax : (1.0 - c.s) * smin + c.s * smax; // no overflow
            pts.push_back(c);
        }
    }
    TransferFunction tf(std::move(pts), name);
    tf.set_name(name);
    return tf;
}

} // namespace

TransferFunction default_tf(double smin, double smax, double tau_max) {
    VO_CHECK(std::isfinite(tau_max) && tau_max >= 0);
    const double t = tau_max;
    return ramp(smin, smax,
                {{0.0, 0.230, 0.299, 0.754, 0.1 * t},
                 {0.5, 0.865, 0.865, 0.865, 0.55 * t},
                 {1.0, 0.706, 0.016, 0.150, t}},
                "default");
}

TransferFunction grey_ramp_tf(double smin, double smax, double tau_max) {
    VO_CHECK(std::isfinite(tau_max) && tau_max >= 0);
    return ramp(smin, smax,
                {{0.0, 0, 0, 0, 0}, {0.5, 0.5, 0.5, 0.5, 0.5 * tau_max}, {1.0, 1, 1, 1, tau_max}},
                "grey");
}

TransferFunction helix_two_tone_tf(double tau_inner, double tau_outer) {
    VO_CHECK(std::isfinite(tau_inner) && tau_inner >= 0);
    VO_CHECK(std::isfinite(tau_outer) && tau_outer >= 0);
    TransferFunction tf({{0.0, 0.20, 0.80, 0.30, tau_inner},
                         {0.5, 0.20, 0.80, 0.30, tau_inner},
                         {0.5, 1.00, 0.45, 0.70, tau_outer},
                         {1.0, 1.00, 0.45, 0.70, tau_outer}},
                        "helix");
    tf.set_name("helix");
    return tf;
}

TransferFunction preset_tf(std::string_view name, double smin, double smax, double tau_max) {
    if (name == "default") return default_tf(smin, smax, tau_max);
    if (name == "grey") return grey_ramp_tf(smin, smax, tau_max);
    if (name == "helix") return helix_two_tone_tf();
    throw UsageError("unknown transfer function preset '" + std::string(name) +
                     "' (expected default, grey or helix)");
}

} // namespace vo
