#pragma once
// A minimal raw-Vulkan renderer of the fixed benchmark scene `spheres-N` (docs:
// /work/shared/bench/spheres.md). It shares no code with the engine on purpose: `rtr bench --compare-raw`
// times the engine against this "fastest straightforward" program (one command buffer recorded once, static
// state, no descriptors) and prints the ratio, so the engine's overhead is measured against the same work,
// not against a guess.
//
// Limits: one colour target, one queue, no swapchain; the instance and device are owned by this object.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rtr::rawbench {

enum class Variant {
  Instanced, // (I) one vkCmdDrawIndexed(2880, N*N); offsets in a per-instance vertex buffer (binding 1)
  Draws,     // (D) N*N vkCmdDrawIndexed(2880, 1), each preceded by vkCmdPushConstants of the offset
};

const char* variantName(Variant v); // "instanced" | "draws"

struct Config {
  int n = 16; // grid is n x n spheres
  Variant variant = Variant::Instanced;
  int samples = 1;                // 1 or 4 (4 = MSAA with a render-pass resolve attachment)
  int width = 1280, height = 720; // the spec fixes 1280 x 720; other sizes only change the aspect
  bool validate = false;          // VK_LAYER_KHRONOS_validation + synchronization validation
  std::string device;             // substring of the device name; empty = first non-CPU, else first
};

class RawSpheres {
public:
  // Creates instance, device, buffers (uploaded), targets, pipeline and the pre-recorded frame command
  // buffer. Returns nullptr and one line in *error on an expected failure (no device, no layer, an
  // unsupported format or sample count, a bad config). Unexpected Vulkan failures abort with file:line.
  static std::unique_ptr<RawSpheres> create(const Config& config, std::string* error);
  ~RawSpheres();
  RawSpheres(const RawSpheres&) = delete;
  RawSpheres& operator=(const RawSpheres&) = delete;

  // The timed unit: submits the pre-recorded command buffer and waits on its fence on the host.
  // Returns false with one line in *error if the submit or the wait fails (device lost, 60 s timeout).
  bool frame(std::string* error);

  // Not timed: copies the single-sample (resolved) colour target to the host, width*height*4 bytes of
  // sRGB-encoded RGBA8, rows top to bottom. Renders one frame first if none has been rendered yet.
  // Empty (and one line in *error if given) when a submit or wait fails.
  std::vector<uint8_t> readbackRGBA8(std::string* error = nullptr);

  const Config& config() const;
  const std::string& deviceName() const;
  // Validation warnings and errors seen by this object's debug messenger (0 when validate is false).
  int validationMessageCount() const;
  // Every validation message in the process so far, including those emitted while objects are destroyed.
  static int processValidationMessageCount();

  struct State;

private:
  explicit RawSpheres(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

} // namespace rtr::rawbench
