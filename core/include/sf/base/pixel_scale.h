// Every pixel-sized parameter (blur radius, line widths, sample spacing, density window, paper
// grain, overshoot) is defined at a reference image height of 720 lines and scales with the
// output's height, so that a 4K render looks like the 720p one. Defined here once.
#pragma once

namespace sf {

inline constexpr int kReferenceHeightPx = 720;

// The factor by which pixel-sized parameters grow at this image height.
inline float pixelScale(int imageHeight) {
  return static_cast<float>(imageHeight) / static_cast<float>(kReferenceHeightPx);
}

}  // namespace sf
