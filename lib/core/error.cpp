#include "core/error.h"

namespace vo {

namespace {
std::string join(const std::string& source, const std::string& where, const std::string& what) {
    std::string m = source.empty() ? std::string("input") : source;
    if (!where.empty()) m += ": " + where;
    return m + ": " + what;
}
} // namespace

InputError::InputError(const std::string& source, const std::string& where, const std::string& what)
    : Error(ExitCode::invalid_input, join(source, where, what)), source_(source), where_(where),
      what_(what) {}

} // namespace vo
