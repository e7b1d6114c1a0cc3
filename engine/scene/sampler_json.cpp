// The "sampler" object of scene files (see sampler_json.h).
#include "scene/sampler_json.h"

#include <sstream>
#include <string>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

std::string number(float v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

// Border names of the scene format: the float border colours (integer ones are for integer formats).
const char* const kBorderNames[] = {"transparent-black", "opaque-black", "opaque-white"};
constexpr gfx::BorderColor kBorderColors[] = {gfx::BorderColor::FloatTransparentBlack,
                                              gfx::BorderColor::FloatOpaqueBlack,
                                              gfx::BorderColor::FloatOpaqueWhite};

bool readWrap(const Value& v, gfx::SamplerDesc& s) {
  gfx::AddressMode* axes[3] = {&s.addressU, &s.addressV, &s.addressW};
  if (v.isString()) {
    gfx::AddressMode m = s.addressU;
    if (!v.readEnum(m)) return false;
    s.addressU = s.addressV = s.addressW = m;
    return true;
  }
  if (!v.isArray() || (v.size() != 2 && v.size() != 3))
    return v.isArray() ? v.fail("expected 2 or 3 address modes ([u, v] or [u, v, w]), got " +
                                std::to_string(v.size()))
                       : v.expected("an address mode or an array of 2 or 3 of them");
  for (size_t i = 0; i < v.size(); ++i)
    if (!v.at(i).readEnum(*axes[i])) return false;
  return true;
}

bool readBorder(const Value& v, gfx::SamplerDesc& s) {
  if (v.isArray()) {
    if (!v.readFloats(s.customBorderColor, 4, json::closed(0.0, 1.0))) return false;
    s.borderColor = gfx::BorderColor::FloatCustom;
    return true;
  }
  size_t i = 0;
  if (!v.isString()) return v.expected("a border colour name or [r, g, b, a]");
  if (!v.readName(kBorderNames, std::size(kBorderNames), i)) return false;
  s.borderColor = kBorderColors[i];
  return true;
}

// Vulkan's VUIDs for unnormalizedCoordinates (VkSamplerCreateInfo, 01072..01077).
bool checkUnnormalized(const ObjectReader& o, const gfx::SamplerDesc& s) {
  auto bad = [&](const std::string& why) {
    return o.get("unnormalized_coordinates")->fail("unnormalized coordinates need " + why);
  };
  if (s.magFilter != s.minFilter) return bad("the same \"mag\" and \"min\" filter");
  if (s.mipmapMode != gfx::MipmapMode::Nearest) return bad("\"mipmap\": \"nearest\"");
  if (s.minLod != 0.0f || s.maxLod != 0.0f) return bad("\"min_lod\": 0 and \"max_lod\": 0");
  for (gfx::AddressMode m : {s.addressU, s.addressV})
    if (m != gfx::AddressMode::ClampToEdge && m != gfx::AddressMode::ClampToBorder)
      return bad("\"wrap\" clamp-to-edge or clamp-to-border on u and v");
  if (s.anisotropy) return bad("\"anisotropy\": 1");
  if (s.compare) return bad("no \"compare\"");
  return true;
}

} // namespace

bool readSampler(const Value& v, gfx::SamplerDesc& s) {
  auto o = ObjectReader::open(v, {"mag", "min", "mipmap", "wrap", "border", "lod_bias", "min_lod", "max_lod",
                                  "anisotropy", "compare", "unnormalized_coordinates"});
  if (!o) return false;
  if (!o->optEnum("mag", s.magFilter) || !o->optEnum("min", s.minFilter)) return false;
  if (auto m = o->get("mipmap")) {
    static const char* const names[] = {"nearest", "linear", "none"};
    size_t i = 0;
    if (!m->readName(names, std::size(names), i)) return false;
    if (i == 2) {
      if (o->has("max_lod"))
        return o->get("max_lod")->fail("\"mipmap\": \"none\" sets max_lod to 0.25; do not give both");
      s.mipmapMode = gfx::MipmapMode::Nearest;
      s.maxLod = 0.25f;
    } else {
      s.mipmapMode = gfx::MipmapMode(i);
    }
  }
  if (auto w = o->get("wrap"); w && !readWrap(*w, s)) return false;
  if (auto b = o->get("border"); b && !readBorder(*b, s)) return false;
  if (!o->opt("lod_bias", s.mipLodBias, json::closed(-16.0, 16.0)) ||
      !o->opt("min_lod", s.minLod, json::nonNegative()) || !o->opt("max_lod", s.maxLod, json::nonNegative()))
    return false;
  if (s.maxLod < s.minLod)
    return (o->has("max_lod") ? *o->get("max_lod") : *o->get("min_lod"))
        .fail("max_lod (" + number(s.maxLod) + ") must be >= min_lod (" + number(s.minLod) + ")");
  if (auto a = o->get("anisotropy")) {
    float n = 1.0f;
    if (!a->read(n, json::closed(1.0, gfx::kMaxAnisotropyLimit))) return false;
    s.anisotropy = n > 1.0f;
    s.maxAnisotropy = n;
  }
  if (auto c = o->get("compare")) {
    if (!c->readEnum(s.compareOp)) return false;
    s.compare = true;
  }
  if (!o->opt("unnormalized_coordinates", s.unnormalizedCoordinates)) return false;
  return !s.unnormalizedCoordinates || checkUnnormalized(*o, s);
}

} // namespace rtr::scene::detail
