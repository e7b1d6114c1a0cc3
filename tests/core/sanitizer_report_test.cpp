// The sanitizer-report check on a child's stderr (tests/support/sanitizer_report.h), which makes a report
// in the rtr CLI fail the test that ran it in the sanitizer build. The texts are the first lines GCC 12's
// ASan, LSan and UBSan print (copied from real reports); rtr's own error lines must not match.
#include "support/sanitizer_report.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

namespace {

using rtr::test::sanitizerReport;

TEST(SanitizerReport, FindsEachKindFromItsFirstLine) {
  const std::string asan = "=================================================================\n"
                           "==4242==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x602000000011\n"
                           "READ of size 1 at 0x602000000011 thread T0\n";
  EXPECT_EQ(sanitizerReport("rtr: a line before\n" + asan), asan.substr(asan.find("==4242==")));
  const std::string lsan = "==77==ERROR: LeakSanitizer: detected memory leaks\n\nDirect leak of 8 byte(s)\n";
  EXPECT_EQ(sanitizerReport(lsan), lsan);
  const std::string ubsan = "engine/scene/x.cpp:12:9: runtime error: signed integer overflow: "
                            "2147483647 + 1 cannot be represented in type 'int'\n";
  EXPECT_EQ(sanitizerReport("first\n" + ubsan), ubsan);
}

TEST(SanitizerReport, RtrErrorLinesAreNotReports) {
  EXPECT_EQ(sanitizerReport(""), "");
  EXPECT_EQ(sanitizerReport("rtr: scene.json:3:7: unknown key \"colour\" (did you mean \"color\"?)\n"), "");
  EXPECT_EQ(sanitizerReport("rtr: out of device memory: vkAllocateMemory of 1073741824 bytes for the "
                            "color target (16384x16384, 4 samples)\n"),
            "");
}

TEST(SanitizerReport, AReportFailsTheTest) {
  EXPECT_NONFATAL_FAILURE(
      rtr::test::expectNoSanitizerReport("==1==ERROR: AddressSanitizer: SEGV\n", "rtr render"),
      "sanitizer report from rtr render");
  rtr::test::expectNoSanitizerReport("rtr: bad.json:1:1: not JSON\n", "rtr render"); // adds no failure
}

} // namespace
