#pragma once
// Where tests find their inputs and put their outputs. ctest sets RTR_SOURCE_DIR, RTR_BUILD_DIR and
// RTR_SHARED_DIR (tests/CMakeLists.txt); a test binary run by hand falls back to searching upwards
// (from the executable for the build folder, from the working directory for the source tree).
// Read on every call, so a test may point them elsewhere with setenv().
#include <filesystem>

namespace rtr::test {

std::filesystem::path sourceDir();     // the checkout (holds engine/ and tests/golden/)
std::filesystem::path buildDir();      // the CMake build folder
std::filesystem::path sharedDir();     // read-only shared test data; may not exist (tests then skip)
std::filesystem::path testOutputDir(); // buildDir()/test-output, created on first use

} // namespace rtr::test
