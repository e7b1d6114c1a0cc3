// The "textures" object of scene files (docs/scene-format.md, "Textures"): each named texture is read from a
// file (resolved against the scene's folder), made procedurally (core/texture_procedural.h), assembled into
// a cube map (core/cube_map.h) or computed as the summed-area table of another texture; then its mip chain
// is made as "mipmaps" asks and, for the mip-level visualisation, its levels tinted.
#include "core/cube_map.h"
#include "core/texture_procedural.h"
#include "scene/scene_json_parts.h"

#include <algorithm>
#include <array>
#include <system_error>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

const char* const kColorSpaceNames[] = {"srgb", "linear"};
// "mipmaps": the CPU filters (MipSource::Image), the GPU blit chain, or level 0 only.
const char* const kMipNames[] = {"box", "triangle", "lanczos3", "kaiser", "gpu", "none"};
constexpr size_t kMipGpu = 4, kMipNone = 5;
const char* const kProceduralNames[] = {"checker", "uv-grid", "gradient", "sdf-glyph"};
const char* const kGradientSpaceNames[] = {"linear", "srgb"};
static_assert(std::size(kGradientSpaceNames) == size_t(procedural::GradientSpace::Count));

std::filesystem::path resolve(const std::string& s, const SceneBuild& build) {
  const std::filesystem::path p(s);
  return (p.is_absolute() ? p : build.dir / p).lexically_normal();
}

// A colour: a number (grey, alpha 1), [r, g, b] (alpha 1) or [r, g, b, a], each in [0, 1], linear.
bool readColor(const Value& v, glm::vec4& out) {
  if (v.isNumber()) {
    float g = 0.0f;
    if (!v.read(g, json::closed(0.0, 1.0))) return false;
    out = glm::vec4(g, g, g, 1.0f);
    return true;
  }
  if (!v.isArray() || (v.size() != 3 && v.size() != 4))
    return v.isArray()
               ? v.fail("expected an array of 3 or 4 numbers, got an array of " + std::to_string(v.size()))
               : v.expected("a number or an array of 3 or 4 numbers");
  out = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  return v.readFloats(&out[0], v.size(), json::closed(0.0, 1.0));
}

// An integer or [a, b] of integers in [lo, hi].
bool readIntPair(const Value& v, int lo, int hi, int& a, int& b) {
  if (v.isArray()) {
    if (v.size() != 2) return v.fail("expected 2 integers, got an array of " + std::to_string(v.size()));
    return v.at(0).read(a, json::closed(lo, hi)) && v.at(1).read(b, json::closed(lo, hi));
  }
  if (!v.isNumber()) return v.expected("an integer or an array of 2 integers");
  if (!v.read(a, json::closed(lo, hi))) return false;
  b = a;
  return true;
}

bool optIntPair(const ObjectReader& o, std::string_view key, int lo, int hi, int& a, int& b) {
  auto v = o.get(key);
  return !v || readIntPair(*v, lo, hi, a, b);
}

bool optColor(const ObjectReader& o, std::string_view key, glm::vec4& out) {
  auto v = o.get(key);
  return !v || readColor(*v, out);
}

// {"type": ..., params}: see docs/scene-format.md for each type's keys and defaults.
bool readProcedural(const Value& v, ColorSpace cs, bool colorSpaceGiven, TextureImage& out) {
  if (!v.isObject()) return v.expected("an object with a \"type\"");
  // The type decides the other keys, so it is read before the object is opened with them.
  auto typeIt = v.json().find("type");
  if (typeIt == v.json().end()) return v.fail("missing required key 'type'");
  size_t type = 0;
  if (!Value(v.doc(), *typeIt, json::memberPath(v.path(), "type"))
           .readName(kProceduralNames, std::size(kProceduralNames), type))
    return false;
  const TexelFormat format = cs == ColorSpace::Srgb ? TexelFormat::RGBA8_SRGB : TexelFormat::RGBA8_UNORM;
  constexpr int kMax = procedural::kMaxProceduralSize;
  Result<TextureImage> made = Error{""};
  if (type == 0 || type == 1) { // checker, uv-grid
    const char* countKey = type == 0 ? "squares" : "cells";
    auto o = ObjectReader::open(v, {"type", "size", countKey, "color_a", "color_b"});
    if (!o) return false;
    if (type == 1 && (o->has("color_a") || o->has("color_b")))
      return o->get(o->has("color_a") ? "color_a" : "color_b")
          ->fail("a uv-grid's cell colours are fixed (docs/scene-format.md); only checker and gradient take "
                 "colours");
    int w = 256, h = 256, nx = 8, ny = 8;
    glm::vec4 a(1.0f), b(0.0f, 0.0f, 0.0f, 1.0f);
    if (!optIntPair(*o, "size", 1, kMax, w, h) || !optIntPair(*o, countKey, 1, kMax, nx, ny) ||
        !optColor(*o, "color_a", a) || !optColor(*o, "color_b", b))
      return false;
    made = type == 0 ? procedural::checker(w, h, nx, ny, a, b, format)
                     : procedural::uvGrid(w, h, nx, ny, format);
  } else if (type == 2) { // gradient
    auto o = ObjectReader::open(v, {"type", "size", "color_a", "color_b", "space"});
    if (!o) return false;
    int w = 256, h = 16;
    glm::vec4 a(0.0f, 0.0f, 0.0f, 1.0f), b(1.0f);
    size_t space = 0;
    if (!optIntPair(*o, "size", 1, kMax, w, h) || !optColor(*o, "color_a", a) || !optColor(*o, "color_b", b))
      return false;
    if (auto s = o->get("space");
        s && !s->readName(kGradientSpaceNames, std::size(kGradientSpaceNames), space))
      return false;
    made = procedural::gradient(w, h, a, b, procedural::GradientSpace(space), format);
  } else { // sdf-glyph: distances are data, stored UNORM
    auto o = ObjectReader::open(v, {"type", "size", "spread"});
    if (!o) return false;
    if (colorSpaceGiven && cs == ColorSpace::Srgb)
      return v.fail("a distance field is data: \"colorspace\" must be \"linear\" (or absent)");
    int size = 64;
    float spread = 4.0f;
    if (!o->opt("size", size, json::closed(4, kMax)) || !o->opt("spread", spread, json::positive()))
      return false;
    if (spread > float(size) / 4.0f)
      return o->get("spread")->fail("must be <= size / 4 (" + std::to_string(size / 4) + " texels)");
    made = procedural::signedDistanceGlyph(size, spread);
  }
  if (!made) return v.fail(made.error().message);
  out = std::move(*made);
  return true;
}

