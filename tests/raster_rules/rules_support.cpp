#include "rules_support.h"

#include <sstream>

namespace rtr::rules {

std::string backendName(Which w) {
  return w == Which::Vulkan ? "vulkan" : "reference";
}

Image renderOn(Which which, const DrawRequest& request) {
  std::string error;
  Backend* b = which == Which::Vulkan ? vulkanBackend(error) : referenceBackend(error);
  if (!b) {
    ADD_FAILURE() << backendName(which) << " backend unavailable: " << error;
    return {};
  }
  auto r = b->draw(request);
  if (!r) {
    ADD_FAILURE() << backendName(which) << " draw failed: " << r.error().message;
    return {};
  }
  EXPECT_TRUE(r->messages.empty()) << r->messages.size()
                                   << " validation message(s), first: " << r->messages.front();
  return std::move(r->image);
}

Image RulesTest::render(const DrawRequest& request) {
  return renderOn(GetParam(), request);
}

DrawRequest makeRequest(uint32_t w, uint32_t h, Blend blend, uint32_t samples) {
  DrawRequest r;
  r.width = w;
  r.height = h;
  r.clearColor = glm::vec4(0.0f);
  r.desc.targets.color[0] = gfx::ColorFormat::RGBA8_UNORM;
  r.desc.targets.depth = gfx::DepthFormat::None;
  r.desc.multisample.samples = uint8_t(samples);
  auto& t = r.desc.blend.targets[0];
  if (blend == Blend::Additive) {
    t.enable = true;
    t.srcColor = t.dstColor = t.srcAlpha = t.dstAlpha = gfx::BlendFactor::One;
  } else if (blend == Blend::Half) {
    t.enable = true;
    t.srcColor = t.srcAlpha = gfx::BlendFactor::SrcAlpha;
    t.dstColor = t.dstAlpha = gfx::BlendFactor::OneMinusSrcAlpha;
  }
  return r;
}

glm::vec4 clipAt(const DrawRequest& r, double fx, double fy, float z, float w) {
  const float xn = float(fx * 2.0 / double(r.width) - 1.0), yn = float(fy * 2.0 / double(r.height) - 1.0);
  return glm::vec4(xn * w, yn * w, z * w, w);
}

void addTriangle(DrawRequest& r, std::array<glm::dvec2, 3> fb, glm::vec4 color, float z) {
  for (const auto& p : fb) r.vertices.push_back({clipAt(r, p.x, p.y, z), color});
}

namespace {

std::string report(size_t bad, const std::ostringstream& first) {
  if (bad == 0) return {};
  return std::to_string(bad) + " pixel(s) differ, first:" + first.str();
}

} // namespace

std::string compareChannel(const Image& im, int c, const std::function<int(uint32_t, uint32_t)>& expected) {
  if (im.empty() || im.type != PixelType::U8) return "no 8-bit image to compare";
  size_t bad = 0;
  std::ostringstream first;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const int want = expected(uint32_t(x), uint32_t(y)), got = im.u8[im.index(x, y, c)];
      if (want != got && ++bad <= 12)
        first << " (" << x << "," << y << ") expected " << want << " got " << got << ";";
    }
  return report(bad, first);
}

std::string compareImages(const Image& a, const Image& b) {
  if (a.empty() || b.empty() || a.width != b.width || a.height != b.height || a.type != b.type ||
      a.type != PixelType::U8)
    return "images missing or of different shape";
  size_t bad = 0;
  std::ostringstream first;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 4; ++c)
        if (a.u8[a.index(x, y, c)] != b.u8[b.index(x, y, c)]) {
          if (++bad <= 12)
            first << " (" << x << "," << y << ") channel " << c << ": " << int(a.u8[a.index(x, y, c)])
                  << " vs " << int(b.u8[b.index(x, y, c)]) << ";";
          break;
        }
  return report(bad, first);
}

int coveredSamples(const CoverageCounts& c, uint32_t x, uint32_t y) {
  int k = 0;
  for (uint32_t s = 0; s < c.samples; ++s) k += c.at(x, y, s) > 0;
  return k;
}

int resolvedLevel(int k, int samples) {
  return (k * 255 * 2 + samples) / (2 * samples);
}

} // namespace rtr::rules
