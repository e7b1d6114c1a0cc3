// rtr_rawbench_check: confirms the raw spheres program renders the spec and is clean under validation.
//   rtr_rawbench_check [--n N] [--device SUBSTR] [--dump DIR] [--time] [--frames K]
// Default: for both variants at 1x and 4x (n = 8, validation + synchronization validation on) render
// frame, frame, readback, frame, readback and print the validation message count, a checksum and the mean
// colour. Fails (exit 1) on any validation message, a background-only image, a non-orange sphere colour,
// differing readbacks, or instanced and draws images that differ. --dump writes one PPM per run.
// --time prints the median (and min) ms/frame of K (default 60) frames for n = 16, 32 x 1x, 4x x both
// variants, validation off, timing only frame().
#include "rawbench/raw_spheres.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using rtr::rawbench::Config;
using rtr::rawbench::RawSpheres;
using rtr::rawbench::Variant;

struct Options {
  int n = 8;
  std::string device;
  std::string dumpDir;
  bool time = false;
  int frames = 60;
};

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    bool hasValue = i + 1 < argc;
    if (a == "--n" && hasValue)
      o->n = std::atoi(argv[++i]);
    else if (a == "--device" && hasValue)
      o->device = argv[++i];
    else if (a == "--dump" && hasValue)
      o->dumpDir = argv[++i];
    else if (a == "--frames" && hasValue)
      o->frames = std::atoi(argv[++i]);
    else if (a == "--time")
      o->time = true;
    else {
      std::fprintf(
          stderr, "usage: rtr_rawbench_check [--n N] [--device SUBSTR] [--dump DIR] [--time] [--frames K]\n");
      return false;
    }
  }
  return o->frames > 0;
}

uint64_t fnv1a(const std::vector<uint8_t>& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

bool writePpm(const std::string& path, const std::vector<uint8_t>& rgba, int w, int h) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  std::fprintf(f, "P6\n%d %d\n255\n", w, h);
  std::vector<uint8_t> rgb;
  rgb.reserve(size_t(w) * h * 3);
  for (size_t i = 0; i < rgba.size(); i += 4) rgb.insert(rgb.end(), {rgba[i], rgba[i + 1], rgba[i + 2]});
  bool ok = std::fwrite(rgb.data(), 1, rgb.size(), f) == rgb.size();
  return std::fclose(f) == 0 && ok;
}

// Background = exactly the clear colour, whose sRGB encoding of linear 0.05 is 63.
struct Stats {
  double mean[3] = {0, 0, 0};       // all pixels
  double sphereMean[3] = {0, 0, 0}; // non-background pixels
  double sphereFraction = 0;
  int max[3] = {0, 0, 0};
};

Stats measure(const std::vector<uint8_t>& rgba) {
  Stats s;
  size_t pixels = rgba.size() / 4, sphere = 0;
  for (size_t i = 0; i < rgba.size(); i += 4) {
    bool background = rgba[i] == 63 && rgba[i + 1] == 63 && rgba[i + 2] == 63;
    for (int c = 0; c < 3; ++c) {
      s.mean[c] += rgba[i + c];
      if (!background) s.sphereMean[c] += rgba[i + c];
    }
    sphere += background ? 0 : 1;
    for (int c = 0; c < 3; ++c) s.max[c] = std::max<int>(s.max[c], rgba[i + c]);
  }
  for (int c = 0; c < 3; ++c) {
    s.mean[c] /= double(pixels);
    s.sphereMean[c] /= double(std::max<size_t>(sphere, 1));
  }
  s.sphereFraction = double(sphere) / double(pixels);
  return s;
}

