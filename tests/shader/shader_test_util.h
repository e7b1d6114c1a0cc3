#pragma once
// Helpers shared by the shader tests: a scratch folder per test and a file writer.
#include "support/paths.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace rtr::test {

// testOutputDir()/shader/<suite>.<test>, emptied at the start of the test.
inline std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      testOutputDir() / "shader" / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

} // namespace rtr::test
