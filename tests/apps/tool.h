#pragma once
// Runs the built visorder binary (VISORDER_BIN) with arguments, capturing its exit code,
// standard output and standard error; a scratch folder per test; JSON parsing of the output.
#include "core/json.h"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace vo::test {

struct RunResult {
    int code = -1;       // exit status; -1 when the process did not exit normally
    bool exited = false; // false: killed by a signal (a crash or an abort)
    std::string out, err;
};

// A folder unique to the running test, created empty.
std::string scratch_dir();
// scratch_dir() + "/" + name.
std::string scratch(const std::string& name);

RunResult run_visorder(const std::vector<std::string>& args);
// The same under `ulimit -v kib` (address space limit), to provoke allocation failures.
RunResult run_visorder_limited(long kib, const std::vector<std::string>& args);
// The output parsed as JSON (a test failure, and null, when it is not).
Json parse_json(const RunResult& r);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);
bool file_exists(const std::string& path);

std::string source_path(const std::string& rel); // VISORDER_SOURCE_DIR/rel
std::string shared_path(const std::string& rel); // VISORDER_SHARED_DATA/rel

// The number at a path of object keys ("faces.exterior").
double number_at(const Json& j, const std::string& dotted);
const Json* member_at(const Json& j, const std::string& dotted);

} // namespace vo::test

// Asserts the exit code and prints the streams when it differs.
#define EXPECT_EXIT_CODE(result, expected)                                                         \
    do {                                                                                           \
        const auto& r_ = (result);                                                                 \
        EXPECT_TRUE(r_.exited) << "visorder did not exit normally\nstderr:\n" << r_.err;           \
        EXPECT_EQ(r_.code, (expected)) << "stdout:\n" << r_.out << "\nstderr:\n" << r_.err;        \
    } while (0)
