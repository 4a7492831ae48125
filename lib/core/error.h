#pragma once
// Errors at I/O and API edges, each carrying the exit code of SPEC §5. Inside the library,
// invariants are VO_CHECKs (core/check.h); these exceptions are for what a user can get wrong.
#include <stdexcept>
#include <string>

namespace vo {

// SPEC §5 exit codes.
enum class ExitCode : int { ok = 0, fault = 1, usage = 2, invalid_input = 3, resource = 4 };

class Error : public std::runtime_error {
  public:
    Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ExitCode code() const { return code_; }

  private:
    ExitCode code_;
};

// Invalid input (exit 3): `source` names the file (or "view", "--order"), `where` the line or
// record ("line 17", "cell 3", "byte 1024"), `what` what is wrong. what() is the one-line
// message "source: where: what".
class InputError : public Error {
  public:
    InputError(const std::string& source, const std::string& where, const std::string& what);
    const std::string& source() const { return source_; }
    const std::string& where() const { return where_; }
    const std::string& detail() const { return what_; }

  private:
    std::string source_, where_, what_;
};

// A resource limit was reached (exit 4): memory, size or time.
class ResourceError : public Error {
  public:
    explicit ResourceError(const std::string& message) : Error(ExitCode::resource, message) {}
};

// Bad usage of the command line or API (exit 2).
class UsageError : public Error {
  public:
    explicit UsageError(const std::string& message) : Error(ExitCode::usage, message) {}
};

} // namespace vo