// The face that loadCubeMap's error is about: its errors start with the offending face's path and a colon
// (core/cube_map.h), and it loads and compares the faces in order, so the first face whose path starts the
// message is the one (a file given for two faces fails, or differs, first at the earlier one). -1 when
// none matches (the error is then the whole array's).
int failedFace(const std::string& message, const std::array<std::filesystem::path, kCubeFaces>& paths) {
  for (size_t i = 0; i < paths.size(); ++i)
    if (message.rfind(paths[i].string() + ": ", 0) == 0) return int(i);
  return -1;
}

// "cube": six face files (+X, -X, +Y, -Y, +Z, -Z), or "equirect" with an optional "face_size".
bool readCube(const ObjectReader& o, const SceneBuild& build, ColorSpace cs, TextureImage& out) {
  if (auto c = o.get("cube")) {
    if (!c->isArray() || c->size() != size_t(kCubeFaces))
      return c->isArray()
                 ? c->fail("expected 6 face files (+X, -X, +Y, -Y, +Z, -Z), got " + std::to_string(c->size()))
                 : c->expected("an array of 6 face files (+X, -X, +Y, -Y, +Z, -Z)");
    std::array<std::filesystem::path, kCubeFaces> paths;
    for (size_t i = 0; i < paths.size(); ++i) {
      std::string s;
      if (!c->at(i).read(s)) return false;
      paths[i] = resolve(s, build);
    }
    auto cube = loadCubeMap(paths, cs);
    if (!cube) {
      const int face = failedFace(cube.error().message, paths);
      return (face >= 0 ? c->at(size_t(face)) : *c).fail(cube.error().message);
    }
    out = std::move(*cube);
    return true;
  }
  auto e = o.get("equirect");
  std::string s;
  if (!e->read(s)) return false;
  auto image = loadTexture(resolve(s, build), cs);
  if (!image) return e->fail(image.error().message);
  int faceSize = std::max(1, image->width / 4);
  if (!o.opt("face_size", faceSize, json::closed(1, 16384))) return false;
  auto cube = equirectToCube(*image, faceSize);
  if (!cube) return e->fail(cube.error().message);
  out = std::move(*cube);
  return true;
}

bool readTintColours(const Value& v, std::vector<glm::vec4>& out) {
  bool on = false;
  if (v.json().is_boolean()) {
    if (!v.read(on)) return false;
    if (on) out = procedural::mipTintPalette();
    return true;
  }
  if (!v.isArray() || v.size() == 0) return v.expected("true or a non-empty array of colours");
  for (size_t i = 0; i < v.size(); ++i) {
    glm::vec4 c;
    if (!readColor(v.at(i), c)) return false;
    out.push_back(c);
  }
  return true;
}

