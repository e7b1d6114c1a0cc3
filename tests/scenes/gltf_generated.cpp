#include "gltf_generated.h"

#include <algorithm>
#include <cstring>
#include <glm/common.hpp>

namespace rtr::test::gltfgen {

namespace {

// Appends the raw bytes of `values` at the next 4-byte boundary (glTF requires it for floats); returns the
// offset.
template <class T>
size_t append(std::vector<uint8_t>& bytes, const std::vector<T>& values) {
  const size_t offset = (bytes.size() + 3) / 4 * 4;
  bytes.resize(offset + values.size() * sizeof(T), 0);
  if (!values.empty()) std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
  return offset;
}

} // namespace

int GltfFile::addMesh(const std::vector<glm::vec3>& positions, const std::vector<uint16_t>& indices,
                      int material, int mode) {
  std::vector<float> flat;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : positions) {
    flat.insert(flat.end(), {p.x, p.y, p.z});
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const size_t indexAt = append(bytes_, indices);
  const size_t indexBytes = indices.size() * sizeof(uint16_t);
  const size_t positionAt = append(bytes_, flat);
  const int indexView = int(views_.size());
  views_.push_back({{"buffer", 0}, {"byteOffset", indexAt}, {"byteLength", indexBytes}});
  views_.push_back({{"buffer", 0}, {"byteOffset", positionAt}, {"byteLength", flat.size() * 4}});
  const int indexAccessor = int(accessors_.size());
  accessors_.push_back(
      {{"bufferView", indexView}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}});
  accessors_.push_back({{"bufferView", indexView + 1},
                        {"componentType", 5126},
                        {"count", positions.size()},
                        {"type", "VEC3"},
                        {"min", {lo.x, lo.y, lo.z}},
                        {"max", {hi.x, hi.y, hi.z}}});
  json primitive = {{"attributes", {{"POSITION", indexAccessor + 1}}}, {"indices", indexAccessor}};
  if (material >= 0) primitive["material"] = material;
  if (mode != 4) primitive["mode"] = mode;
  meshes_.push_back({{"primitives", json::array({primitive})}});
  return int(meshes_.size()) - 1;
}

int GltfFile::addMaterial(const json& material) {
  materials_.push_back(material);
  return int(materials_.size()) - 1;
}

int GltfFile::addNode(const json& node) {
  nodes_.push_back(node);
  return int(nodes_.size()) - 1;
}

int GltfFile::addCamera(const json& camera) {
  cameras_.push_back(camera);
  return int(cameras_.size()) - 1;
}

void GltfFile::addAnimation(int node, const std::string& path, const std::vector<float>& times,
                            const std::vector<float>& values, const std::string& interpolation) {
  const size_t timesAt = append(bytes_, times), valuesAt = append(bytes_, values);
  const int view = int(views_.size()), accessor = int(accessors_.size());
  views_.push_back({{"buffer", 0}, {"byteOffset", timesAt}, {"byteLength", times.size() * 4}});
  views_.push_back({{"buffer", 0}, {"byteOffset", valuesAt}, {"byteLength", values.size() * 4}});
  const float t0 = times.empty() ? 0.0f : times.front(), t1 = times.empty() ? 0.0f : times.back();
  accessors_.push_back({{"bufferView", view},
                        {"componentType", 5126},
                        {"count", times.size()},
                        {"type", "SCALAR"},
                        {"min", {t0}},
                        {"max", {t1}}});
  const size_t components = path == "rotation" ? 4 : 3;
  accessors_.push_back({{"bufferView", view + 1},
                        {"componentType", 5126},
                        {"count", values.size() / components},
                        {"type", components == 4 ? "VEC4" : "VEC3"}});
  animations_.push_back(
      {{"samplers",
        json::array({{{"input", accessor}, {"output", accessor + 1}, {"interpolation", interpolation}}})},
       {"channels", json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}})}});
}

json GltfFile::withoutBuffer() const {
  json j = {{"asset", {{"version", "2.0"}}}, {"scene", 0},           {"nodes", nodes_}, {"meshes", meshes_},
            {"accessors", accessors_},       {"bufferViews", views_}};
  if (!materials_.empty()) j["materials"] = materials_;
  if (!cameras_.empty()) j["cameras"] = cameras_;
  if (!animations_.empty()) j["animations"] = animations_;
  std::vector<bool> isChild(nodes_.size(), false);
  for (const auto& n : nodes_)
    if (n.contains("children"))
      for (const auto& c : n["children"]) isChild[c.get<size_t>()] = true;
  json roots = json::array();
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (!isChild[i]) roots.push_back(i);
  j["scenes"] = json::array({{{"nodes", roots}}});
  bool unlit = false;
  for (const auto& m : materials_)
    unlit |= m.contains("extensions") && m["extensions"].contains("KHR_materials_unlit");
  if (unlit) j["extensionsUsed"] = {"KHR_materials_unlit"};
  return j;
}

