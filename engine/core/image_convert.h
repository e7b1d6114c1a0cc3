#pragma once
// Conversions between the two pixel types of Image (note §5.8: shading is linear, sRGB encoding
// happens once, when the final 8-bit target is stored).
// Limits: the sRGB transfer curve is the exact piecewise IEC 61966-2-1 function applied to R, G and B;
// alpha is always linear. Float values outside [0,1] are clamped when quantised to 8 bits.
#include "core/image.h"

#include <cstdint>

namespace rtr {

// Exact sRGB transfer functions on [0,1].
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

// Nearest 8-bit code of a [0,1] value (clamped; NaN -> 0).
uint8_t quantizeUnorm8(float v);

// The 8-bit image a PNG write stores: U8 images unchanged; F32 images (linear) sRGB-encoded in RGB,
// alpha quantised linearly. The result is marked srgb = true for F32 input.
Image toU8(const Image& image);

// Linear float values: F32 unchanged; U8 decoded from sRGB when image.srgb, else byte/255. Alpha /255.
Image toLinearF32(const Image& image);

// True when the pixel buffer matching `type` holds exactly width*height*4 values (and sizes are >= 0).
bool hasConsistentStorage(const Image& image);

} // namespace rtr
