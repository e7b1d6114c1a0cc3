#include "line_expect.h"

#include "expect.h"
#include "rules_support.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <sstream>

namespace rtr::rules {
namespace {

// Liang-Barsky: the part of a -> b inside [0, w] x [0, h]; false when none.
bool clipToRect(glm::dvec2& a, glm::dvec2& b, double w, double h) {
  double t0 = 0.0, t1 = 1.0;
  const glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x, w - a.x, a.y, h - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 >= t1) return false;
  const glm::dvec2 a0 = a;
  a = a0 + t0 * d, b = a0 + t1 * d;
  return true;
}

} // namespace

Expected makeExpected(uint32_t w, uint32_t h, uint32_t samples) {
  Expected e;
  e.width = w, e.height = h, e.samples = samples;
  e.count.assign(size_t(w) * h * samples, 0);
  return e;
}

void addLine(Expected& e, glm::dvec2 a, glm::dvec2 b, double width, double margin, bool exactTies) {
  if (!clipToRect(a, b, e.width, e.height)) return;
  const glm::dvec2 d = b - a;
  const double len = std::sqrt(d.x * d.x + d.y * d.y);
  if (len == 0.0) return;
  const glm::dvec2 u = d / len, n(-u.y, u.x);
  const double half = width / 2.0;
  const auto samples = samplePositions(e.samples);
  for (uint32_t y = 0; y < e.height; ++y)
    for (uint32_t x = 0; x < e.width; ++x)
      for (uint32_t s = 0; s < e.samples; ++s) {
        int& c = e.at(x, y, s);
        if (c < 0) continue;
        const glm::dvec2 p(x + samples[s].x / 256.0, y + samples[s].y / 256.0);
        const double along = glm::dot(p - a, u), across = glm::dot(p - a, n);
        if (exactTies) {
          // Axis-aligned: the rectangle [min, max) in x and y (left and top boundaries included).
          const glm::dvec2 lo = glm::min(a, b) - glm::dvec2(std::abs(n.x), std::abs(n.y)) * half;
          const glm::dvec2 hi = glm::max(a, b) + glm::dvec2(std::abs(n.x), std::abs(n.y)) * half;
          c += (p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y) ? 1 : 0;
          continue;
        }
        const bool in = along > margin && along < len - margin && std::abs(across) < half - margin;
        const bool out = along < -margin || along > len + margin || std::abs(across) > half + margin;
        if (in)
          ++c;
        else if (!out)
          c = -1;
      }
}

void addPoint(Expected& e, glm::dvec2 p, double size) {
  const double half = std::max(size, 1.0) / 2.0;
  const auto samples = samplePositions(e.samples);
  for (uint32_t y = 0; y < e.height; ++y)
    for (uint32_t x = 0; x < e.width; ++x)
      for (uint32_t s = 0; s < e.samples; ++s) {
        const double sx = x + samples[s].x / 256.0, sy = y + samples[s].y / 256.0;
        if (sx >= p.x - half && sx < p.x + half && sy >= p.y - half && sy < p.y + half && e.at(x, y, s) >= 0)
          ++e.at(x, y, s);
      }
}

int resolvedValue(const Expected& e, uint32_t x, uint32_t y, int step) {
  int sum = 0;
  for (uint32_t s = 0; s < e.samples; ++s) {
    if (e.at(x, y, s) < 0) return -1;
    sum += std::min(255, e.at(x, y, s) * step);
  }
  return int(std::lround(double(sum) / e.samples));
}

std::string compareExpected(const Image& im, const Expected& e, int step, int minJudgedCovered) {
  int covered = 0;
  const std::string diff = compareChannel(im, 0, [&](uint32_t x, uint32_t y) {
    const int want = resolvedValue(e, x, y, step);
    if (want < 0) return int(im.u8[im.index(int(x), int(y), 0)]); // not judged
    covered += want > 0;
    return want;
  });
  if (!diff.empty()) return diff;
  if (covered < minJudgedCovered)
    return "only " + std::to_string(covered) +
           " judged covered pixels (want >= " + std::to_string(minJudgedCovered) + ")";
  return "";
}

ClipVertex vertexAt(const DrawRequest& r, glm::dvec2 p, glm::vec4 color, float pointSize, float z) {
  return {clipAt(r, p.x, p.y, z), color, pointSize};
}

} // namespace rtr::rules
