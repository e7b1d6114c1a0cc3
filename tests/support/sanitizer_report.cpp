#include "support/sanitizer_report.h"

#include <gtest/gtest.h>

namespace rtr::test {

std::string sanitizerReport(const std::string& stderrText) {
  // The first line of each report kind (ASan and LSan: "==PID==ERROR: ...Sanitizer: ...", UBSan:
  // "file:line:col: runtime error: ..."); the report runs from there to the end of stderr, since the
  // process halts on the first report.
  static const char* const kMarkers[] = {"ERROR: AddressSanitizer", "ERROR: LeakSanitizer",
                                         ": runtime error: ", "SUMMARY: UndefinedBehaviorSanitizer"};
  size_t first = std::string::npos;
  for (const char* m : kMarkers) first = std::min(first, stderrText.find(m));
  if (first == std::string::npos) return "";
  const size_t line = stderrText.rfind('\n', first);
  return stderrText.substr(line == std::string::npos ? 0 : line + 1);
}

void expectNoSanitizerReport(const std::string& stderrText, const std::string& what) {
  const std::string report = sanitizerReport(stderrText);
  if (!report.empty()) ADD_FAILURE() << "sanitizer report from " << what << ":\n" << report;
}

} // namespace rtr::test
