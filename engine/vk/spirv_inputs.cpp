#include "vk/spirv_inputs.h"

#include <map>

namespace rtr::vk {
namespace {

constexpr uint32_t kOpTypeMatrix = 24, kOpTypeArray = 28, kOpTypePointer = 32, kOpConstant = 43;
constexpr uint32_t kOpDecorate = 71, kOpVariable = 59;
constexpr uint32_t kDecorationLocation = 30, kStorageInput = 1;

struct Module {
  std::map<uint32_t, uint32_t> location;                   // variable id -> Location
  std::map<uint32_t, uint32_t> inputType;                  // Input variable id -> its pointer type id
  std::map<uint32_t, uint32_t> pointee;                    // pointer type id -> pointee type id
  std::map<uint32_t, uint32_t> matrixCols;                 // matrix type id -> column count
  std::map<uint32_t, std::pair<uint32_t, uint32_t>> array; // array type id -> (element type, length id)
  std::map<uint32_t, uint32_t> constant;                   // 32-bit integer constant id -> value
};

// Locations a variable of `type` occupies: one per column of a matrix, times the length of an array.
// Limits: 64-bit vectors (dvec3/dvec4, two locations each) count as one; vertex inputs here are 32-bit.
uint32_t locationCount(const Module& m, uint32_t type, int depth = 0) {
  if (depth > 8) return 1; // malformed nesting: do not recurse forever
  if (auto it = m.matrixCols.find(type); it != m.matrixCols.end()) return it->second;
  if (auto it = m.array.find(type); it != m.array.end()) {
    auto len = m.constant.find(it->second.second);
    const uint32_t n = len == m.constant.end() ? 1 : std::min<uint32_t>(len->second, 64);
    return n * locationCount(m, it->second.first, depth + 1);
  }
  return 1;
}

} // namespace

std::set<uint32_t> spirvInputLocations(std::span<const uint32_t> words) {
  Module m;
  for (size_t i = 5; i < words.size();) { // the header is 5 words
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffff;
    if (count == 0 || i + count > words.size()) break; // malformed: stop, never read past the end
    const uint32_t* w = &words[i];
    if (op == kOpDecorate && count >= 4 && w[2] == kDecorationLocation) m.location[w[1]] = w[3];
    if (op == kOpVariable && count >= 4 && w[3] == kStorageInput) m.inputType[w[2]] = w[1];
    if (op == kOpTypePointer && count >= 4) m.pointee[w[1]] = w[3];
    if (op == kOpTypeMatrix && count >= 4) m.matrixCols[w[1]] = w[3];
    if (op == kOpTypeArray && count >= 4) m.array[w[1]] = {w[2], w[3]};
    if (op == kOpConstant && count == 4) m.constant[w[2]] = w[3];
    i += count;
  }
  std::set<uint32_t> out;
  for (const auto& [id, pointerType] : m.inputType) {
    auto loc = m.location.find(id);
    if (loc == m.location.end()) continue; // a built-in
    auto type = m.pointee.find(pointerType);
    const uint32_t n = type == m.pointee.end() ? 1 : locationCount(m, type->second);
    for (uint32_t k = 0; k < n; ++k) out.insert(loc->second + k);
  }
  return out;
}

} // namespace rtr::vk
