#include "support/image_checks.h"

#include "core/image_convert.h"

#include <algorithm>
#include <cmath>

namespace rtr::test {

double luminanceStdDev(const Image& image) {
  if (image.empty() || !hasConsistentStorage(image)) return 0.0;
  double sum = 0.0, sumSq = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double l =
          0.2126 * image.channel(x, y, 0) + 0.7152 * image.channel(x, y, 1) + 0.0722 * image.channel(x, y, 2);
      sum += l;
      sumSq += l * l;
    }
  const double n = double(image.width) * double(image.height);
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sumSq / n - mean * mean));
}

bool looksBlank(const Image& image, double minStdDev) {
  return luminanceStdDev(image) <= minStdDev;
}

} // namespace rtr::test
