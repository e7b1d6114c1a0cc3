// rtr_test_report [<test-output dir>]: writes <dir>/report.html from the fragments in <dir>/report.d
// (support/report.h). The dir defaults to testOutputDir() ($RTR_BUILD_DIR/test-output). ctest runs it
// as report.write, the cleanup test of the "report" fixture, after all image tests. Exit 0, or 2 with
// one line on stderr when the page cannot be written.
#include "support/paths.h"
#include "support/report.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: rtr_test_report [<test-output dir>]\n");
    return 2;
  }
  const std::filesystem::path dir = argc == 2 ? std::filesystem::path(argv[1]) : rtr::test::testOutputDir();
  rtr::Result<int> rows = rtr::test::writeReport(dir / "report.d", dir / "report.html");
  if (!rows) {
    std::fprintf(stderr, "rtr_test_report: %s\n", rows.error().message.c_str());
    return 2;
  }
  std::printf("rtr_test_report: %d comparisons in %s\n", *rows, (dir / "report.html").c_str());
  return 0;
}
