#pragma once
// The byte scanner the mesh readers share (internal to lib/mesh/io): whitespace-separated
// tokens and whole lines with line numbers, raw binary blocks, numbers parsed with
// std::from_chars, and the byte budget that keeps header counts from driving huge allocations.
// Every failure is an InputError naming the source and where the last item read started:
// "line N" while the input is text, "byte B" once a binary block has been read (line numbers
// mean nothing after binary data). Treats every byte as hostile: no reads past the end, no
// exceptions other than InputError, no signed overflow.
#include "core/limits.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vo::io {

class Scanner {
  public:
    // `comment`: a character that starts a comment running to the end of the line ('\0': none).
    Scanner(std::string_view bytes, const std::string& source, char comment = '\0');

    const std::string& source() const { return source_; }
    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return bytes_.size() - pos_; }

    // Where the last token, line or block began: "line N", or "byte B" after binary data.
    std::string where() const;
    [[noreturn]] void fail(const std::string& what) const;
    [[noreturn]] void fail_at(const std::string& where, const std::string& what) const;

    // True when only whitespace (and comments) is left.
    bool at_end();
    // The next whitespace-separated token, or "" at the end of the input.
    std::string_view token();
    // The next token if the current line holds one, else "" (the newline is not consumed).
    std::string_view token_on_line();
    // The next token; fails with "missing WHAT" at the end of the input.
    std::string_view expect_token(std::string_view what);
    // The rest of the current line (without "\r\n"); the newline is consumed.
    std::string_view line();
    // The next line holding anything but blanks and comments, comment stripped; "" at the end.
    std::string_view record();
    // Only blanks may remain on this line; consumes its newline (binary data follows it).
    void finish_line(std::string_view after_what);
    // `n` raw bytes from here; fails when fewer remain. Line numbers stop being reported.
    std::string_view take_bytes(std::size_t n, std::string_view what);

    // The next token as an integer / a double (any double, NaN and infinities included).
    int64_t integer(std::string_view what);
    double real(std::string_view what);
    // The next token as a count in [0, limit]; `limit_name` names the limit in the message.
    int64_t count(std::string_view what, uint64_t limit, std::string_view limit_name);
    // Fails unless `n` items of at least `min_bytes` bytes each can fit in what remains (the
    // last one without its separator): the check before allocating for a declared count.
    // `what` is a plural noun ("nodes"): "12 nodes declared, but only 30 bytes remain".
    void check_fits(uint64_t n, uint64_t min_bytes, std::string_view what) const;

    // A position to come back to after looking ahead.
    struct State {
        std::size_t pos, mark_pos;
        int64_t line, mark_line;
        bool binary_seen;
    };
    State save() const { return {pos_, mark_pos_, line_, mark_line_, binary_seen_}; }
    void restore(const State& s) {
        pos_ = s.pos, mark_pos_ = s.mark_pos, line_ = s.line, mark_line_ = s.mark_line;
        binary_seen_ = s.binary_seen;
    }

  private:
    void skip_space();
    void mark() { mark_pos_ = pos_, mark_line_ = line_; }

    std::string_view bytes_;
    const std::string& source_;
    char comment_;
    std::size_t pos_ = 0;
    int64_t line_ = 1;
    std::size_t mark_pos_ = 0;
    int64_t mark_line_ = 1;
    bool binary_seen_ = false;
};

// Memory a reader may allocate (Limits::max_bytes), charged before each large allocation.
class ByteBudget {
  public:
    explicit ByteBudget(const Limits& limits) : max_(limits.max_bytes) {}
    // Charges `count * each` bytes; fails (at the scanner's location) above the limit.
    void charge(const Scanner& at, uint64_t count, uint64_t each, std::string_view what);

  private:
    uint64_t used_ = 0, max_;
};

// Exact parses of a whole token (false on anything else: trailing characters, empty, range).
bool parse_int(std::string_view token, int64_t& out);
bool parse_real(std::string_view token, double& out); // accepts a leading '+', nan, inf
bool iequals(std::string_view a, std::string_view b); // ASCII case-insensitive
std::string lower(std::string_view s);
// A token quoted for a message: at most 40 characters, non-printable bytes as \xNN.
std::string quoted(std::string_view token);
// Splits a line at blanks.
void split_blanks(std::string_view line, std::vector<std::string_view>& out);
std::string_view trim(std::string_view s);
// a * b, or UINT64_MAX when the product overflows.
uint64_t saturating_mul(uint64_t a, uint64_t b);

} // namespace vo::io
