#include "core/error.h"
#include "core/file_io.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace vo;
namespace fs = std::filesystem;

TEST(FileIo, ReplacesRegularFilesAndLeavesNoTemporary) {
    fs::path dir = fs::path(testing::TempDir()) / "file_io";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string path = (dir / "out.txt").string();
    write_file_atomically(path, "first");
    write_file_atomically(path, "second\n");
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), "second\n");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}

// A special file (here /dev/null; /dev/stdout alike) is written in place, never replaced.
TEST(FileIo, WritesSpecialFilesInPlace) {
    ASSERT_TRUE(fs::is_character_file("/dev/null"));
    write_file_atomically("/dev/null", "bytes");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(FileIo, UnwritableTargetIsAResourceError) {
    EXPECT_THROW(write_file_atomically("/nonexistent-dir-visorder/x.txt", "x"), ResourceError);
}