// The source (file, procedural, cube, equirect; not sat_of), mip chain and tint of one texture.
bool readTexture(const ObjectReader& o, const SceneBuild& build, Texture& t) {
  size_t cs = 0, mips = 0;
  if (auto c = o.get("colorspace"); c && !c->readName(kColorSpaceNames, std::size(kColorSpaceNames), cs))
    return false;
  const ColorSpace colorSpace = ColorSpace(cs);
  if (auto f = o.get("file")) {
    std::string s;
    if (!f->read(s)) return false;
    auto image = loadTexture(resolve(s, build), colorSpace);
    if (!image) return f->fail(image.error().message);
    t.image = std::move(*image);
  } else if (auto p = o.get("procedural")) {
    if (!readProcedural(*p, colorSpace, o.has("colorspace"), t.image)) return false;
  } else if (!readCube(o, build, colorSpace, t.image)) {
    return false;
  }
  if (auto m = o.get("mipmaps"); m && !m->readName(kMipNames, std::size(kMipNames), mips)) return false;
  t.mips = mips == kMipGpu ? MipSource::Gpu : mips == kMipNone ? MipSource::None : MipSource::Image;
  if (t.mips == MipSource::Image) {
    auto r = generateMipsCpu(t.image, MipFilter(mips));
    if (!r) return o.fail(r.error().message);
  }
  std::vector<glm::vec4> tint;
  if (auto v = o.get("tint_levels"); v && !readTintColours(*v, tint)) return false;
  int first = 0;
  if (!o.opt("tint_first_level", first, json::nonNegative())) return false;
  if (o.has("tint_first_level") && tint.empty())
    return o.get("tint_first_level")->fail("only with \"tint_levels\"");
  if (tint.empty()) return true;
  if (t.mips == MipSource::Gpu)
    return o.get("tint_levels")
        ->fail("tinted levels need the mip chain on the CPU (\"mipmaps\" other than "
               "\"gpu\")");
  if (first >= int(t.image.levels.size()))
    return o.get("tint_first_level")
        ->fail("the texture has " + std::to_string(t.image.levels.size()) + " level(s); " +
               std::to_string(first) + " is past the last");
  auto r = procedural::tintMipLevels(t.image, tint, first);
  return r ? true : o.fail(r.error().message);
}

// {"sat_of": "name"}: the summed-area table of an earlier, non-SAT 2D texture (level 0, linear light).
bool readSat(const ObjectReader& o, SceneBuild& build, Texture& t) {
  for (const char* key : {"colorspace", "tint_levels", "tint_first_level"})
    if (o.has(key)) return o.get(key)->fail("not with \"sat_of\" (a summed-area table is linear float data)");
  if (auto m = o.get("mipmaps")) {
    std::string s;
    if (!m->read(s)) return false;
    if (s != "none") return m->fail("a summed-area table has one level: \"mipmaps\" must be \"none\"");
  }
  auto src = o.get("sat_of");
  std::string name;
  if (!src->read(name)) return false;
  auto it = build.textureByName.find(name);
  if (it == build.textureByName.end() || build.textureIsSat[size_t(it->second)]) {
    std::vector<std::string> names;
    for (const auto& [n, i] : build.textureByName)
      if (!build.textureIsSat[size_t(i)]) names.push_back(n);
    if (it != build.textureByName.end()) return src->fail("'" + name + "' is itself a summed-area table");
    if (names.empty()) return src->fail("unknown texture '" + name + "' (no other textures are defined)");
    return src->fail(json::unknownNameMessage("texture", name, names));
  }
  const TextureImage& from = build.scene.textures[size_t(it->second)].image;
  if (from.layers != 1) return src->fail("texture '" + name + "' is not a 2D texture");
  // Zero-mean sums: a table of the raw values would carry entries up to width x height, whose float32
  // rounding, differenced by the filter, shows as noise (and as backend differences) in small boxes.
  t.tableOffset = procedural::imageMean(from);
  auto sat = procedural::summedAreaTable(from, t.tableOffset);
  if (!sat) return src->fail(sat.error().message);
  t.image = std::move(*sat);
  t.mips = MipSource::None;
  return true;
}

} // namespace

bool readTextures(const Value& v, SceneBuild& build) {
  if (!v.isObject()) return v.expected("an object of named textures");
  // Two passes: sources first, then summed-area tables, which may name any source texture of the file.
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& item : v.json().items()) {
      const Value tv(v.doc(), item.value(), json::memberPath(v.path(), item.key()));
      if (item.key().empty()) return tv.fail("texture names must not be empty");
      auto o = ObjectReader::open(tv, {"file", "procedural", "cube", "equirect", "face_size", "sat_of",
                                       "colorspace", "mipmaps", "tint_levels", "tint_first_level"});
      if (!o) return false;
      int sources = 0;
      for (const char* key : {"file", "procedural", "cube", "equirect", "sat_of"}) sources += o->has(key);
      if (sources != 1)
        return tv.fail("needs exactly one of \"file\", \"procedural\", \"cube\", \"equirect\", \"sat_of\"");
      if (o->has("face_size") && !o->has("equirect"))
        return o->get("face_size")->fail("only with \"equirect\"");
      const bool sat = o->has("sat_of");
      if (sat != (pass == 1)) continue;
      Texture t;
      t.name = item.key();
      if (!(sat ? readSat(*o, build, t) : readTexture(*o, build, t))) return false;
      build.textureByName[t.name] = int(build.scene.textures.size());
      build.textureIsSat.push_back(sat);
      build.scene.textures.push_back(std::move(t));
    }
  return true;
}

} // namespace rtr::scene::detail
