// sRGB 8-bit <-> linear light in [0, 1], as GL's sRGB formats and cv::cvtColor's Lab convert
// (IEC 61966-2-1: a linear toe, then the 2.4 power).
#pragma once

#include <cstdint>

namespace sf {

float srgbToLinear(std::uint8_t v);  // a table look-up
std::uint8_t linearToSrgb(float v);  // clamped to [0, 1], rounded to nearest

}  // namespace sf
