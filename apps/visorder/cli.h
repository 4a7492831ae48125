#pragma once
// The visorder command line (SPEC §5): `visorder <command> [options]`. Each command lives in
// one cmd_*.cpp file that registers itself with a static CommandRegistrar, so a new command is
// one more file. run_cli() dispatches, prints --help/--version, and maps exceptions to the exit
// codes of SPEC §5 (core/error.h): UsageError 2, InputError 3, ResourceError and bad_alloc 4.
#include <iosfwd>
#include <string>
#include <vector>

namespace vo::cli {

// Where a command writes: results to `out` (text or JSON), notices and progress to `err`.
struct Io {
    std::ostream& out;
    std::ostream& err;
    bool err_is_terminal = false; // progress lines only on a terminal (or with --progress)
    // The help a usage error points to; run_cli sets "visorder NAME --help" and a command may
    // narrow it (gen FAMILY: "visorder gen FAMILY --help").
    std::string hint = "visorder --help";
};

struct CommandSpec {
    std::string name;
    std::string summary; // one line for `visorder --help`
    std::string help;    // the full text of `visorder NAME --help`, with examples
    int rank = 100;      // position in the overview (smaller first)
    // Runs the command on the arguments after its name; returns the exit code. Throws
    // vo::Error (or std::bad_alloc) for the failures run_cli maps to exit codes.
    int (*run)(const std::vector<std::string>& args, Io& io) = nullptr;
};

// Registers a command at static-initialisation time (one object per cmd_*.cpp file).
struct CommandRegistrar {
    explicit CommandRegistrar(CommandSpec spec);
};

// Every registered command, ordered by rank then name.
std::vector<const CommandSpec*> commands();
const CommandSpec* find_command(const std::string& name);

// The program: argv[0] is ignored. Never throws.
int run_cli(const std::vector<std::string>& argv, Io& io);

std::string version_text();

} // namespace vo::cli
