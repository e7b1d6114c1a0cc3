#include "scene/json_reader.h"

#include "core/one_line.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace rtr::scene::json {

namespace {

std::string formatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

bool isIdentifier(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// nlohmann's message after its "[json.exception.parse_error.101] parse error at line L, column C: " prefix;
// the position it prints is replaced by ours (it reports a newline that ends a bad token as column 0 of the
// next line).
std::string stripNlohmannPrefix(const std::string& what) {
  std::string s = what;
  if (size_t close = s.find("] "); s.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
    s = s.substr(close + 2);
  if (s.rfind("parse error", 0) == 0) {
    if (size_t colon = s.find(": "); colon != std::string::npos) s = s.substr(colon + 2);
  }
  return s;
}

// nlohmann's DOM builder, keeping the byte position of a parse error instead of throwing. Number overflow
// (1e400) arrives here too, so every syntax-level error gets a line and column.
class PositionedDomParser : public nlohmann::detail::json_sax_dom_parser<Json> {
public:
  explicit PositionedDomParser(Json& root) : json_sax_dom_parser(root, false) {}
  template <class Exception>
  bool parse_error(size_t position, const std::string& /*token*/, const Exception& ex) {
    if (!failed) {
      failed = true;
      bytePosition = position;
      message = stripNlohmannPrefix(ex.what());
    }
    return false;
  }
  bool failed = false;
  size_t bytePosition = 0; // nlohmann: number of bytes read, the offending byte being the last
  std::string message;
};

} // namespace

LineColumn lineColumnAt(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  LineColumn lc;
  size_t lineStart = 0;
  for (size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++lc.line;
      lineStart = i + 1;
    }
  lc.column = offset - lineStart + 1;
  return lc;
}

size_t editDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment: Levenshtein plus transposition of neighbours ("nmae" -> "name" is one edit).
  const size_t w = b.size() + 1;
  std::vector<size_t> d((a.size() + 1) * w);
  for (size_t i = 0; i <= a.size(); ++i) d[i * w] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      size_t v = std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, d[(i - 1) * w + j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        v = std::min(v, d[(i - 2) * w + j - 2] + 1);
      d[i * w + j] = v;
    }
  return d[a.size() * w + b.size()];
}

std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
  // A typo changes a few characters; allow about one edit per three characters (at least one, at most 3).
  const size_t limit = std::clamp<size_t>(word.size() / 3, 1, 3);
  std::string best;
  size_t bestDistance = limit + 1;
  for (const std::string& c : candidates) {
    size_t d = editDistance(word, c);
    // A truncated or extended name ("yfov" for "yfov_deg", "backface" for "back") is a plausible slip too.
    const bool prefix =
        (word.size() >= 3 && c.rfind(word, 0) == 0) || (c.size() >= 3 && word.rfind(c, 0) == 0);
    if (d > limit && prefix) d = limit;
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string unknownNameMessage(std::string_view what, std::string_view word,
                               const std::vector<std::string>& candidates, bool listAlways) {
  std::string list;
  for (const std::string& c : candidates) list += (list.empty() ? "" : ", ") + c;
  std::string msg = "unknown " + std::string(what) + " '" + std::string(word) + "'";
  std::string best = nearest(word, candidates);
  if (best.empty()) return msg + " (valid: " + list + ")";
  if (!listAlways) return msg + " (did you mean '" + best + "'?)";
  return msg + " (did you mean '" + best + "'? valid: " + list + ")";
}

Result<std::string> readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    return makeError(path.string() + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path.string() + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return makeError(path.string() + ": read error");
  return ss.str();
}

Result<Json> parse(const std::string& text, const std::filesystem::path& file) {
  Json root;
  PositionedDomParser sax(root);
  try {
    Json::sax_parse(text, &sax, Json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
  } catch (const Json::exception& e) { // e.g. excessive sizes; no position available
    return makeError(file.string() + ": " + stripNlohmannPrefix(e.what()));
  }
  if (sax.failed) {
    LineColumn lc = lineColumnAt(text, sax.bytePosition == 0 ? 0 : sax.bytePosition - 1);
    return makeError(file.string() + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": " +
                     sax.message);
  }
  return root;
}

bool Document::fail(const std::string& path, const std::string& message) {
  if (!error_)
    error_ = Error{escapeControl((file_.empty() ? std::string("<text>") : file_.string()) + ": " + path +
                                 ": " + message)};
  return false;
}

bool Range::contains(double v) const {
  bool aboveMin = minOpen ? v > min : v >= min;
  bool belowMax = maxOpen ? v < max : v <= max;
  return aboveMin && belowMax;
}

std::string Range::describe() const {
  const bool hasMin = min > -1e299, hasMax = max < 1e299;
  if (hasMin && hasMax)
    return std::string("must be in ") + (minOpen ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) +
           (maxOpen ? ")" : "]");
  if (hasMin) return std::string("must be ") + (minOpen ? "> " : ">= ") + formatNumber(min);
  if (hasMax) return std::string("must be ") + (maxOpen ? "< " : "<= ") + formatNumber(max);
  return "must be a number";
}

std::string memberPath(const std::string& parent, std::string_view key) {
  if (isIdentifier(key)) return parent + "." + std::string(key);
  return parent + "[" + Json(std::string(key)).dump(-1, ' ', true, Json::error_handler_t::replace) + "]";
}

Value Value::at(size_t i) const {
  return Value(*doc_, (*json_)[i], path_ + "[" + std::to_string(i) + "]");
}

bool Value::expected(std::string_view what) const {
  return fail("expected " + std::string(what) + ", got " + json_->type_name());
}

bool Value::read(bool& out) const {
  if (!json_->is_boolean()) return expected("true or false");
  out = json_->get<bool>();
  return true;
}

bool Value::read(std::string& out) const {
  if (!json_->is_string()) return expected("a string");
  out = json_->get<std::string>();
  return true;
}

bool Value::read(float& out, const Range& range) const {
  if (!json_->is_number()) return expected("a number");
  double v = json_->get<double>();
  // Finite in double and in float: 1e39 parses but would become infinity.
  if (!std::isfinite(v) || std::fabs(v) > 3.4e38)
    return fail("must be a finite number (got " + formatNumber(v) + ")");
  if (!range.contains(v)) return fail(range.describe() + " (got " + formatNumber(v) + ")");
  out = static_cast<float>(v);
  return true;
}

bool Value::read(int& out, const Range& range) const {
  if (!json_->is_number()) return expected("an integer");
  double v = json_->get<double>();
  if (!std::isfinite(v) || v != std::floor(v)) return fail("expected an integer, got " + formatNumber(v));
  if (!range.contains(v)) return fail(range.describe() + " (got " + formatNumber(v) + ")");
  if (std::fabs(v) > 2147483647.0) return fail("integer out of range (got " + formatNumber(v) + ")");
  out = static_cast<int>(v);
  return true;
}

bool Value::read(uint32_t& out) const {
  if (!json_->is_number()) return expected("an integer");
  double v = json_->get<double>();
  if (!std::isfinite(v) || v != std::floor(v)) return fail("expected an integer, got " + formatNumber(v));
  if (v < 0 || v > 4294967295.0) return fail("must be in [0, 4294967295] (got " + formatNumber(v) + ")");
  out = static_cast<uint32_t>(v);
  return true;
}

bool Value::readFloats(float* out, size_t n, const Range& range) const {
  const std::string what = "an array of " + std::to_string(n) + " numbers";
  if (!json_->is_array()) return expected(what);
  if (json_->size() != n)
    return fail("expected " + what + ", got an array of " + std::to_string(json_->size()));
  for (size_t i = 0; i < n; ++i)
    if (!at(i).read(out[i], range)) return false;
  return true;
}

bool Value::readFloatsOrScalar(float* out, size_t n, const Range& range) const {
  if (json_->is_number()) {
    float v = 0.0f;
    if (!read(v, range)) return false;
    std::fill(out, out + n, v);
    return true;
  }
  if (!json_->is_array()) return expected("a number or an array of " + std::to_string(n) + " numbers");
  return readFloats(out, n, range);
}

bool Value::readName(const char* const* names, size_t count, size_t& index) const {
  std::string s;
  if (!read(s)) return false;
  for (size_t i = 0; i < count; ++i)
    if (s == names[i]) {
      index = i;
      return true;
    }
  return fail(unknownNameMessage("value", s, std::vector<std::string>(names, names + count), true));
}

std::optional<ObjectReader> ObjectReader::open(const Value& v, std::initializer_list<std::string_view> keys) {
  if (!v.isObject()) {
    v.expected("an object");
    return std::nullopt;
  }
  for (const auto& item : v.json().items()) {
    const std::string& key = item.key();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    v.fail(unknownNameMessage("key", key, std::vector<std::string>(keys.begin(), keys.end())));
    return std::nullopt;
  }
  return ObjectReader(v);
}

bool ObjectReader::has(std::string_view key) const {
  return value_.json().contains(key);
}

std::optional<Value> ObjectReader::get(std::string_view key) const {
  auto it = value_.json().find(key);
  if (it == value_.json().end()) return std::nullopt;
  return Value(value_.doc(), *it, memberPath(value_.path(), key));
}

std::optional<Value> ObjectReader::require(std::string_view key) const {
  auto v = get(key);
  if (!v) value_.fail("missing required key '" + std::string(key) + "'");
  return v;
}

bool ObjectReader::opt(std::string_view key, bool& out) const {
  auto v = get(key);
  return !v || v->read(out);
}
bool ObjectReader::opt(std::string_view key, std::string& out) const {
  auto v = get(key);
  return !v || v->read(out);
}
bool ObjectReader::opt(std::string_view key, float& out, const Range& range) const {
  auto v = get(key);
  return !v || v->read(out, range);
}
bool ObjectReader::opt(std::string_view key, int& out, const Range& range) const {
  auto v = get(key);
  return !v || v->read(out, range);
}
bool ObjectReader::optFloats(std::string_view key, float* out, size_t n, const Range& range) const {
  auto v = get(key);
  return !v || v->readFloats(out, n, range);
}
bool ObjectReader::optFloatsOrScalar(std::string_view key, float* out, size_t n, const Range& range) const {
  auto v = get(key);
  return !v || v->readFloatsOrScalar(out, n, range);
}

} // namespace rtr::scene::json
