#include "families/params.h"

#include "core/check.h"
#include "core/error.h"

#include <charconv>
#include <cmath>

namespace vo::families {

std::string format_number(double v) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v); // shortest round trip
    VO_CHECK(ec == std::errc());
    return std::string(buf, end);
}

namespace {

[[noreturn]] void fail(const std::string& family, const ParamSpec& spec, const std::string& what) {
    throw UsageError(family + ": parameter " + spec.name + ": " + what);
}

bool in_range(const ParamSpec& spec, double v) {
    bool lo_ok = spec.min_exclusive ? v > spec.min : v >= spec.min;
    return lo_ok && v <= spec.max;
}

// Parses the whole of `text` as a finite double, or returns false.
bool parse_double(const std::string& text, double& v) {
    const char* b = text.data();
    const char* e = b + text.size();
    if (b != e && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    return ec == std::errc() && ptr == e && b != e && std::isfinite(v);
}

void check_value(const std::string& family, const ParamSpec& spec, double v,
                 const std::string& shown) {
    if (!in_range(spec, v)) fail(family, spec, "'" + shown + "' is not " + spec.range_text());
}

void check_choice(const std::string& family, const ParamSpec& spec, const std::string& v) {
    for (const std::string& c : spec.choices)
        if (c == v) return;
    fail(family, spec, "'" + v + "' is not " + spec.range_text());
}

} // namespace

std::string ParamSpec::range_text() const {
    if (type == ParamType::choice) {
        std::string s = "one of ";
        for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
        return s;
    }
    std::string kind = type == ParamType::integer ? "an integer" : "a number";
    return kind + " in " + (min_exclusive ? "(" : "[") + format_number(min) + ", " +
           format_number(max) + "]";
}

int64_t ParamValues::integer(const std::string& name) const {
    auto it = integers_.find(name);
    VO_CHECK_MSG(it != integers_.end(), name.c_str());
    return it->second;
}

double ParamValues::real(const std::string& name) const {
    auto it = reals_.find(name);
    VO_CHECK_MSG(it != reals_.end(), name.c_str());
    return it->second;
}

const std::string& ParamValues::choice(const std::string& name) const {
    auto it = choices_.find(name);
    VO_CHECK_MSG(it != choices_.end(), name.c_str());
    return it->second;
}

bool ParamValues::has(const std::string& name) const {
    return integers_.count(name) || reals_.count(name) || choices_.count(name);
}

void parse_param(const std::string& family, const ParamSpec& spec, const std::string& text,
                 ParamValues& out) {
    if (spec.type == ParamType::choice) {
        check_choice(family, spec, text);
        out.set_choice(spec.name, text);
        return;
    }
    double v = 0;
    if (!parse_double(text, v))
        fail(family, spec,
             "'" + text + "' is not a finite number (expected " + spec.range_text() + ")");
    if (spec.type == ParamType::integer) {
        if (v != std::floor(v) || std::fabs(v) > 0x1.0p53)
            fail(family, spec, "'" + text + "' is not " + spec.range_text());
        check_value(family, spec, v, text);
        out.set_integer(spec.name, static_cast<int64_t>(v));
        return;
    }
    check_value(family, spec, v, text);
    out.set_real(spec.name, v);
}

ParamValues parse_params(const std::string& family, const std::vector<ParamSpec>& specs,
                         const std::map<std::string, std::string>& given) {
    for (const auto& [name, text] : given) {
        bool known = false;
        for (const ParamSpec& s : specs) known = known || s.name == name;
        if (known) continue;
        std::string list;
        for (const ParamSpec& s : specs) list += (list.empty() ? "" : ", ") + s.name;
        throw UsageError(family + ": unknown parameter '" + name + "' (parameters: " + list + ")");
    }
    ParamValues values;
    for (const ParamSpec& s : specs) {
        auto it = given.find(s.name);
        parse_param(family, s, it == given.end() ? s.default_text : it->second, values);
    }
    return values;
}

void check_params(const std::string& family, const std::vector<ParamSpec>& specs,
                  const ParamValues& values) {
    for (const ParamSpec& s : specs) {
        VO_CHECK_MSG(values.has(s.name), s.name.c_str());
        switch (s.type) {
        case ParamType::integer: {
            int64_t v = values.integer(s.name);
            check_value(family, s, static_cast<double>(v), std::to_string(v));
            break;
        }
        case ParamType::real: {
            double v = values.real(s.name);
            if (!std::isfinite(v)) fail(family, s, "not a finite number");
            check_value(family, s, v, format_number(v));
            break;
        }
        case ParamType::choice:
            check_choice(family, s, values.choice(s.name));
            break;
        }
    }
}

std::string param_help(const ParamSpec& spec) {
    const char* meta = spec.type == ParamType::integer ? "INT"
                       : spec.type == ParamType::real  ? "NUM"
                                                       : "CHOICE";
    std::string head = "  --" + spec.name + " " + meta;
    if (head.size() < 24) head.resize(24, ' ');
    return head + spec.doc + " (default " + spec.default_text + "; " + spec.range_text() + ")";
}

} // namespace vo::families
