// Importance maps the user makes: gradient specs ("radial:X0,Y0,X1,Y1", sf::importance::
// parseGradient + makeGradient) and strokes files (parseStrokes + makeStrokeMap), over a small
// image whose size the input picks.
//   byte 0: bit 0 selects gradient (0) or strokes (1); bits 1-3 the number of style levels (0..7)
//   byte 1, 2: width and height, 1..64
//   rest: the gradient spec or the strokes JSON
#include <cmath>

#include "fuzz_common.h"
#include "sf/importance/gradients.h"

namespace {
void checkMap(const cv::Mat& m, const cv::Size& size, const char* what) {
  if (m.size() != size || m.type() != CV_32F) sf::fuzz::fail("fuzz_gradient", std::string(what) + ": wrong size or type");
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      float v = m.at<float>(y, x);
      if (!(v >= -1e-4f && v <= 1.f + 1e-4f))
        sf::fuzz::fail("fuzz_gradient", std::string(what) + ": importance " + std::to_string(v) + " outside [0, 1]");
    }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  if (size < 3) return 0;
  const bool strokes = data[0] & 1;
  const int nLevels = (data[0] >> 1) & 7;
  const cv::Size imageSize(1 + data[1] % 64, 1 + data[2] % 64);
  const std::string text(reinterpret_cast<const char*>(data + 3), size - 3);
  if (!strokes) {
    auto g = sf::importance::parseGradient(text, imageSize);
    if (!g.ok()) return 0;
    auto m = sf::importance::makeGradient(*g, imageSize);
    if (m.ok()) checkMap(*m, imageSize, "makeGradient");
    return 0;
  }
  static const std::vector<std::string> names{"lines", "colour", "paper", "ink", "wash", "chalk", "blue"};
  std::vector<std::string> styleNames(names.begin(), names.begin() + nLevels);
  std::vector<float> levels;
  for (int i = 0; i < nLevels; ++i) levels.push_back(nLevels == 1 ? 1.f : static_cast<float>(i) / static_cast<float>(nLevels - 1));
  auto s = sf::importance::parseStrokes(text, "fuzz.strokes.json", styleNames, imageSize);
  if (!s.ok()) return 0;
  auto m = sf::importance::makeStrokeMap(*s, levels, imageSize);
  if (m.ok()) checkMap(*m, imageSize, "makeStrokeMap");
  return 0;
}
