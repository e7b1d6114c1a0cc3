#include "playground/multipass_desc.h"

#include "scene/json_reader.h"

#include <system_error>

namespace rtr::playground {
namespace fs = std::filesystem;
using scene::json::ObjectReader;
using scene::json::Value;

namespace {

const char* const kFilterNames[] = {"nearest", "linear", "mipmap"};
const char* const kWrapNames[] = {"clamp", "repeat"};
const char* const kBufferNames[] = {"A", "B", "C", "D"};
const char* const kFaceFiles[] = {"px", "nx", "py", "ny", "pz", "nz"};

// A directory of six cube faces named px nx py ny pz nz (.png, else any extension found first).
bool cubeFacesInDir(const fs::path& dir, std::array<fs::path, 6>& faces, std::string& missing) {
  for (int f = 0; f < 6; ++f) {
    faces[f] = dir / (std::string(kFaceFiles[f]) + ".png");
    std::error_code ec;
    if (fs::exists(faces[f], ec)) continue;
    bool found = false;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().stem() == kFaceFiles[f]) {
        faces[f] = e.path();
        found = true;
        break;
      }
    if (!found) {
      missing = kFaceFiles[f];
      return false;
    }
  }
  return true;
}

// Shadertoy's defaults for each kind of input.
void setDefaults(ChannelSpec& c) {
  switch (c.type) {
  case ChannelType::Image:
  case ChannelType::Cube:
    c.filter = ChannelFilter::Mipmap;
    c.wrap = c.type == ChannelType::Image ? ChannelWrap::Repeat : ChannelWrap::Clamp;
    break;
  case ChannelType::Keyboard:
    c.filter = ChannelFilter::Nearest;
    c.wrap = ChannelWrap::Clamp;
    break;
  default:
    c.filter = ChannelFilter::Linear;
    c.wrap = ChannelWrap::Clamp;
    break;
  }
  c.vflip = c.type == ChannelType::Image;
}

bool readCube(const Value& v, const fs::path& base, ChannelSpec& c) {
  if (v.isString()) {
    std::string dir;
    v.read(dir);
    std::string missing;
    if (!cubeFacesInDir(base / dir, c.cubeFaces, missing))
      return v.fail("cube directory '" + (base / dir).string() + "' has no face '" + missing +
                    "' (expected px nx py ny pz nz image files)");
    return true;
  }
  if (!v.isArray() || v.size() != 6) return v.expected("a directory or an array of 6 face files");
  for (size_t f = 0; f < 6; ++f) {
    std::string file;
    if (!v.at(f).read(file)) return false;
    c.cubeFaces[f] = base / file;
  }
  return true;
}

bool readChannel(const Value& v, const fs::path& base, ChannelSpec& c) {
  c = ChannelSpec{};
  if (v.json().is_null()) return true;
  auto o = ObjectReader::open(v, {"buffer", "image", "cube", "keyboard", "filter", "wrap", "vflip"});
  if (!o) return false;
  int kinds = 0;
  for (const char* key : {"buffer", "image", "cube", "keyboard"}) kinds += o->has(key);
  if (kinds != 1) return o->fail("expected exactly one of 'buffer', 'image', 'cube', 'keyboard'");
  if (auto b = o->get("buffer")) {
    c.type = ChannelType::Buffer;
    size_t index = 0;
    if (!b->readName(kBufferNames, 4, index)) return false;
    c.buffer = int(index);
  } else if (auto im = o->get("image")) {
    c.type = ChannelType::Image;
    std::string file;
    if (!im->read(file)) return false;
    c.image = base / file;
  } else if (auto cube = o->get("cube")) {
    c.type = ChannelType::Cube;
    if (!readCube(*cube, base, c)) return false;
  } else {
    bool on = false;
    auto k = o->get("keyboard");
    if (!k->read(on)) return false;
    if (!on) return k->fail("expected true (use null for an unbound channel)");
    c.type = ChannelType::Keyboard;
  }
  setDefaults(c);
  size_t index = 0;
  if (auto f = o->get("filter")) {
    if (!f->readName(kFilterNames, 3, index)) return false;
    c.filter = ChannelFilter(index);
  }
  if (auto w = o->get("wrap")) {
    if (!w->readName(kWrapNames, 2, index)) return false;
    c.wrap = ChannelWrap(index);
  }
  if (auto f = o->get("vflip")) {
    if (c.type != ChannelType::Image) return f->fail("'vflip' applies to image channels only");
    if (!f->read(c.vflip)) return false;
  }
  return true;
}

bool readChannels(const Value& v, const fs::path& base, PassDesc& pass) {
  if (!v.isArray()) return v.expected("an array of up to 4 channels");
  if (v.size() > 4) return v.fail("at most 4 channels (iChannel0..3), got " + std::to_string(v.size()));
  for (size_t i = 0; i < v.size(); ++i)
    if (!readChannel(v.at(i), base, pass.channels[i])) return false;
  return true;
}

bool readPass(const Value& v, const fs::path& base, PassDesc& pass) {
  auto o = ObjectReader::open(v, {"file", "channels"});
  if (!o) return false;
  auto file = o->require("file");
  std::string name;
  if (!file || !file->read(name)) return false;
  pass.present = true;
  pass.file = base / name;
  if (auto ch = o->get("channels"))
    if (!readChannels(*ch, base, pass)) return false;
  return true;
}

// A buffer channel naming a buffer the program does not have reads nothing: refuse it where it is.
bool checkBufferReferences(const Value& root, const MultipassDesc& d, scene::json::Document& doc) {
  for (int p = 0; p < kPassCount; ++p)
    for (int c = 0; c < 4; ++c) {
      const ChannelSpec& ch = d.passes[p].channels[c];
      if (ch.type != ChannelType::Buffer || d.passes[ch.buffer].present) continue;
      const std::string path = p == kImagePass ? "$.image" : "$.buffers." + std::string(kBufferNames[p]);
      return doc.fail(path + ".channels[" + std::to_string(c) + "]",
                      "buffer '" + std::string(kBufferNames[ch.buffer]) + "' is not defined in $.buffers");
    }
  (void)root;
  return true;
}

} // namespace

