#include "sf/colour/paper.h"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

namespace sf::colour {

namespace {
// Tileable value noise: random lattice of period `cells`, bicubic-upsampled with wrap-around.
cv::Mat tileNoise(int size, int cells, std::mt19937& rng) {
  cv::Mat lattice(cells, cells, CV_32F);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < cells; ++x) lattice.at<float>(y, x) = u(rng);
  // Pad by wrapping so the resize is seamless, then crop one period.
  cv::Mat padded;
  cv::copyMakeBorder(lattice, padded, 2, 2, 2, 2, cv::BORDER_WRAP);
  float scale = static_cast<float>(size) / static_cast<float>(cells);
  cv::Mat big;
  cv::resize(padded, big, cv::Size(), scale, scale, cv::INTER_CUBIC);
  int off = static_cast<int>(std::lround(2 * scale));
  return big(cv::Rect(off, off, size, size)).clone();
}
}  // namespace

cv::Mat makePaperTexture(style::PaperTexture kind, int size, unsigned seed) {
  using style::PaperTexture;
  if (kind == PaperTexture::None) return {};
  std::mt19937 rng(seed);
  cv::Mat acc = cv::Mat::zeros(size, size, CV_32F);
  // Octave weights per paper kind: fine tooth for smooth, coarse for rough.
  struct Oct { int cells; float w; };
  std::vector<Oct> oct;
  if (kind == PaperTexture::Smooth) oct = {{256, 0.6f}, {128, 0.3f}, {32, 0.1f}};
  else if (kind == PaperTexture::Rough) oct = {{128, 0.35f}, {64, 0.35f}, {16, 0.3f}};
  else oct = {{256, 0.45f}, {128, 0.3f}, {64, 0.15f}, {16, 0.1f}};  // cold-press
  for (const auto& o : oct) acc += o.w * tileNoise(size, std::min(o.cells, size), rng);
  if (kind == PaperTexture::ColdPress) {
    // Faint horizontal fibres.
    cv::Mat fib = tileNoise(size, 64, rng);
    cv::Mat k = cv::getGaussianKernel(31, 8.0, CV_32F).t();
    cv::Mat padded, blurred;
    cv::copyMakeBorder(fib, padded, 0, 0, 16, 16, cv::BORDER_WRAP);  // filters don't wrap
    cv::filter2D(padded, blurred, -1, k);
    acc += 0.25f * blurred(cv::Rect(16, 0, size, size));
  }
  double mn, mx;
  cv::minMaxLoc(acc, &mn, &mx);
  cv::Mat out;
  acc.convertTo(out, CV_8U, 255.0 / std::max(1e-6, mx - mn), -mn * 255.0 / std::max(1e-6, mx - mn));
  return out;
}

}  // namespace sf::colour
