#include "support/golden.h"

#include "core/image_compare.h"
#include "core/image_convert.h"
#include "core/image_io.h"
#include "support/paths.h"
#include "support/report.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <system_error>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

bool updateRequested() {
  const char* v = std::getenv("RTR_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

// Writes `image` to `path` (creating folders); returns "" or the reason it failed.
std::string writeOutput(const fs::path& path, const Image& image) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  Result<void> r = writeImage(path, image);
  return r ? std::string() : r.error().message;
}

::testing::AssertionResult update(const Image& stored, const std::string& name, const fs::path& golden,
                                  const std::string& provenance) {
  if (std::string why = writeOutput(golden, stored); !why.empty())
    return ::testing::AssertionFailure() << "RTR_UPDATE_GOLDEN: " << why;
  if (!provenance.empty()) {
    const fs::path sidecar = fs::path(golden).replace_extension(".json");
    std::ofstream out(sidecar);
    out << "{\n  \"image\": " << jsonString(fs::path(name + ".png").filename().string())
        << ",\n  \"provenance\": " << jsonString(provenance) << "\n}\n";
    if (!out) return ::testing::AssertionFailure() << sidecar.string() << ": cannot write";
  }
  std::printf("[golden] recorded %s; look at it before committing\n", golden.string().c_str());
  return ::testing::AssertionSuccess();
}

} // namespace

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name, const GoldenRule& rule,
                                         const std::string& provenance) {
  const std::string relative = "tests/golden/" + name + ".png";
  const fs::path golden = sourceDir() / relative;
  const fs::path actualOut = testOutputDir() / (name + ".actual.png");
  const fs::path diffOut = testOutputDir() / (name + ".diff.png");
  if (actual.empty() || !hasConsistentStorage(actual))
    return ::testing::AssertionFailure() << name << ": the actual image is empty or malformed";
  const Image stored = toU8(actual);
  if (updateRequested()) return update(stored, name, golden, provenance);

  std::error_code ec;
  if (!fs::exists(golden, ec)) {
    recordComparison({"", name, nullptr, &stored, std::nullopt, "missing golden " + relative, rule, false});
    const std::string why = writeOutput(actualOut, stored);
    return ::testing::AssertionFailure()
           << "missing golden " << relative << "; run RTR_UPDATE_GOLDEN=1 "
           << "tools/dev.sh test and look at it; actual image: " << (why.empty() ? actualOut.string() : why);
  }
  Result<Image> expected = readImage(golden);
  if (!expected) {
    recordComparison({"", name, nullptr, &stored, std::nullopt, expected.error().message, rule, false});
    return ::testing::AssertionFailure() << expected.error().message;
  }
  Result<DiffStats> stats = compareImages(stored, *expected, rule.threshold);
  const bool pass = stats && passes(*stats, rule.maxShareOver);
  recordComparison({"", name, &*expected, &stored, stats ? std::optional(*stats) : std::nullopt,
                    stats ? "" : stats.error().message, rule, pass});
  if (pass) {
    fs::remove(actualOut, ec);
    fs::remove(diffOut, ec);
    return ::testing::AssertionSuccess();
  }
  std::string whyActual = writeOutput(actualOut, stored);
  ::testing::AssertionResult fail = ::testing::AssertionFailure();
  if (!stats) {
    fail << relative << ": " << stats.error().message;
  } else {
    const std::string whyDiff = writeOutput(diffOut, diffHeatmap(stored, *expected, rule.threshold));
    fail << relative << " differs: " << formatDiffStats(*stats) << " (allowed share over "
         << rule.maxShareOver * 100.0 << "%); diff: " << (whyDiff.empty() ? diffOut.string() : whyDiff);
  }
  return fail << "; actual: " << (whyActual.empty() ? actualOut.string() : whyActual);
}

::testing::AssertionResult imagesMatch(const Image& expected, const Image& actual, const std::string& label,
                                       const GoldenRule& rule) {
  Result<DiffStats> stats = compareImages(actual, expected, rule.threshold);
  const bool pass = stats && passes(*stats, rule.maxShareOver);
  recordComparison({"", label, &expected, &actual, stats ? std::optional(*stats) : std::nullopt,
                    stats ? "" : stats.error().message, rule, pass});
  if (!stats) return ::testing::AssertionFailure() << label << ": " << stats.error().message;
  if (pass) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << label << " differs: " << formatDiffStats(*stats)
                                       << " (allowed share over " << rule.maxShareOver * 100.0 << "%)";
}

GoldenRule crossBackendRule(const std::string& scene, int samples) {
  if (samples == 4) return {8.0 / 255, 0.001};
  static const std::set<std::string> filtered = {"texture-projectors",
                                                 "texture-magnification",
                                                 "texture-minification",
                                                 "texture-mip-levels",
                                                 "texture-summed-area",
                                                 "texture-cutout",
                                                 "gamma"};
  if (filtered.count(scene)) return {4.0 / 255, 0.005};
  return {};
}

bool alphaDecidesCoverage(const std::string& scene) {
  return scene == "texture-magnification" || scene == "texture-cutout" || scene == "gamma";
}

} // namespace rtr::test
