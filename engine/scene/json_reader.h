#pragma once
// A small reader over nlohmann::json shared by rtr's JSON formats (scene files, effect files). It keeps the
// JSON path of every value ($.objects[2].transform.rotate) so that each content error can say where it is,
// and it turns every mistake into one line:
//   syntax:   "file:line:column: message"            (line/column computed from nlohmann's byte offset)
//   content:  "file: $.objects[0]: unknown key 'matrial' (did you mean 'material'?)"
//             "file: $.camera.near: expected a number, got string"
//             "file: $.objects[1].mesh.radius: must be > 0 (got -1)"
// The first error wins: later failures are ignored, so callers may chain reads with && and stop early.
// Limits: duplicate keys are not detected (nlohmann keeps the last one).
#include "core/result.h"
#include "gfx/pipeline_desc.h"

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rtr::scene::json {

using Json = nlohmann::ordered_json; // keeps the file's key order (materials keep theirs)

// 1-based line and column of the byte at `offset` (0-based) in `text`; offsets past the end give the
// position just after the last character.
struct LineColumn {
  size_t line = 1;
  size_t column = 1;
};
LineColumn lineColumnAt(std::string_view text, size_t offset);

// Edit distance: insertions, deletions, substitutions and swaps of neighbours, each costing 1 (bytes, not
// code points).
size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is close enough to be a plausible typo, else empty.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates);

// "unknown key 'x' (did you mean 'y'?)", or "(valid: a, b, c)" when nothing is close; with listAlways the
// valid names follow the suggestion too (used for enum values, whose list is short and informative).
std::string unknownNameMessage(std::string_view what, std::string_view word,
                               const std::vector<std::string>& candidates, bool listAlways = false);

// Reads a whole file; "path: cannot open file" on failure.
Result<std::string> readTextFile(const std::filesystem::path& path);

// Parses JSON text (// and /* */ comments allowed). Syntax errors: "file:line:column: message".
Result<Json> parse(const std::string& text, const std::filesystem::path& file);

// The file a document came from and the first error found in it.
class Document {
public:
  explicit Document(std::filesystem::path file) : file_(std::move(file)) {}
  const std::filesystem::path& file() const { return file_; }
  bool failed() const { return error_.has_value(); }
  // Records "file: path: message" unless an error is already recorded. Always returns false.
  bool fail(const std::string& path, const std::string& message);
  Error error() const { return error_.value_or(Error{"internal error: no error recorded"}); }

private:
  std::filesystem::path file_;
  std::optional<Error> error_;
};

// Range checks for numbers; the message says what was expected ("must be > 0").
struct Range {
  double min = -1e300, max = 1e300;
  bool minOpen = false, maxOpen = false; // open: the bound itself is excluded
  bool contains(double v) const;
  std::string describe() const;
};
inline Range anyNumber() {
  return {};
}
inline Range positive() {
  return {0.0, 1e300, true, false};
}
inline Range nonNegative() {
  return {0.0, 1e300, false, false};
}
inline Range atLeast(double m) {
  return {m, 1e300, false, false};
}
inline Range closed(double a, double b) {
  return {a, b, false, false};
}
inline Range open(double a, double b) {
  return {a, b, true, true};
}

// One value of a document together with its JSON path. Cheap to copy; refers into the parsed tree.
class Value {
public:
  Value(Document& doc, const Json& json, std::string path)
      : doc_(&doc), json_(&json), path_(std::move(path)) {}
  Document& doc() const { return *doc_; }
  const Json& json() const { return *json_; }
  const std::string& path() const { return path_; }
  bool fail(const std::string& message) const { return doc_->fail(path_, message); }

  bool isNumber() const { return json_->is_number(); }
  bool isString() const { return json_->is_string(); }
  bool isArray() const { return json_->is_array(); }
  bool isObject() const { return json_->is_object(); }
  size_t size() const { return json_->is_array() ? json_->size() : 0; }
  Value at(size_t i) const; // array element i (i < size())
  // Records "expected <what>, got <type>" and returns false.
  bool expected(std::string_view what) const;

  bool read(bool& out) const;
  bool read(std::string& out) const;
  bool read(float& out, const Range& range = {}) const; // finite, converted to float
  bool read(int& out, const Range& range = {}) const;   // integral value (3 or 3.0)
  bool read(uint32_t& out) const;                       // integral value in [0, 2^32)
  // An array of exactly n numbers, each in range.
  bool readFloats(float* out, size_t n, const Range& range = {}) const;
  // A number (broadcast to all n) or an array of exactly n numbers.
  bool readFloatsOrScalar(float* out, size_t n, const Range& range = {}) const;
  // A string from `names`; unknown names list the valid ones (and the nearest).
  bool readName(const char* const* names, size_t count, size_t& index) const;
  template <class E>
  bool readEnum(E& out) const; // names from gfx::EnumNames<E>
  bool isValid() const { return !doc_->failed(); }

private:
  Document* doc_;
  const Json* json_;
  std::string path_;
};

// A JSON object whose keys are checked against a fixed list when it is opened: an unknown key is an error
// that names the nearest valid key. All opt* readers leave `out` unchanged when the key is absent.
class ObjectReader {
public:
  // Fails (records an error) when `v` is not an object or has a key outside `keys`.
  static std::optional<ObjectReader> open(const Value& v, std::initializer_list<std::string_view> keys);
  const Value& value() const { return value_; }
  bool fail(const std::string& message) const { return value_.fail(message); }

  bool has(std::string_view key) const;
  std::optional<Value> get(std::string_view key) const;
  std::optional<Value> require(std::string_view key) const; // absent: "missing required key 'k'"

  bool opt(std::string_view key, bool& out) const;
  bool opt(std::string_view key, std::string& out) const;
  bool opt(std::string_view key, float& out, const Range& range = {}) const;
  bool opt(std::string_view key, int& out, const Range& range = {}) const;
  bool optFloats(std::string_view key, float* out, size_t n, const Range& range = {}) const;
  bool optFloatsOrScalar(std::string_view key, float* out, size_t n, const Range& range = {}) const;
  template <class E>
  bool optEnum(std::string_view key, E& out) const {
    auto v = get(key);
    return !v || v->readEnum(out);
  }

private:
  explicit ObjectReader(Value v) : value_(std::move(v)) {}
  Value value_;
};

// Path of a member: "$.a" + "b" -> "$.a.b"; keys that are not identifiers use ["..."].
std::string memberPath(const std::string& parent, std::string_view key);

template <class E>
bool Value::readEnum(E& out) const {
  size_t index = 0;
  if (!readName(gfx::EnumNames<E>::values, std::size(gfx::EnumNames<E>::values), index)) return false;
  out = E(index);
  return true;
}
} // namespace rtr::scene::json
