#pragma once
// The test run's image report: every image comparison a test makes (matchesGolden, imagesMatch) is
// recorded as expected | actual | difference thumbnails plus its figures, and after the run one page,
// <build>/test-output/report.html, lists them all, failures first.
//
// Where things go: reportDir() = $RTR_REPORT_DIR when set (tests of the report itself point it at a
// scratch folder), else testOutputDir()/report.d, i.e. $RTR_BUILD_DIR/test-output/report.d under ctest.
// Each comparison writes <key>.expected.png, <key>.actual.png, <key>.diff.png (at most 256 px wide) and
// then <key>.json, where <key> is the sanitised "suite.test--label" plus a hash of the unsanitised
// text, so the parallel test processes of `ctest --parallel` never share a file. Every file is written
// to a temporary name and renamed, and the JSON comes last: a fragment present means its thumbnails are.
//
// ctest (tests/CMakeLists.txt): every test requires the fixture "report"; its setup test report.clear
// empties report.d (and removes the old report.html), its cleanup test report.write runs
// rtr_test_report, which calls writeReport() once all other tests are done.
// Limits: recording never fails a test (a write error is printed to stderr); a test that records the
// same label twice in one process gets "-2", "-3"... keys; a test run by hand, outside ctest, adds to
// report.d without clearing it and writes no page (run rtr_test_report <test-output dir> for one).
#include "core/image.h"
#include "core/image_compare.h"
#include "core/result.h"
#include "support/golden.h"

#include <filesystem>
#include <optional>
#include <string>

namespace rtr::test {

struct ComparisonRecord {
  std::string test;                     // "Suite.Name"; empty: the running gtest test (or "no-test")
  std::string label;                    // what was compared, e.g. the golden's name
  const rtr::Image* expected = nullptr; // not owned, read during the call only; null when there is none
  const rtr::Image* actual = nullptr;   // (e.g. a missing golden)
  std::optional<rtr::DiffStats> stats;  // from compareImages; empty when it could not compare
  std::string error;                    // why there are no stats (or other reason for failing)
  GoldenRule rule;
  bool passed = false;
};

std::filesystem::path reportDir();

// Writes the record's thumbnails and JSON fragment into reportDir(). Prints a line to stderr on failure.
void recordComparison(const ComparisonRecord& record);

// Reads every *.json fragment in `fragmentDir` and writes `htmlPath` (temp + rename): a summary line,
// then one table row per comparison, failed (and unreadable) fragments first, then by test and label.
// Thumbnails are linked relative to htmlPath's folder. Returns the number of rows.
rtr::Result<int> writeReport(const std::filesystem::path& fragmentDir, const std::filesystem::path& htmlPath);

} // namespace rtr::test
