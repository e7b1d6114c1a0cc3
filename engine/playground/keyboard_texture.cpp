#include "playground/keyboard_texture.h"

#include <algorithm>
#include <utility>

namespace rtr::playground {
namespace {

// GLFW key code -> JavaScript keyCode (values of GLFW 3.3's glfw3.h, which are stable ABI).
const std::vector<std::pair<int, int>>& keyTable() {
  static const std::vector<std::pair<int, int>> table = [] {
    std::vector<std::pair<int, int>> t;
    for (int k = 65; k <= 90; ++k) t.push_back({k, k});           // GLFW_KEY_A..Z = 'A'..'Z' = keyCode
    for (int k = 48; k <= 57; ++k) t.push_back({k, k});           // GLFW_KEY_0..9
    for (int i = 0; i <= 9; ++i) t.push_back({320 + i, 96 + i});  // GLFW_KEY_KP_0..9 -> numpad 0..9
    for (int i = 0; i < 12; ++i) t.push_back({290 + i, 112 + i}); // GLFW_KEY_F1..F12
    const std::pair<int, int> named[] = {
        {32, 32},              // space
        {256, 27},             // escape
        {257, 13},             // enter
        {258, 9},              // tab
        {259, 8},              // backspace
        {260, 45},             // insert
        {261, 46},             // delete
        {262, 39},             // right
        {263, 37},             // left
        {264, 40},             // down
        {265, 38},             // up
        {266, 33},             // page up
        {267, 34},             // page down
        {268, 36},             // home
        {269, 35},             // end
        {280, 20},             // caps lock
        {340, 16},  {344, 16}, // left/right shift
        {341, 17},  {345, 17}, // left/right control
        {342, 18},  {346, 18}, // left/right alt
        {330, 110},            // keypad decimal
        {331, 111},            // keypad divide
        {332, 106},            // keypad multiply
        {333, 109},            // keypad subtract
        {334, 107},            // keypad add
        {335, 13},             // keypad enter
        {39, 222},             // apostrophe
        {44, 188},             // comma
        {45, 189},             // minus
        {46, 190},             // period
        {47, 191},             // slash
        {59, 186},             // semicolon
        {61, 187},             // equal
        {91, 219},             // left bracket
        {92, 220},             // backslash
        {93, 221},             // right bracket
        {96, 192},             // grave accent
    };
    t.insert(t.end(), std::begin(named), std::end(named));
    return t;
  }();
  return table;
}

} // namespace

int KeyboardTexture::jsKeyCode(int glfwKey) {
  for (const auto& [g, js] : keyTable())
    if (g == glfwKey) return js;
  return -1;
}

const std::vector<int>& KeyboardTexture::mappedGlfwKeys() {
  static const std::vector<int> keys = [] {
    std::vector<int> k;
    for (const auto& entry : keyTable()) k.push_back(entry.first);
    return k;
  }();
  return keys;
}

void KeyboardTexture::update(std::span<const int> held, std::span<const int> pressedThisFrame) {
  std::vector<int> h, p;
  for (int k : held) h.push_back(jsKeyCode(k));
  for (int k : pressedThisFrame) p.push_back(jsKeyCode(k));
  updateKeyCodes(h, p);
}

void KeyboardTexture::updateKeyCodes(std::span<const int> held, std::span<const int> pressedThisFrame) {
  std::array<uint8_t, kWidth * kHeight> next{};
  std::copy(texels_.begin() + 2 * kWidth, texels_.end(), next.begin() + 2 * kWidth); // toggles persist
  auto valid = [](int k) { return k >= 0 && k < kWidth; };
  for (int k : held)
    if (valid(k)) next[size_t(k)] = 255;
  for (int k : pressedThisFrame) {
    if (!valid(k) || next[size_t(kWidth + k)]) continue; // two GLFW keys with one keyCode press once
    next[size_t(kWidth + k)] = 255;
    next[size_t(2 * kWidth + k)] ^= 255;
  }
  if (next != texels_) {
    texels_ = next;
    ++generation_;
  }
}

void KeyboardTexture::reset() {
  if (std::all_of(texels_.begin(), texels_.end(), [](uint8_t v) { return v == 0; })) return;
  texels_.fill(0);
  ++generation_;
}

std::vector<uint8_t> KeyboardTexture::rgba() const {
  std::vector<uint8_t> bytes(size_t(kWidth) * kHeight * 4, 0);
  for (size_t i = 0; i < texels_.size(); ++i) {
    bytes[4 * i] = texels_[i];
    bytes[4 * i + 3] = 255;
  }
  return bytes;
}

TextureImage KeyboardTexture::image() const {
  TextureImage t;
  t.width = kWidth;
  t.height = kHeight;
  t.format = TexelFormat::RGBA8_UNORM;
  t.levels.push_back({kWidth, kHeight, rgba()});
  return t;
}

} // namespace rtr::playground
