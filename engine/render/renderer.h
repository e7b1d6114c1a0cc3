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

namespace rtr::vk {
class Context;
}

namespace rtr::render {

enum class Backend : uint8_t { Vulkan, Cpu };

struct RendererOptions {
  Backend backend = Backend::Vulkan;
  std::string device;    // --device: substring of the device name, or an index; empty = default choice
  bool validate = false; // VK_LAYER_KHRONOS_validation + synchronization validation
  bool verbose = false;
  unsigned threads = 0; // --threads: CPU backend worker threads; 0 = one per core
  // Vulkan backend: render on this device instead of creating one (the viewer's, which also presents).
  // Non-owning; it must outlive the Renderer. `device` and `validate` are then the context's business.
  vk::Context* context = nullptr;
};

// The merger's blend equation forced on every draw (the viewer's "blend preset" toggle, note §5.7).
enum class BlendPreset : uint8_t { Off, Over, PremultipliedOver, Additive };

// Pipeline state forced on every draw after the material's own rules (the viewer's toggles); an empty
// field leaves the effect's state alone. Both backends apply them (they share planFrame).
struct StateOverrides {
  std::optional<gfx::CullMode> cull;
  std::optional<gfx::PolygonMode> polygon; // line/point need fillModeNonSolid (lavapipe has it)
  std::optional<bool> depthTest;           // false: no depth test and no depth writes
  std::optional<BlendPreset> blend;
  bool any() const { return cull || polygon || depthTest || blend; }
};

struct FrameOptions {
  int width = 1280;
  int height = 720;
  int samples = 1; // 1 or 4 (lavapipe's counts)
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_SRGB;
  std::optional<glm::vec4> clear; // linear RGBA; default: scene's, else (0.02,0.02,0.025,1)
  std::optional<int> camera;      // index into scene.cameras; none = scene's first or framing
  bool drawPerObject = false;     // bench "draws" variant: never merge objects into instanced draws
  StateOverrides overrides;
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
// A RecordedFrame uses its Renderer's device and (CPU backend) reads the scene at each submit: destroy it
// before the Renderer, and keep the scene alive and unchanged while it exists.
class RecordedFrame {
public:
  virtual ~RecordedFrame() = default;
  virtual Result<void> submit() = 0;
  virtual Result<Image> readback() = 0;
  // GPU time of the last submit() between timestamps at its start and end, where the queue has
  // timestamps (lavapipe does); none on the CPU backend or before the first submit.
  virtual std::optional<double> gpuMilliseconds() const { return std::nullopt; }
};

class Renderer {
public:
  virtual ~Renderer() = default;
  static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);

  virtual const DeviceInfo& device() const = 0;
  virtual Result<std::unique_ptr<RecordedFrame>> record(const scene::Scene& scene,
                                                        const FrameOptions& frame) = 0;
  Result<Image> render(const scene::Scene& scene, const FrameOptions& frame);

  // Forget loaded effect files and the pipelines built from them, so the next record() reads the effect
  // JSON and its shaders again (the playground's hot reload). Built-in effects are unaffected.
  virtual void reloadEffects() = 0;

  // Validation messages seen so far (errors and warnings); a non-empty list is a failure.
  virtual std::vector<std::string> validationMessages() const = 0;
};

} // namespace rtr::render
