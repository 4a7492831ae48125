#pragma once
// Parameters of the mesh families: their specification (name, type, default, documentation,
// valid range), parsing of the command line's text values, and range checks. Every error is a
// UsageError (exit 2) whose one-line message names the family, the parameter and the valid range.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vo::families {

enum class ParamType : uint8_t { integer, real, choice };

struct ParamSpec {
    std::string name;
    ParamType type = ParamType::integer;
    std::string default_text; // parsed like a command-line value
    std::string doc;          // one sentence
    double min = 0, max = 0;  // inclusive range of integer and real values
    bool min_exclusive = false;
    std::vector<std::string> choices; // for ParamType::choice

    // "an integer in [1, 4096]", "a number in (0, 1e+06]", "one of tet, hex".
    std::string range_text() const;
};

// Typed values of a family's parameters, by name.
class ParamValues {
  public:
    void set_integer(const std::string& name, int64_t v) { integers_[name] = v; }
    void set_real(const std::string& name, double v) { reals_[name] = v; }
    void set_choice(const std::string& name, const std::string& v) { choices_[name] = v; }
    // Each getter aborts (VO_CHECK) when the name is missing or has another type: a bug.
    int64_t integer(const std::string& name) const;
    double real(const std::string& name) const;
    const std::string& choice(const std::string& name) const;
    bool has(const std::string& name) const;

  private:
    std::map<std::string, int64_t> integers_;
    std::map<std::string, double> reals_;
    std::map<std::string, std::string> choices_;
};

// Parses `text` as a value of `spec` (integers may be written 1e6; reals must be finite) and
// checks its range. Throws UsageError("FAMILY: parameter NAME: ...").
void parse_param(const std::string& family, const ParamSpec& spec, const std::string& text,
                 ParamValues& out);

// Defaults for every parameter, overridden by `given`; unknown names and bad values throw
// UsageError listing what is accepted.
ParamValues parse_params(const std::string& family, const std::vector<ParamSpec>& specs,
                         const std::map<std::string, std::string>& given);

// Checks typed values (as set by a family's typed entry point) against the specs: every
// parameter present, in range, a listed choice. Throws UsageError.
void check_params(const std::string& family, const std::vector<ParamSpec>& specs,
                  const ParamValues& values);

// A double as the shortest decimal text that reads back to it: "0.5", "360", "1e+06".
std::string format_number(double v);

// The usage message of one parameter for --help: "  --nx INT  ... (default 10; ...)".
std::string param_help(const ParamSpec& spec);

} // namespace vo::families
