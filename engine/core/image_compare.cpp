// One comparison for `rtr diff` and every image test. Statistics are over all four channels of every
// pixel, on stored values in [0,1] (see image_compare.h). U8-vs-U8 differences are computed from the
// integer codes, so a difference of exactly k levels equals k/255.0 and a threshold of k/255.0 does not
// count it as over. Non-finite floats: equal values (including +inf vs +inf, NaN vs NaN) differ by 0;
// any other pair involving NaN or inf differs by +inf, so such an image never passes by accident.
#include "core/image_compare.h"

#include "core/image_convert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rtr {
namespace {

std::string sizeText(const Image& im) {
  return std::to_string(im.width) + "x" + std::to_string(im.height);
}

// |a-b| of one stored channel value, in [0,1] units (or +inf, see above).
double channelDiff(const Image& a, const Image& b, size_t i) {
  if (a.type == PixelType::U8 && b.type == PixelType::U8)
    return std::abs(int(a.u8[i]) - int(b.u8[i])) / 255.0;
  const double va = a.type == PixelType::U8 ? a.u8[i] / 255.0 : double(a.f32[i]);
  const double vb = b.type == PixelType::U8 ? b.u8[i] / 255.0 : double(b.f32[i]);
  if (va == vb || (std::isnan(va) && std::isnan(vb))) return 0.0;
  const double d = std::abs(va - vb);
  return std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
}

double pixelMaxDiff(const Image& a, const Image& b, size_t pixel) {
  double m = 0.0;
  for (size_t c = 0; c < 4; ++c) m = std::max(m, channelDiff(a, b, pixel * 4 + c));
  return m;
}

} // namespace

Result<DiffStats> compareImages(const Image& a, const Image& b, double threshold) {
  if (!hasConsistentStorage(a) || !hasConsistentStorage(b))
    return makeError("cannot compare: an image's pixel buffer does not match its size");
  if (a.width != b.width || a.height != b.height)
    return makeError("cannot compare: sizes differ (" + sizeText(a) + " vs " + sizeText(b) + ")");

  DiffStats s;
  s.width = a.width;
  s.height = a.height;
  s.threshold = threshold;
  const size_t pixels = size_t(a.width) * size_t(a.height);
  double sum = 0.0, sumSq = 0.0;
  for (size_t p = 0; p < pixels; ++p) {
    double pixelMax = 0.0;
    for (size_t c = 0; c < 4; ++c) {
      const double d = channelDiff(a, b, p * 4 + c);
      pixelMax = std::max(pixelMax, d);
      sum += d;
      sumSq += d * d;
    }
    s.maxAbs = std::max(s.maxAbs, pixelMax);
    if (pixelMax > threshold) ++s.pixelsOver;
  }
  const double n = double(pixels) * 4.0;
  s.meanAbs = pixels ? sum / n : 0.0;
  s.rmse = pixels ? std::sqrt(sumSq / n) : 0.0;
  s.psnr = s.rmse > 0.0 ? 20.0 * std::log10(1.0 / s.rmse) : std::numeric_limits<double>::infinity();
  s.shareOver = pixels ? double(s.pixelsOver) / double(pixels) : 0.0;
  return s;
}

Image diffHeatmap(const Image& a, const Image& b, double threshold, double scale) {
  // Size mismatch or broken buffers: no meaningful map; an empty image (compareImages reports why).
  if (!hasConsistentStorage(a) || !hasConsistentStorage(b) || a.width != b.width || a.height != b.height)
    return Image{};
  // Ramp stops at t = 0, 1/4, 1/2, 3/4, 1: black, blue, green, yellow, red.
  static constexpr float kStops[5][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  Image out = Image::makeU8(a.width, a.height, /*srgbEncoded=*/true);
  const double s = scale > 0.0 ? scale : 1.0;
  const size_t pixels = size_t(a.width) * size_t(a.height);
  for (size_t p = 0; p < pixels; ++p) {
    const double m = pixelMaxDiff(a, b, p);
    const double t = std::clamp(m / s, 0.0, 1.0) * 4.0; // NaN cannot occur: channelDiff maps it to inf
    const int k = std::min(int(t), 3);
    const float f = float(t - k);
    for (int c = 0; c < 3; ++c)
      out.u8[p * 4 + c] = quantizeUnorm8(kStops[k][c] + (kStops[k + 1][c] - kStops[k][c]) * f);
    // Over-threshold pixels stay visible even when their difference is small against `scale`.
    if (m > threshold) out.u8[p * 4] = std::max<uint8_t>(out.u8[p * 4], 128);
    out.u8[p * 4 + 3] = 255;
  }
  return out;
}

std::string formatDiffStats(const DiffStats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "max=%.6g (%.1f/255) mean=%.6g rmse=%.6g psnr=%.2f dB over=%lld (%.4g%%) threshold=%.6g "
                "(%.1f/255) size=%dx%d",
                s.maxAbs, s.maxAbs * 255.0, s.meanAbs, s.rmse, s.psnr, s.pixelsOver, s.shareOver * 100.0,
                s.threshold, s.threshold * 255.0, s.width, s.height);
  return buf;
}

} // namespace rtr
