#pragma once
// Sanity checks on rendered images that tests state before comparing with a golden: an image that is
// one flat colour (a black frame from a pipeline that drew nothing) must not be recorded or pass.
#include "core/image.h"

namespace rtr::test {

// Standard deviation of Rec. 709 luminance of the stored values (8-bit: byte/255), over all pixels.
double luminanceStdDev(const rtr::Image& image);

// True when luminanceStdDev(image) <= minStdDev (e.g. 0.02), or when the image is empty.
bool looksBlank(const rtr::Image& image, double minStdDev);

} // namespace rtr::test
