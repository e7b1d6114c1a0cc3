#pragma once
// Independent expectations for lines and points, written from the Vulkan specification ("Basic Line
// Segment Rasterization", non-strict = rectangular lines of width 1 not extended at the ends; "Basic
// Point Rasterization": the size x size square around the point) with the same tie rule as polygons
// (a sample on a left or top edge is covered, on a right or bottom edge not), not from
// engine/reference/lines.h. Geometry in double, framebuffer pixels, y down.
#include "harness.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace rtr::rules {

// Per pixel and sample: how many primitives cover it ((y * width + x) * samples + s), and -1 where a
// primitive's boundary passes within the margin of the sample (not judged).
struct Expected {
  uint32_t width = 0, height = 0, samples = 1;
  std::vector<int> count;
  int& at(uint32_t x, uint32_t y, uint32_t s) { return count[(size_t(y) * width + x) * samples + s]; }
  int at(uint32_t x, uint32_t y, uint32_t s) const { return count[(size_t(y) * width + x) * samples + s]; }
};
Expected makeExpected(uint32_t w, uint32_t h, uint32_t samples);

// Adds a width-1 (or `width`) line from a to b, clipped to the framebuffer rectangle first (Vulkan clips
// to the view volume, whose x, y faces map to the framebuffer edges). A sample is inside when its
// projection lies strictly between the ends and its distance to the line is below width / 2; on a
// boundary (within `margin` px) it is not judged unless `exactTies` (axis-aligned lines whose boundaries
// are exact), where the top-left rule decides.
void addLine(Expected& e, glm::dvec2 a, glm::dvec2 b, double width = 1.0, double margin = 0.01,
             bool exactTies = false);

// Adds a point of the given size (min 1): the square [x - s/2, x + s/2) x [y - s/2, y + s/2), exact
// (positions and sizes must lie on the 1/256 grid, so no sample is ever near a rounded boundary).
void addPoint(Expected& e, glm::dvec2 p, double size);

// The resolved 8-bit value of colour channel 0 expected where every sample hit n times by a colour of
// `step`/255 stores n * step: the mean of the samples, rounded to nearest; -1 when a sample is not judged.
int resolvedValue(const Expected& e, uint32_t x, uint32_t y, int step);

// Compares channel 0 of `im` with resolvedValue at every judged pixel; also requires at least
// `minJudgedCovered` judged pixels with coverage (so the check cannot pass vacuously). "" when equal.
std::string compareExpected(const Image& im, const Expected& e, int step, int minJudgedCovered);

// A vertex at framebuffer position p (harness clip space, w = 1).
ClipVertex vertexAt(const DrawRequest& r, glm::dvec2 p, glm::vec4 color, float pointSize = 1.0f,
                    float z = 0.5f);

} // namespace rtr::rules
