#include "cli.h"

#include "core/error.h"

#include <algorithm>
#include <exception>
#include <new>
#include <ostream>

#ifndef VISORDER_VERSION
#define VISORDER_VERSION "unknown"
#endif

namespace vo::cli {

namespace {

std::vector<CommandSpec>& registry() {
    static std::vector<CommandSpec> specs;
    return specs;
}

std::string overview() {
    std::string s =
        "usage: visorder <command> [options]\n"
        "       visorder <command> --help\n"
        "       visorder --version\n\n"
        "Exact visibility ordering of unstructured meshes (SXMPVO) and its verification.\n\n"
        "commands:\n";
    for (const CommandSpec* c : commands()) {
        std::string head = "  " + c->name;
        head.resize(std::max<std::size_t>(head.size() + 2, 12), ' ');
        s += head + c->summary + "\n";
    }
    s += "\nEvery command that prints a result takes --json (JSON on standard output);\n"
         "notices and progress go to standard error.\n\n"
         "exit codes: 0 done, 1 a check found a fault (a cycle where none is allowed),\n"
         "            2 bad usage, 3 invalid input, 4 a resource limit was reached.\n\n"
         "examples:\n"
         "  visorder info mesh.vtk\n"
         "  visorder gen sticks --seed 1 --out sticks.vtk\n"
         "  visorder sort mesh.vtk --view auto:1,1,1 --order order.txt\n"
         "  visorder cycles mesh.vtk --views 8 --out-vtk cyclic.vtk\n";
    return s;
}

bool is_help(const std::string& a) {
    return a == "--help" || a == "-h";
}

// Runs one command; exceptions are mapped by the caller.
int dispatch(const std::vector<std::string>& argv, Io& io) {
    if (argv.size() < 2) throw UsageError("missing command");
    const std::string& name = argv[1];
    if (is_help(name) || name == "help") {
        io.out << overview();
        return 0;
    }
    if (name == "--version") {
        io.out << version_text() << "\n";
        return 0;
    }
    const CommandSpec* cmd = find_command(name);
    if (!cmd) {
        throw UsageError(
            (name.size() > 1 && name[0] == '-' ? "unknown option '" : "unknown command '") + name +
            "'");
    }
    io.hint = "visorder " + cmd->name + " --help";
    std::vector<std::string> rest(argv.begin() + 2, argv.end());
    // `gen FAMILY --help` prints the family's help: gen sees its own --help.
    bool own_help = cmd->name == "gen";
    if (!own_help && std::any_of(rest.begin(), rest.end(), is_help)) {
        io.out << cmd->help;
        return 0;
    }
    return cmd->run(rest, io);
}

} // namespace

CommandRegistrar::CommandRegistrar(CommandSpec spec) {
    registry().push_back(std::move(spec));
}

std::vector<const CommandSpec*> commands() {
    std::vector<const CommandSpec*> out;
    for (const CommandSpec& c : registry()) out.push_back(&c);
    std::sort(out.begin(), out.end(), [](const CommandSpec* a, const CommandSpec* b) {
        return a->rank != b->rank ? a->rank < b->rank : a->name < b->name;
    });
    return out;
}

const CommandSpec* find_command(const std::string& name) {
    for (const CommandSpec& c : registry())
        if (c.name == name) return &c;
    return nullptr;
}

std::string version_text() {
    std::string s = std::string("visorder ") + VISORDER_VERSION;
#ifdef VISORDER_WITH_PNG
    s += " (png)";
#endif
    return s;
}

int run_cli(const std::vector<std::string>& argv, Io& io) {
    io.hint = "visorder --help";
    try {
        return dispatch(argv, io);
    } catch (const UsageError& e) {
        io.err << "visorder: " << e.what() << "\nTry '" << io.hint << "'.\n";
        return static_cast<int>(ExitCode::usage);
    } catch (const Error& e) {
        io.err << "visorder: " << e.what() << "\n";
        return static_cast<int>(e.code());
    } catch (const std::bad_alloc&) {
        io.err << "visorder: out of memory\n";
        return static_cast<int>(ExitCode::resource);
    } catch (const std::length_error& e) {
        io.err << "visorder: out of memory (" << e.what() << ")\n";
        return static_cast<int>(ExitCode::resource);
    } catch (const std::exception& e) {
        io.err << "visorder: " << e.what() << "\n";
        return static_cast<int>(ExitCode::invalid_input);
    }
}

} // namespace vo::cli
