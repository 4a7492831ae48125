#pragma once
// Command-line options of one command: `--name VALUE`, `--name=VALUE`, flags, positionals, and
// `--` ending the options. Every error is a vo::UsageError (exit 2) whose one-line message
// starts with the command's name ("sort: --threads: expected an integer in [0, 1024], found
// 'x'"); run_cli adds the hint to --help.
#include "core/vec.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vo::cli {

struct OptionSpec {
    std::string name; // without the dashes: "threads"
    bool takes_value = false;
};

class Args {
  public:
    // Parses `argv` (the arguments after the command name). With `collect_unknown`, an unknown
    // `--name VALUE` is kept in extra() instead of being an error (gen's family parameters).
    Args(std::string command, const std::vector<std::string>& argv, std::vector<OptionSpec> specs,
         bool collect_unknown = false);

    const std::string& command() const { return command_; }
    bool flag(const std::string& name) const;
    bool has(const std::string& name) const { return value(name).has_value() || flag(name); }
    std::optional<std::string> value(const std::string& name) const;
    const std::vector<std::string>& positionals() const { return positionals_; }
    const std::vector<std::pair<std::string, std::string>>& extra() const { return extra_; }

    // The i-th positional, or UsageError "missing WHAT". Extra positionals beyond `count` are
    // an error ("unexpected argument").
    const std::string& positional(std::size_t i, const std::string& what) const;
    void expect_positionals(std::size_t count) const;

    // Typed option values (the default when absent); each bad value is a UsageError.
    int64_t integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi) const;
    double real(const std::string& name, double fallback, double lo, double hi) const;
    // Options that exclude each other: UsageError when both are given.
    void exclusive(const std::string& a, const std::string& b) const;

  private:
    void add(const OptionSpec& spec, std::string value);
    const OptionSpec* find(const std::string& name) const;

    std::string command_;
    std::vector<OptionSpec> specs_;
    std::vector<std::pair<std::string, std::string>> given_; // known options in order
    std::vector<std::pair<std::string, std::string>> extra_;
    std::vector<std::string> positionals_;
};

// Text parsers shared by the commands; `what` names the value in messages ("sort: --threads").
int64_t parse_integer(const std::string& text, const std::string& what, int64_t lo, int64_t hi);
uint64_t parse_unsigned(const std::string& text, const std::string& what);
double parse_real(const std::string& text, const std::string& what, double lo, double hi);
// "WxH", each side in [1, 16384].
std::pair<int, int> parse_size(const std::string& text, const std::string& what);
// "X,Y,Z", finite numbers.
Vec3 parse_vec3(const std::string& text, const std::string& what);

} // namespace vo::cli
