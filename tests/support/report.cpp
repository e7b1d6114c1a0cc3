#include "support/report.h"

#include "core/image_convert.h"
#include "core/image_io.h"
#include "support/paths.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <unistd.h>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kThumbWidth = 256;

std::string currentTestName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return info ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
}

// File-name key: sanitised text (at most 96 characters) plus an FNV-1a hash of the original, so that
// "a/b" and "a_b" stay apart; a repeat within this process gets a counter.
std::string fileKey(const std::string& test, const std::string& label) {
  const std::string text = test + "--" + label;
  std::string key;
  for (char c : text.substr(0, 96)) key += (std::isalnum((unsigned char)c) || c == '-' || c == '.') ? c : '_';
  uint32_t h = 2166136261u;
  for (unsigned char c : text) h = (h ^ c) * 16777619u;
  char hex[16];
  std::snprintf(hex, sizeof hex, "-%08x", h);
  key += hex;
  static std::map<std::string, int> seen;
  if (const int n = ++seen[key]; n > 1) key += "-" + std::to_string(n);
  return key;
}

// Largest per-channel stored difference at pixel (x, y); 0 where sizes differ.
double pixelDiff(const Image* a, const Image* b, int x, int y) {
  if (!a || !b || a->width != b->width || a->height != b->height) return 0.0;
  double m = 0.0;
  for (int c = 0; c < 4; ++c) m = std::max(m, double(std::abs(a->channel(x, y, c) - b->channel(x, y, c))));
  return m;
}

// Shrinks to at most kThumbWidth px wide by a whole factor. Pictures are box-averaged (on stored,
// usually sRGB, bytes: good enough to look at). The heat map (a, b given) instead keeps, per block, the
// pixel with the largest difference, so a single differing pixel stays visible in the thumbnail.
Image thumbnail(const Image& source, const Image* a = nullptr, const Image* b = nullptr) {
  const Image im = toU8(source);
  const int k = (im.width + kThumbWidth - 1) / kThumbWidth;
  if (k <= 1) return im;
  Image out = Image::makeU8((im.width + k - 1) / k, (im.height + k - 1) / k, im.srgb);
  for (int ty = 0; ty < out.height; ++ty)
    for (int tx = 0; tx < out.width; ++tx) {
      int sum[4] = {0, 0, 0, 0}, n = 0, bx = tx * k, by = ty * k;
      double worst = -1.0;
      for (int y = ty * k; y < std::min(im.height, (ty + 1) * k); ++y)
        for (int x = tx * k; x < std::min(im.width, (tx + 1) * k); ++x) {
          ++n;
          for (int c = 0; c < 4; ++c) sum[c] += im.u8[im.index(x, y, c)];
          if (const double d = pixelDiff(a, b, x, y); d > worst) worst = d, bx = x, by = y;
        }
      for (int c = 0; c < 4; ++c)
        out.u8[out.index(tx, ty, c)] = a ? im.u8[im.index(bx, by, c)] : uint8_t((sum[c] + n / 2) / n);
    }
  return out;
}

Result<void> writeTextAtomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) return makeError(tmp.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return makeError(path.string() + ": cannot rename into place");
  }
  return {};
}

json statsJson(const DiffStats& s) {
  return {{"width", s.width},         {"height", s.height},
          {"maxAbs", s.maxAbs},       {"meanAbs", s.meanAbs},
          {"rmse", s.rmse},           {"psnr", std::isfinite(s.psnr) ? json(s.psnr) : json(nullptr)},
          {"threshold", s.threshold}, {"pixelsOver", s.pixelsOver},
          {"shareOver", s.shareOver}};
}

Result<void> writeRecord(const ComparisonRecord& r, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string test = r.test.empty() ? currentTestName() : r.test;
  const std::string key = fileKey(test, r.label);
  json j = {{"test", test},
            {"label", r.label},
            {"passed", r.passed},
            {"error", r.error},
            {"rule", {{"threshold", r.rule.threshold}, {"maxShareOver", r.rule.maxShareOver}}}};
  if (r.stats) j["stats"] = statsJson(*r.stats);
  auto thumb = [&](const char* what, const Image* im, Image small) -> Result<void> {
    if (!im || im->empty() || !hasConsistentStorage(*im) || small.empty()) return {};
    const std::string file = key + "." + what + ".png";
    RTR_TRY(writeImage(dir / file, small));
    j["thumbnails"][what] = file;
    return {};
  };
  const Image* e = r.expected;
  const Image* a = r.actual;
  const bool both = e && a && hasConsistentStorage(*e) && hasConsistentStorage(*a);
  if (e && hasConsistentStorage(*e)) RTR_TRY(thumb("expected", e, thumbnail(*e)));
  if (a && hasConsistentStorage(*a)) RTR_TRY(thumb("actual", a, thumbnail(*a)));
  if (both && r.stats) {
    const Image heat = diffHeatmap(*a, *e, r.rule.threshold);
    RTR_TRY(thumb("diff", &heat, thumbnail(heat, a, e)));
  }
  return writeTextAtomic(dir / (key + ".json"), j.dump(1) + "\n");
}

} // namespace

fs::path reportDir() {
  if (const char* v = std::getenv("RTR_REPORT_DIR"); v && *v) return fs::path(v);
  return testOutputDir() / "report.d";
}

void recordComparison(const ComparisonRecord& record) {
  if (Result<void> r = writeRecord(record, reportDir()); !r)
    std::fprintf(stderr, "[report] not recorded: %s\n", r.error().message.c_str());
}

