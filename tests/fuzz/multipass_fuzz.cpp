// Multipass JSON (playground/multipass_desc.h) through playground::buildProgram, as `rtr play program.json`
// builds it: the description, then (when it is valid) every pass compiled and the channel images decoded.
// The input is program.json in the harness's temp dir, beside valid files it may name: image.glsl,
// a.glsl, common.glsl, tex.png (2x2) and cube/ (six 1x1 faces), so inputs get past "no such file" to the
// compile and texture paths. Contract: ProgramBuild::error is "" or one non-empty line.
#include "fuzz_support.h"
#include "playground/program_load.h"

#include <filesystem>
#include <string>

using namespace rtr;

namespace {

// A 2x2 greyscale PNG (black, white / white, black), generated once with Python's zlib.
const uint8_t kPng2x2[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                           0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x00, 0x00, 0x00,
                           0x00, 0x57, 0xdd, 0x52, 0xf8, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
                           0xda, 0x63, 0x60, 0xf8, 0x0f, 0x84, 0x00, 0x06, 0x00, 0x01, 0xff, 0xad, 0x2c, 0x37,
                           0x25, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::writeInput("image.glsl", "void mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p); }\n");
  fuzz::writeInput("a.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(f(p.x)); }\n");
  fuzz::writeInput("common.glsl", "float f(float x) { return x * 0.5; }\n");
  fuzz::writeInput("tex.png", kPng2x2, sizeof kPng2x2);
  std::filesystem::create_directories(fuzz::tempDir() / "cube");
  for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"})
    fuzz::writeInput(std::string("cube/") + face + ".png", kPng2x2, sizeof kPng2x2);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::writeInput("program.json", data, size);
  const std::string noChannels[4];
  const playground::ProgramBuild build =
      playground::buildProgram(path, playground::PlayMode::Multipass, noChannels);
  if (!build.error.empty()) fuzz::checkOneLine(build.error, "buildProgram");
  for (const auto& pass : build.compiled.passes)
    if (pass)
      for (const auto& d : pass->compilation.errors) fuzz::checkOneLine(d.message, "buildProgram pass error");
  return 0;
}