json GltfFile::toJson() const {
  json j = withoutBuffer();
  j["buffers"] = json::array({{{"byteLength", bytes_.size()}, {"uri", gltftest::dataUri(bytes_)}}});
  return j;
}

std::vector<uint8_t> GltfFile::toGlb() const {
  json j = withoutBuffer();
  j["buffers"] = json::array({{{"byteLength", bytes_.size()}}});
  return gltftest::makeGlb(j, bytes_);
}

std::filesystem::path GltfFile::write(const std::string& name) const {
  const auto path = gltftest::testDir() / name;
  if (path.extension() == ".glb") return gltftest::writeBytes(path, toGlb());
  return gltftest::writeText(path, toJson().dump());
}

json unlitMaterial(const glm::vec4& color, const std::string& alphaMode, bool doubleSided) {
  return {{"pbrMetallicRoughness", {{"baseColorFactor", {color.r, color.g, color.b, color.a}}}},
          {"alphaMode", alphaMode},
          {"doubleSided", doubleSided},
          {"extensions", {{"KHR_materials_unlit", json::object()}}}};
}

Quad quadXY(float x0, float y0, float x1, float y1, float z, bool frontToPlusZ) {
  Quad q;
  q.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  q.indices =
      frontToPlusZ ? std::vector<uint16_t>{0, 1, 2, 0, 2, 3} : std::vector<uint16_t>{0, 2, 1, 0, 3, 2};
  return q;
}

glm::vec2 projectPerspective(const glm::vec3& view, float yfov, int width, int height) {
  const float aspect = float(width) / float(height);
  const float g = 1.0f / std::tan(0.5f * yfov);
  const float depth = -view.z; // distance in front of the eye
  const float xNdc = g / aspect * view.x / depth;
  const float yNdcUp = g * view.y / depth; // +1 at the top of the picture
  return {0.5f * (xNdc + 1.0f) * float(width), 0.5f * (1.0f - yNdcUp) * float(height)};
}

float srgbEncode(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

double srgbByte(float linear) {
  return double(srgbEncode(linear)) * 255.0;
}

bool isBackground(const Image& image, int x, int y, const Rgba8& background) {
  for (int c = 0; c < 4; ++c)
    if (image.u8[image.index(x, y, c)] != background[size_t(c)]) return false;
  return true;
}

float insideDistance(const std::vector<glm::vec2>& polygon, const glm::vec2& p) {
  // The signed area gives the winding, so that the edge distances are positive inside for either.
  float area = 0.0f;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    area += a.x * b.y - b.x * a.y;
  }
  const float sign = area >= 0.0f ? 1.0f : -1.0f;
  float inside = 1e30f;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 a = polygon[i], e = polygon[(i + 1) % polygon.size()] - a;
    inside =
        std::min(inside, sign * (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / std::sqrt(e.x * e.x + e.y * e.y));
  }
  return inside;
}

CoverageCheck checkCoverage(const Image& image, const std::vector<glm::vec2>& polygon,
                            const Rgba8& background, float margin) {
  CoverageCheck r;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float inside = insideDistance(polygon, {float(x) + 0.5f, float(y) + 0.5f});
      const bool bg = isBackground(image, x, y, background);
      if (inside > margin) {
        ++r.inside;
        r.insideBackground += bg;
      } else if (inside < -margin) {
        ++r.outside;
        r.outsideDrawn += !bg;
      }
    }
  return r;
}

ColourError colourError(const Image& image, const glm::vec3& linear, const std::vector<glm::vec2>& polygon) {
  ColourError e;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (!polygon.empty() && insideDistance(polygon, {float(x) + 0.5f, float(y) + 0.5f}) <= 1.0f) continue;
      ++e.pixels;
      for (int c = 0; c < 3; ++c)
        e.maxError =
            std::max(e.maxError, std::abs(double(image.u8[image.index(x, y, c)]) - srgbByte(linear[c])));
    }
  return e;
}

} // namespace rtr::test::gltfgen