// ---- the page ------------------------------------------------------------------------------------

namespace {

// One fragment, read into plain fields up front so that rendering cannot meet a wrong JSON type.
struct Row {
  std::string test, label, status, error;
  std::optional<DiffStats> stats;
  GoldenRule rule;
  std::string thumbs[3]; // expected, actual, diff; "" when absent
  bool failed() const { return status != "pass"; }
};

constexpr const char* kThumbs[3] = {"expected", "actual", "diff"};

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string num(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A fragment that is not valid (truncated by a crash, hand-edited) becomes an "error" row naming it.
Row readRow(const fs::path& file) {
  std::ifstream in(file);
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  try {
    if (!j.is_object() || !j.contains("test")) throw std::runtime_error("not a comparison fragment");
    Row r{j.at("test").get<std::string>(), j.value("label", ""), j.value("passed", false) ? "pass" : "FAIL",
          j.value("error", "")};
    const json rule = j.value("rule", json::object());
    r.rule = {rule.value("threshold", 0.0), rule.value("maxShareOver", 0.0)};
    if (j.contains("stats")) {
      const json& s = j.at("stats");
      DiffStats d;
      d.maxAbs = s.at("maxAbs").get<double>();
      d.meanAbs = s.at("meanAbs").get<double>();
      d.rmse = s.at("rmse").get<double>();
      d.psnr = s.at("psnr").is_null() ? std::numeric_limits<double>::infinity() : s.at("psnr").get<double>();
      d.pixelsOver = s.at("pixelsOver").get<long long>();
      d.shareOver = s.at("shareOver").get<double>();
      r.stats = d;
    }
    const json thumbs = j.value("thumbnails", json::object());
    for (int i = 0; i < 3; ++i) r.thumbs[i] = thumbs.value(kThumbs[i], "");
    return r;
  } catch (const std::exception& e) {
    return Row{file.filename().string(), "", "error", file.string() + ": " + e.what()};
  }
}

std::string figures(const Row& r) {
  if (!r.stats) return "<td colspan=5>" + esc(r.error.empty() ? "no figures" : r.error) + "</td>";
  const DiffStats& s = *r.stats;
  const std::string psnr = std::isfinite(s.psnr) ? num("%.2f dB", s.psnr) : "inf";
  return "<td>" + num("%.4g", s.maxAbs) + num(" (%.1f/255)", s.maxAbs * 255) + "</td><td>" +
         num("%.4g", s.meanAbs) + "</td><td>" + num("%.4g", s.rmse) + "</td><td>" + psnr + "</td><td>" +
         std::to_string(s.pixelsOver) + num(" (%.4g%%)", s.shareOver * 100) + "</td>";
}

std::string rowHtml(const Row& r, const std::string& imgDir) {
  std::string h = "<tr class=" + std::string(r.failed() ? "fail" : "pass") + "><td>" + esc(r.status) +
                  "</td><td>" + esc(r.test) + "</td><td>" + esc(r.label) + "</td>" + figures(r);
  h += r.status == "error" ? "<td>-</td>"
                           : "<td>" + num("%.1f/255", r.rule.threshold * 255) +
                                 num(", &le; %.4g%%", r.rule.maxShareOver * 100) + "</td>";
  for (int i = 0; i < 3; ++i)
    h += r.thumbs[i].empty()
             ? "<td>-</td>"
             : "<td><img src=\"" + esc(imgDir + r.thumbs[i]) + "\" alt=" + kThumbs[i] + "></td>";
  return h + "</tr>\n";
}

} // namespace

Result<int> writeReport(const fs::path& fragmentDir, const fs::path& htmlPath) {
  std::vector<Row> rows;
  std::error_code ec;
  if (fs::is_directory(fragmentDir, ec))
    for (const auto& entry : fs::directory_iterator(fragmentDir, ec))
      if (entry.path().extension() == ".json") rows.push_back(readRow(entry.path()));
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return std::make_tuple(!a.failed(), a.test, a.label) < std::make_tuple(!b.failed(), b.test, b.label);
  });
  const long failed = std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.failed(); });
  fs::path rel = fs::absolute(fragmentDir, ec).lexically_relative(fs::absolute(htmlPath, ec).parent_path());
  const std::string imgDir = rel.empty() || rel == "." ? "" : rel.generic_string() + "/";

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=utf-8><title>rtr image comparisons</title>\n<style>"
          "body{font:13px sans-serif}td,th{border:1px solid #ccc;padding:3px;vertical-align:top}"
          "table{border-collapse:collapse}tr.fail td:first-child{background:#f88;font-weight:bold}"
          "tr.pass td:first-child{background:#8d8}img{width:192px;image-rendering:pixelated;"
          "background:#777}</style></head><body>\n<h1>Image comparisons</h1>\n<p>"
       << rows.size() << " comparisons, " << failed << " failed. Differences are per channel on stored "
       << "values in [0,1]; a pixel is over when any channel differs by more than the rule's threshold."
       << "</p>\n<table>\n<tr><th>status</th><th>test</th><th>label</th><th>max abs</th><th>mean</th>"
       << "<th>RMSE</th><th>PSNR</th><th>pixels over</th><th>rule</th><th>expected</th><th>actual</th>"
       << "<th>difference</th></tr>\n";
  for (const Row& r : rows) html << rowHtml(r, imgDir);
  html << "</table>\n</body></html>\n";
  fs::create_directories(htmlPath.parent_path(), ec);
  RTR_TRY(writeTextAtomic(htmlPath, html.str()));
  return int(rows.size());
}

} // namespace rtr::test
