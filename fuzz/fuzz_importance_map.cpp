// Importance map files -> sf::importance::loadImportanceMap (8/16-bit PNG, float PFM/EXR/TIFF).
//   byte 0 picks the extension and whether an expected size (byte 1, 2) is passed
//   rest: the file
// Property: a map that loads is CV_32F in [0, 1] (NaN-free) and of the expected size.
#include <array>
#include <cmath>

#include "fuzz_common.h"
#include "sf/importance/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  if (size < 3) return 0;
  static constexpr std::array<const char*, 7> exts{".png", ".pfm", ".exr", ".tif", ".jpg", ".pgm", ".bmp"};
  const char* ext = exts[data[0] % exts.size()];
  cv::Size expected;
  if ((data[0] / exts.size()) & 1) expected = cv::Size(1 + data[1] % 64, 1 + data[2] % 64);
  auto path = sf::fuzz::writeScratch("importance", ext, data + 3, size - 3);
  auto r = sf::importance::loadImportanceMap(path, expected);
  if (!r.ok()) return 0;
  const cv::Mat& m = *r;
  if (m.empty() || m.type() != CV_32F) sf::fuzz::fail("fuzz_importance_map", "not a CV_32F map");
  if (!expected.empty() && m.size() != expected) sf::fuzz::fail("fuzz_importance_map", "size differs from the expected one");
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      float v = m.at<float>(y, x);
      if (!(v >= 0.f && v <= 1.f))
        sf::fuzz::fail("fuzz_importance_map", "importance " + std::to_string(v) + " outside [0, 1] at " +
                                                  std::to_string(x) + "," + std::to_string(y));
    }
  return 0;
}
