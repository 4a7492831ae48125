#pragma once
// Helpers of the campaign tests (tests/fuzz/campaign_*_test.cpp): a scratch folder per test and
// tiny campaign configurations that run in a fraction of a second (also under ASan).
#include "campaign/config.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace vo::campaign::test {

// An empty folder unique to the running test.
inline std::string scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    auto dir = std::filesystem::temp_directory_path() /
               ("visorder_campaign_" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

// Small meshes and images: a case runs in milliseconds.
inline CampaignConfig tiny_config(uint64_t seed = 7) {
    CampaignConfig c;
    c.seed = seed;
    c.sizes = {12, 16, 24};
    c.min_cells = 10;
    c.max_cells = 320; // helix needs about 290 cells at its default turns
    return c;
}

} // namespace vo::campaign::test
