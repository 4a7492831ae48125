#include "args.h"

#include "core/error.h"
#include "format.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace vo::cli {

namespace {

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

bool looks_like_option(const std::string& a) {
    return a.size() > 2 && a.compare(0, 2, "--") == 0;
}

} // namespace

Args::Args(std::string command, const std::vector<std::string>& argv, std::vector<OptionSpec> specs,
           bool collect_unknown)
    : command_(std::move(command)), specs_(std::move(specs)) {
    bool options_done = false;
    for (std::size_t k = 0; k < argv.size(); ++k) {
        const std::string& a = argv[k];
        if (options_done || !looks_like_option(a)) {
            if (!options_done && a == "--") {
                options_done = true;
                continue;
            }
            if (!options_done && a.size() > 1 && a[0] == '-' &&
                !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.')
                throw UsageError(command_ + ": unknown option " + quoted(a));
            positionals_.push_back(a);
            continue;
        }
        std::string name = a.substr(2), value;
        bool inline_value = false;
        if (auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1), name.resize(eq), inline_value = true;
        }
        const OptionSpec* spec = find(name);
        bool wants_value = spec ? spec->takes_value : collect_unknown;
        if (!spec && !collect_unknown) throw UsageError(command_ + ": unknown option " + quoted(a));
        if (wants_value && !inline_value) {
            if (k + 1 >= argv.size())
                throw UsageError(command_ + ": option --" + name + " needs a value");
            value = argv[++k];
        } else if (!wants_value && inline_value) {
            throw UsageError(command_ + ": option --" + name + " takes no value");
        }
        if (spec)
            add(*spec, std::move(value));
        else
            extra_.emplace_back(name, std::move(value));
    }
}

const OptionSpec* Args::find(const std::string& name) const {
    for (const OptionSpec& s : specs_)
        if (s.name == name) return &s;
    return nullptr;
}

void Args::add(const OptionSpec& spec, std::string value) {
    for (const auto& [n, v] : given_)
        if (n == spec.name) throw UsageError(command_ + ": option --" + n + " given twice");
    given_.emplace_back(spec.name, std::move(value));
}

bool Args::flag(const std::string& name) const {
    for (const auto& [n, v] : given_)
        if (n == name) return true;
    return false;
}

std::optional<std::string> Args::value(const std::string& name) const {
    const OptionSpec* spec = find(name);
    if (!spec || !spec->takes_value) return std::nullopt;
    for (const auto& [n, v] : given_)
        if (n == name) return v;
    return std::nullopt;
}

const std::string& Args::positional(std::size_t i, const std::string& what) const {
    if (i >= positionals_.size()) throw UsageError(command_ + ": missing " + what);
    return positionals_[i];
}

void Args::expect_positionals(std::size_t count) const {
    if (positionals_.size() > count)
        throw UsageError(command_ + ": unexpected argument " + quoted(positionals_[count]));
}

int64_t Args::integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi) const {
    auto v = value(name);
    return v ? parse_integer(*v, command_ + ": --" + name, lo, hi) : fallback;
}

double Args::real(const std::string& name, double fallback, double lo, double hi) const {
    auto v = value(name);
    return v ? parse_real(*v, command_ + ": --" + name, lo, hi) : fallback;
}

void Args::exclusive(const std::string& a, const std::string& b) const {
    if (has(a) && has(b))
        throw UsageError(command_ + ": --" + a + " and --" + b + " exclude each other");
}

int64_t parse_integer(const std::string& text, const std::string& what, int64_t lo, int64_t hi) {
    int64_t v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty() || v < lo || v > hi)
        throw UsageError(what + ": expected an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], found " + quoted(text));
    return v;
}

uint64_t parse_unsigned(const std::string& text, const std::string& what) {
    uint64_t v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        throw UsageError(what + ": expected an integer in [0, 2^64), found " + quoted(text));
    return v;
}

double parse_real(const std::string& text, const std::string& what, double lo, double hi) {
    double v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty() ||
        !std::isfinite(v) || v < lo || v > hi)
        throw UsageError(what + ": expected a number in [" + format_real(lo) + ", " +
                         format_real(hi) + "], found " + quoted(text));
    return v;
}

std::pair<int, int> parse_size(const std::string& text, const std::string& what) {
    auto x = text.find_first_of("xX");
    if (x == std::string::npos)
        throw UsageError(what + ": expected WIDTHxHEIGHT such as 512x512, found " + quoted(text));
    std::string w = text.substr(0, x), h = text.substr(x + 1);
    return {static_cast<int>(parse_integer(w, what + " (width)", 1, 16384)),
            static_cast<int>(parse_integer(h, what + " (height)", 1, 16384))};
}

Vec3 parse_vec3(const std::string& text, const std::string& what) {
    Vec3 v;
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        std::size_t comma = text.find(',', start);
        bool last = k == 2, ok = last == (comma == std::string::npos);
        std::string part = text.substr(start, last ? std::string::npos : comma - start);
        auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v[k]);
        ok = ok && ec == std::errc() && end == part.data() + part.size() && !part.empty() &&
             std::isfinite(v[k]);
        if (!ok)
            throw UsageError(what + ": expected three numbers X,Y,Z such as 1,0,0.5, found " +
                             quoted(text));
        start = comma + 1;
    }
    return v;
}

} // namespace vo::cli
