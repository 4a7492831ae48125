// visorder: the command line. Everything is in cli.cpp and the cmd_*.cpp files.
#include "cli.h"

#include <iostream>
#include <unistd.h>

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    std::vector<std::string> args(argv, argv + argc);
    vo::cli::Io io{std::cout, std::cerr, ::isatty(2) == 1};
    int code = vo::cli::run_cli(args, io);
    std::cout.flush();
    if (!std::cout) {
        std::cerr << "visorder: cannot write to standard output\n";
        return code == 0 ? 4 : code;
    }
    return code;
}
