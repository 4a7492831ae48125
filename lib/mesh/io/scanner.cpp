#include "mesh/io/scanner.h"

#include "core/error.h"

#include <charconv>
#include <limits>

namespace vo::io {

namespace {

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
bool is_space(char c) {
    return c == '\n' || is_blank(c);
}

} // namespace

uint64_t saturating_mul(uint64_t a, uint64_t b) {
    uint64_t r = 0;
    return __builtin_mul_overflow(a, b, &r) ? std::numeric_limits<uint64_t>::max() : r;
}

Scanner::Scanner(std::string_view bytes, const std::string& source, char comment)
    : bytes_(bytes), source_(source), comment_(comment) {}

std::string Scanner::where() const {
    if (binary_seen_) return "byte " + std::to_string(mark_pos_);
    return "line " + std::to_string(mark_line_);
}

void Scanner::fail(const std::string& what) const {
    throw InputError(source_, where(), what);
}

void Scanner::fail_at(const std::string& where, const std::string& what) const {
    throw InputError(source_, where, what);
}

void Scanner::skip_space() {
    const std::size_t n = bytes_.size();
    while (pos_ < n) {
        char c = bytes_[pos_];
        if (c == '\n') {
            ++line_, ++pos_;
        } else if (is_blank(c)) {
            ++pos_;
        } else if (comment_ != '\0' && c == comment_) {
            while (pos_ < n && bytes_[pos_] != '\n') ++pos_;
        } else {
            return;
        }
    }
}

bool Scanner::at_end() {
    skip_space();
    return pos_ >= bytes_.size();
}

std::string_view Scanner::token() {
    skip_space();
    mark();
    const std::size_t n = bytes_.size(), start = pos_;
    while (pos_ < n && !is_space(bytes_[pos_]) && (comment_ == '\0' || bytes_[pos_] != comment_))
        ++pos_;
    return bytes_.substr(start, pos_ - start);
}

std::string_view Scanner::token_on_line() {
    const std::size_t n = bytes_.size();
    while (pos_ < n && is_blank(bytes_[pos_])) ++pos_;
    if (comment_ != '\0' && pos_ < n && bytes_[pos_] == comment_)
        while (pos_ < n && bytes_[pos_] != '\n') ++pos_;
    if (pos_ >= n || bytes_[pos_] == '\n') {
        mark();
        return {};
    }
    return token();
}

std::string_view Scanner::expect_token(std::string_view what) {
    std::string_view t = token();
    if (t.empty()) fail("unexpected end of file: missing " + std::string(what));
    return t;
}

std::string_view Scanner::line() {
    mark();
    const std::size_t n = bytes_.size(), start = pos_;
    std::size_t end = bytes_.find('\n', start);
    if (end == std::string_view::npos) end = n;
    pos_ = end < n ? end + 1 : n;
    if (end < n) ++line_;
    std::string_view l = bytes_.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
}

std::string_view Scanner::record() {
    while (pos_ < bytes_.size()) {
        std::string_view l = line();
        if (comment_ != '\0') l = l.substr(0, l.find(comment_));
        l = trim(l);
        if (!l.empty()) return l;
    }
    mark();
    return {};
}

void Scanner::finish_line(std::string_view after_what) {
    const std::size_t n = bytes_.size();
    while (pos_ < n && is_blank(bytes_[pos_])) ++pos_;
    if (pos_ >= n) return;
    if (bytes_[pos_] == '\n') {
        ++pos_, ++line_;
        return;
    }
    std::string_view t = token();
    fail("unexpected " + quoted(t) + " after " + std::string(after_what));
}

std::string_view Scanner::take_bytes(std::size_t n, std::string_view what) {
    mark();
    binary_seen_ = true;
    if (n > remaining()) {
        fail("truncated " + std::string(what) + ": needs " + std::to_string(n) + " bytes, only " +
             std::to_string(remaining()) + " remain");
    }
    std::string_view b = bytes_.substr(pos_, n);
    pos_ += n;
    return b;
}

int64_t Scanner::integer(std::string_view what) {
    std::string_view t = expect_token(what);
    int64_t v = 0;
    if (!parse_int(t, v)) fail("malformed " + std::string(what) + " " + quoted(t));
    return v;
}

double Scanner::real(std::string_view what) {
    std::string_view t = expect_token(what);
    double v = 0;
    if (!parse_real(t, v)) fail("malformed " + std::string(what) + " " + quoted(t));
    return v;
}

int64_t Scanner::count(std::string_view what, uint64_t limit, std::string_view limit_name) {
    int64_t v = integer(what);
    if (v < 0) fail(std::string(what) + " " + std::to_string(v) + " is negative");
    if (static_cast<uint64_t>(v) > limit) {
        fail(std::string(what) + " " + std::to_string(v) + " is above the limit of " +
             std::to_string(limit) + " (" + std::string(limit_name) + ")");
    }
    return v;
}

void Scanner::check_fits(uint64_t n, uint64_t min_bytes, std::string_view what) const {
    if (n == 0) return;
    if (saturating_mul(n - 1, min_bytes) + (min_bytes > 1 ? min_bytes - 1 : 1) > remaining()) {
        fail(std::to_string(n) + " " + std::string(what) + " declared, but only " +
             std::to_string(remaining()) + " bytes remain");
    }
}

void ByteBudget::charge(const Scanner& at, uint64_t count, uint64_t each, std::string_view what) {
    uint64_t bytes = saturating_mul(count, each);
    used_ = bytes > std::numeric_limits<uint64_t>::max() - used_
                ? std::numeric_limits<uint64_t>::max()
                : used_ + bytes;
    if (used_ > max_) {
        at.fail(std::string(what) + " would need " + std::to_string(bytes) +
                " bytes: above the limit of " + std::to_string(max_) +
                " bytes (Limits::max_bytes)");
    }
}

bool parse_int(std::string_view t, int64_t& out) {
    if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
    const char* end = t.data() + t.size();
    auto [ptr, ec] = std::from_chars(t.data(), end, out);
    return !t.empty() && ec == std::errc() && ptr == end;
}

bool parse_real(std::string_view t, double& out) {
    if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
    const char* end = t.data() + t.size();
    auto [ptr, ec] = std::from_chars(t.data(), end, out);
    return !t.empty() && ec == std::errc() && ptr == end;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return r;
}

std::string quoted(std::string_view t) {
    static const char* hex = "0123456789abcdef";
    std::string r = "'";
    std::size_t shown = 0;
    for (char c : t) {
        if (++shown > 40) {
            r += "...";
            break;
        }
        auto u = static_cast<unsigned char>(c);
        if (u >= 32 && u < 127 && c != '\'') {
            r += c;
        } else {
            r += "\\x";
            r += hex[u >> 4];
            r += hex[u & 15];
        }
    }
    return r + "'";
}

void split_blanks(std::string_view l, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t i = 0, n = l.size();
    while (i < n) {
        while (i < n && is_space(l[i])) ++i;
        std::size_t start = i;
        while (i < n && !is_space(l[i])) ++i;
        if (i > start) out.push_back(l.substr(start, i - start));
    }
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

} // namespace vo::io
