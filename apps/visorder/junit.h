#pragma once
// JUnit XML reports (`--junit FILE` on verify and fuzz), the format CI systems show per case:
// one <testsuite> with a <testcase> per check, <failure> when it failed.
#include <string>
#include <vector>

namespace vo::cli {

struct JunitCase {
    std::string name;      // e.g. "verify sxmpvo view.json"
    std::string classname; // e.g. "visorder.verify"
    double seconds = 0;
    bool failed = false;
    std::string message; // one line: the failure (or skip reason)
    std::string details; // more text (first violations, reproducer command)
    bool skipped = false;
};

// Written to a temporary file, then renamed. ResourceError on failure.
void write_junit(const std::string& path, const std::string& suite,
                 const std::vector<JunitCase>& cases);
std::string xml_escape(const std::string& s);

} // namespace vo::cli
