#pragma once
// A sanitizer report in a child process (the rtr CLI run by a test) must fail the test that ran it, even
// when the test expects a failing exit code: ASan, LSan and UBSan print their report on the child's stderr
// and exit with the code tests/CMakeLists.txt sets (exitcode=99 in ASAN_OPTIONS and UBSAN_OPTIONS), which a
// test expecting exit 1 or 2 would not notice by itself. In a normal build the text never appears.
#include <string>

namespace rtr::test {

// The sanitizer report in `stderrText` ("" when there is none): from the first line that starts one.
std::string sanitizerReport(const std::string& stderrText);

// Adds a gtest failure naming `what` (the command) with the report when `stderrText` holds one.
void expectNoSanitizerReport(const std::string& stderrText, const std::string& what);

} // namespace rtr::test
