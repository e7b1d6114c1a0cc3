#include "vk/spirv_inputs.h"

#include <map>

namespace rtr::vk {

std::set<uint32_t> spirvInputLocations(std::span<const uint32_t> words) {
  constexpr uint32_t kOpDecorate = 71, kOpVariable = 59;
  constexpr uint32_t kDecorationLocation = 30, kStorageInput = 1;
  std::map<uint32_t, uint32_t> locationOf; // result id -> location
  std::set<uint32_t> inputs;               // result ids of Input variables
  for (size_t i = 5; i < words.size();) {  // the header is 5 words
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffff;
    if (count == 0 || i + count > words.size()) break; // malformed: stop, never read past the end
    if (op == kOpDecorate && count >= 4 && words[i + 2] == kDecorationLocation) locationOf[words[i + 1]] = words[i + 3];
    if (op == kOpVariable && count >= 4 && words[i + 3] == kStorageInput) inputs.insert(words[i + 2]);
    i += count;
  }
  std::set<uint32_t> out;
  for (uint32_t id : inputs)
    if (auto it = locationOf.find(id); it != locationOf.end()) out.insert(it->second);
  return out;
}

} // namespace rtr::vk
