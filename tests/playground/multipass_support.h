#pragma once
// Shared by the multipass tests: a program written into a scratch folder (files + multipass JSON),
// compiled, its channels loaded and run headless on the suite's validating context.
#include "playground/multipass_compile.h"
#include "playground_support.h"

#include <map>
#include <string>

namespace rtr::test {

class MultipassVkTest : public PlaygroundVkTest {
protected:
  // Writes `files` (name -> text) into `dir`, loads dir/`json` (or the directory itself when `json` is
  // empty), compiles and creates the program in a RGBA16_SFLOAT target; a failure is a test failure
  // (nullptr).
  static std::unique_ptr<playground::Multipass> build(const std::filesystem::path& dir,
                                                      const std::map<std::string, std::string>& files,
                                                      const std::string& json, int width, int height);
  // Renders `frames` frames (iFrame 0..frames-1, iTime = i/60) and returns the last.
  static Image run(playground::Multipass& program, int frames);
};

// A w x h 8-bit PNG, texels row by row from the top, alpha 255.
void writePng(const std::filesystem::path& path, const std::vector<std::array<uint8_t, 3>>& texels, int w,
              int h);

} // namespace rtr::test