// One validated run; returns false if any check failed. `image` receives the readback.
bool checkOne(const Options& o, Variant variant, int samples, std::vector<uint8_t>* image) {
  Config c;
  c.n = o.n;
  c.variant = variant;
  c.samples = samples;
  c.validate = true;
  c.device = o.device;
  std::string error;
  std::unique_ptr<RawSpheres> raw = RawSpheres::create(c, &error);
  if (!raw) {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(2);
  }
  bool ok = raw->frame(&error) && raw->frame(&error);
  std::vector<uint8_t> first = ok ? raw->readbackRGBA8(&error) : std::vector<uint8_t>{};
  ok = ok && !first.empty() && raw->frame(&error);
  std::vector<uint8_t> second = ok ? raw->readbackRGBA8(&error) : std::vector<uint8_t>{};
  if (!ok || second.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
  }
  Stats s = measure(second);
  int messages = raw->validationMessageCount();
  std::printf("%-9s %dx n=%d on %s: validation messages %d, checksum %016llx, mean RGB (%.1f %.1f %.1f), "
              "sphere pixels %.1f%% with mean RGB (%.1f %.1f %.1f), max RGB (%d %d %d)\n",
              rtr::rawbench::variantName(variant), samples, o.n, raw->deviceName().c_str(), messages,
              (unsigned long long)fnv1a(second), s.mean[0], s.mean[1], s.mean[2], 100.0 * s.sphereFraction,
              s.sphereMean[0], s.sphereMean[1], s.sphereMean[2], s.max[0], s.max[1], s.max[2]);
  bool pass = true;
  auto fail = [&](const char* why) {
    std::printf("  FAIL: %s\n", why);
    pass = false;
  };
  if (messages != 0) fail("validation messages");
  if (first != second) fail("two readbacks of the same frame differ");
  // The grid covers ~56% of the width and all the height; a sphere fills pi*0.4^2 = 50% of its cell: ~28%.
  if (s.sphereFraction < 0.25 || s.sphereFraction > 0.37) fail("sphere pixel fraction outside 25%..37%");
  if (!(s.sphereMean[0] > s.sphereMean[1] + 20 && s.sphereMean[1] > s.sphereMean[2]))
    fail("spheres not orange");
  // Peak where n = h (v ~ +z): linear red 0.307 -> sRGB 150, green 0.150 -> 108. Without the specular lobe
  // green could not exceed 0.1045 -> 91, so green >= 100 shows the highlight.
  if (s.max[0] < 140 || s.max[0] > 160) fail("max red outside 140..160");
  if (s.max[1] < 100 || s.max[1] > 118) fail("no specular highlight (max green outside 100..118)");
  if (!o.dumpDir.empty()) {
    std::string path = o.dumpDir + "/rawbench_" + rtr::rawbench::variantName(variant) + "_" +
                       std::to_string(samples) + "x_n" + std::to_string(o.n) + ".ppm";
    if (!writePpm(path, second, c.width, c.height))
      fail("cannot write the PPM");
    else
      std::printf("  wrote %s\n", path.c_str());
  }
  *image = std::move(second);
  return pass;
}

struct Timing {
  double medianMs = 0, minMs = 0;
};

Timing timeFrames(const Options& o, int n, Variant variant, int samples) {
  Config c;
  c.n = n;
  c.variant = variant;
  c.samples = samples;
  c.device = o.device;
  std::string error;
  std::unique_ptr<RawSpheres> raw = RawSpheres::create(c, &error);
  if (!raw) {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(2);
  }
  for (int i = 0; i < 3; ++i) // warm-up: first-use costs (page faults, JIT caches) are not the steady state
    if (!raw->frame(&error)) break;
  std::vector<double> ms;
  for (int i = 0; i < o.frames && error.empty(); ++i) {
    auto t0 = std::chrono::steady_clock::now();
    if (!raw->frame(&error)) break;
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (!error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(2);
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front()};
}

} // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // progress shows while the long timing runs
  Options o;
  if (!parse(argc, argv, &o)) return 2;
  bool pass = true;
  std::map<int, std::vector<uint8_t>> instanced;
  for (Variant v : {Variant::Instanced, Variant::Draws}) {
    for (int samples : {1, 4}) {
      std::vector<uint8_t> image;
      pass = checkOne(o, v, samples, &image) && pass;
      if (v == Variant::Instanced) {
        instanced[samples] = std::move(image);
      } else {
        const std::vector<uint8_t>& ref = instanced[samples];
        size_t differing = 0;
        for (size_t i = 0; i < std::min(ref.size(), image.size()); ++i) differing += ref[i] != image[i];
        std::printf("  instanced vs draws at %dx: %zu differing bytes\n", samples, differing);
        if (differing != 0 || ref.size() != image.size()) {
          std::printf("  FAIL: the variants must render the same image\n");
          pass = false;
        }
      }
    }
  }
  int total = RawSpheres::processValidationMessageCount(); // includes messages during teardown
  std::printf("validation messages in the process (including teardown): %d\n", total);
  pass = pass && total == 0;
  if (o.time) {
    std::printf("ms/frame over %d frames (frame() only, validation off): median, min\n", o.frames);
    for (int n : {16, 32})
      for (int samples : {1, 4})
        for (Variant v : {Variant::Instanced, Variant::Draws}) {
          Timing t = timeFrames(o, n, v, samples);
          std::printf("  n=%-2d %dx %-9s %9.3f %9.3f\n", n, samples, rtr::rawbench::variantName(v),
                      t.medianMs, t.minMs);
        }
  }
  std::printf("%s\n", pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}
