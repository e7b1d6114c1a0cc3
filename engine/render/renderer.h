#pragma once
// Renderer facade: Scene + camera + options -> frames, on a chosen backend. Each built-in material is
// defined once (an effect) and implemented by both backends. A Renderer owns its device; create one and
// render many frames (tests do), or record a frame once and submit it many times (rtr bench).
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "scene/scene.h"

#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rtr::render {

enum class Backend : uint8_t { Vulkan, Cpu };

struct RendererOptions {
  Backend backend = Backend::Vulkan;
  std::string device;    // --device: substring of the device name, or an index; empty = default choice
  bool validate = false; // VK_LAYER_KHRONOS_validation + synchronization validation
  bool verbose = false;
  unsigned threads = 0; // --threads: CPU backend worker threads; 0 = one per core
};

struct FrameOptions {
  int width = 1280;
  int height = 720;
  int samples = 1; // 1 or 4 (lavapipe's counts)
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_SRGB;
  std::optional<glm::vec4> clear; // linear RGBA; default: scene's, else (0.02,0.02,0.025,1)
  std::optional<int> camera;      // index into scene.cameras; none = scene's first or framing
  bool drawPerObject = false;     // bench "draws" variant: never merge objects into instanced draws
};

struct DeviceInfo {
  std::string deviceName; // VkPhysicalDeviceProperties::deviceName
  std::string driverName; // VkPhysicalDeviceDriverProperties::driverName
  std::string driverInfo; // ::driverInfo (Mesa version)
  std::string apiVersion; // "1.3.230"
  int maxImageDimension2D = 0;
  std::vector<int> sampleCounts; // colour+depth framebuffer sample counts offered
};

// A frame recorded once: submit() runs it and waits (the bench's "frame"); readback() copies the result.
// A RecordedFrame uses its Renderer's device: destroy it before the Renderer.
class RecordedFrame {
public:
  virtual ~RecordedFrame() = default;
  virtual Result<void> submit() = 0;
  virtual Result<Image> readback() = 0;
};

class Renderer {
public:
  virtual ~Renderer() = default;
  static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);

  virtual const DeviceInfo& device() const = 0;
  virtual Result<std::unique_ptr<RecordedFrame>> record(const scene::Scene& scene,
                                                        const FrameOptions& frame) = 0;
  Result<Image> render(const scene::Scene& scene, const FrameOptions& frame);

  // Validation messages seen so far (errors and warnings); a non-empty list is a failure.
  virtual std::vector<std::string> validationMessages() const = 0;
};

} // namespace rtr::render