const char* passName(int pass) {
  static const char* const kNames[] = {"Buffer A", "Buffer B", "Buffer C", "Buffer D", "Image"};
  return pass >= 0 && pass < kPassCount ? kNames[pass] : "?";
}

Result<MultipassDesc> loadMultipassJson(const fs::path& path) {
  auto text = scene::json::readTextFile(path);
  if (!text) return text.error();
  auto json = scene::json::parse(*text, path);
  if (!json) return json.error();
  scene::json::Document doc(path);
  Value root(doc, *json, "$");
  MultipassDesc d;
  d.origin = path;
  const fs::path base = path.parent_path();
  auto o = ObjectReader::open(root, {"common", "buffers", "image"});
  bool ok = bool(o);
  if (ok) {
    std::string common;
    ok = o->opt("common", common);
    if (ok && !common.empty()) d.common = base / common;
  }
  if (ok)
    if (auto buffers = o->get("buffers")) {
      auto b = ObjectReader::open(*buffers, {"A", "B", "C", "D"});
      ok = bool(b);
      for (int i = 0; ok && i < kBufferCount; ++i)
        if (auto v = b->get(kBufferNames[i])) ok = readPass(*v, base, d.passes[i]);
    }
  if (ok) {
    auto image = o->require("image");
    ok = image && readPass(*image, base, d.passes[kImagePass]);
  }
  if (ok) ok = checkBufferReferences(root, d, doc);
  if (!ok || doc.failed()) return doc.error();
  return d;
}

Result<MultipassDesc> loadMultipassDirectory(const fs::path& dir) {
  MultipassDesc d;
  d.origin = dir;
  std::error_code ec;
  if (!fs::exists(dir / "image.glsl", ec))
    return makeError(dir.string() + ": a multipass directory needs image.glsl (and optionally common.glsl, "
                                    "buffer_a.glsl .. buffer_d.glsl, channels.json)");
  if (fs::exists(dir / "common.glsl", ec)) d.common = dir / "common.glsl";
  for (int i = 0; i < kBufferCount; ++i) {
    const fs::path f = dir / ("buffer_" + std::string(1, char('a' + i)) + ".glsl");
    d.passes[i].present = fs::exists(f, ec);
    if (d.passes[i].present) d.passes[i].file = f;
  }
  d.passes[kImagePass].present = true;
  d.passes[kImagePass].file = dir / "image.glsl";
  const fs::path channels = dir / "channels.json";
  if (!fs::exists(channels, ec)) {
    for (auto& pass : d.passes)
      for (int c = 0; c < kBufferCount; ++c)
        if (d.passes[c].present) {
          pass.channels[c].type = ChannelType::Buffer;
          pass.channels[c].buffer = c;
          setDefaults(pass.channels[c]);
        }
    return d;
  }
  auto text = scene::json::readTextFile(channels);
  if (!text) return text.error();
  auto json = scene::json::parse(*text, channels);
  if (!json) return json.error();
  scene::json::Document doc(channels);
  Value root(doc, *json, "$");
  auto o = ObjectReader::open(root, {"A", "B", "C", "D", "image"});
  bool ok = bool(o);
  for (int p = 0; ok && p < kPassCount; ++p) {
    auto v = o->get(p == kImagePass ? "image" : kBufferNames[p]);
    if (!v) continue;
    if (!d.passes[p].present)
      ok = v->fail(std::string(passName(p)) + " has no shader file in " + dir.string());
    else
      ok = readChannels(*v, dir, d.passes[p]);
  }
  if (ok) ok = checkBufferReferences(root, d, doc);
  if (!ok || doc.failed()) return doc.error();
  return d;
}

MultipassDesc singlePassDesc(const fs::path& file, const std::string (&channelFiles)[4]) {
  MultipassDesc d;
  d.origin = file;
  PassDesc& image = d.passes[kImagePass];
  image.present = true;
  image.file = file;
  for (int c = 0; c < 4; ++c) {
    if (channelFiles[c].empty()) continue;
    ChannelSpec& ch = image.channels[c];
    std::error_code ec;
    std::string missing;
    if (fs::is_directory(channelFiles[c], ec) && cubeFacesInDir(channelFiles[c], ch.cubeFaces, missing)) {
      ch.type = ChannelType::Cube;
    } else {
      ch.type = ChannelType::Image;
      ch.image = channelFiles[c]; // a directory without faces fails to load, naming it
    }
    setDefaults(ch);
  }
  return d;
}

} // namespace rtr::playground
