#include "tool.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace vo::test {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace

std::string scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
    fs::path dir =
        fs::temp_directory_path() / ("visorder_apps_" + std::to_string(::getpid())) / name;
    static std::string made;
    if (made != dir.string()) {
        fs::remove_all(dir);
        fs::create_directories(dir);
        made = dir.string();
    }
    return dir.string();
}

std::string scratch(const std::string& name) {
    return scratch_dir() + "/" + name;
}

RunResult run_visorder(const std::vector<std::string>& args) {
    return run_visorder_limited(0, args);
}

RunResult run_visorder_limited(long kib, const std::vector<std::string>& args) {
    std::string out = scratch(".stdout"), err = scratch(".stderr");
    std::string cmd = kib > 0 ? "ulimit -v " + std::to_string(kib) + "; " : std::string();
    cmd += shell_quote(VISORDER_BIN);
    for (const std::string& a : args) (cmd += ' ') += shell_quote(a);
    ((cmd += " >") += shell_quote(out)) += " 2>";
    (cmd += shell_quote(err)) += " </dev/null";
    int status = std::system(cmd.c_str());
    RunResult r;
    r.exited = status != -1 && WIFEXITED(status);
    r.code = r.exited ? WEXITSTATUS(status) : -1;
    r.out = read_file(out), r.err = read_file(err);
    return r;
}

Json parse_json(const RunResult& r) {
    try {
        return Json::parse(r.out, "stdout");
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out;
        return Json();
    }
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

bool file_exists(const std::string& path) {
    return fs::exists(path);
}

std::string source_path(const std::string& rel) {
    return std::string(VISORDER_SOURCE_DIR) + "/" + rel;
}
std::string shared_path(const std::string& rel) {
    return std::string(VISORDER_SHARED_DATA) + "/" + rel;
}

const Json* member_at(const Json& j, const std::string& dotted) {
    const Json* cur = &j;
    std::size_t start = 0;
    while (cur && start <= dotted.size()) {
        std::size_t dot = dotted.find('.', start);
        std::string key =
            dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        cur = cur->find(key);
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return cur;
}

double number_at(const Json& j, const std::string& dotted) {
    const Json* m = member_at(j, dotted);
    if (!m || !m->is_number()) {
        ADD_FAILURE() << "no number at '" << dotted << "'";
        return -1;
    }
    return m->as_number();
}

} // namespace vo::test

namespace {

// Removes this process's scratch folders after the tests.
class ScratchCleanup : public ::testing::Environment {
  public:
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                        ("visorder_apps_" + std::to_string(::getpid())),
                                    ec);
    }
};

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

} // namespace
