// sf_image_diff A B [--max N] [--alpha] [--max-mean X]: the per-pixel difference of two images of
// the same size and type (8-bit steps for 8-bit images), for scripts/compare-frames.sh and the
// SVG check. Prints "max M mean X over_1 K" and exits 1 when M exceeds N (default 1) or the mean
// exceeds X (when given), 2 when they cannot be compared. --alpha compares the alpha channels of
// two 4-channel images alone, and adds "ink_mean Y": the mean over the pixels where either has
// alpha (the lines themselves, not the empty image around them).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
  auto usage = [] {
    std::fprintf(stderr, "usage: sf_image_diff A B [--max N] [--alpha] [--max-mean X]\n");
    return 2;
  };
  if (argc < 3) return usage();
  double limit = 1.0, meanLimit = -1.0;
  bool alpha = false;
  for (int i = 3; i < argc; ++i) {
    const std::string o = argv[i];
    if (o == "--alpha") alpha = true;
    else if (o == "--max" && i + 1 < argc) limit = std::atof(argv[++i]);
    else if (o == "--max-mean" && i + 1 < argc) meanLimit = std::atof(argv[++i]);
    else return usage();
  }
  cv::Mat a = cv::imread(argv[1], cv::IMREAD_UNCHANGED), b = cv::imread(argv[2], cv::IMREAD_UNCHANGED);
  if (a.empty() || b.empty()) {
    std::fprintf(stderr, "sf_image_diff: cannot read %s\n", a.empty() ? argv[1] : argv[2]);
    return 2;
  }
  if (a.size() != b.size() || a.type() != b.type()) {
    std::fprintf(stderr, "sf_image_diff: %s and %s differ in size or type\n", argv[1], argv[2]);
    return 2;
  }
  if (alpha) {
    if (a.channels() != 4) {
      std::fprintf(stderr, "sf_image_diff: --alpha needs two images with alpha (%s has %d channels)\n", argv[1], a.channels());
      return 2;
    }
    cv::extractChannel(a, a, 3);
    cv::extractChannel(b, b, 3);
  }
  cv::Mat d;
  cv::absdiff(a.reshape(1), b.reshape(1), d);
  double maxDiff = 0;
  cv::minMaxLoc(d, nullptr, &maxDiff);
  const double mean = cv::mean(d)[0];
  const int over1 = cv::countNonZero(d > 1);
  std::printf("max %g mean %.5f over_1 %d", maxDiff, mean, over1);
  if (alpha) {
    const cv::Mat ink = (a > 0) | (b > 0);
    std::printf(" ink_mean %.5f ink_pixels %d", cv::countNonZero(ink) ? cv::mean(d, ink)[0] : 0.0, cv::countNonZero(ink));
  }
  std::printf("\n");
  return maxDiff > limit || (meanLimit >= 0 && mean > meanLimit) ? 1 : 0;
}
