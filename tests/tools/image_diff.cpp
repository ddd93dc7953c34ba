// sf_image_diff A B [--max N]: the per-pixel difference of two images of the same size and type
// (8-bit steps for 8-bit images), for scripts/compare-frames.sh. Prints
// "max M mean X over_1 K" and exits 1 when M exceeds N (default 1), 2 when they cannot be compared.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--max")) {
    std::fprintf(stderr, "usage: sf_image_diff A B [--max N]\n");
    return 2;
  }
  const double limit = argc == 5 ? std::atof(argv[4]) : 1.0;
  const cv::Mat a = cv::imread(argv[1], cv::IMREAD_UNCHANGED), b = cv::imread(argv[2], cv::IMREAD_UNCHANGED);
  if (a.empty() || b.empty()) {
    std::fprintf(stderr, "sf_image_diff: cannot read %s\n", a.empty() ? argv[1] : argv[2]);
    return 2;
  }
  if (a.size() != b.size() || a.type() != b.type()) {
    std::fprintf(stderr, "sf_image_diff: %s and %s differ in size or type\n", argv[1], argv[2]);
    return 2;
  }
  cv::Mat d;
  cv::absdiff(a.reshape(1), b.reshape(1), d);
  double maxDiff = 0;
  cv::minMaxLoc(d, nullptr, &maxDiff);
  const double mean = cv::mean(d)[0];
  const int over1 = cv::countNonZero(d > 1);
  std::printf("max %g mean %.5f over_1 %d\n", maxDiff, mean, over1);
  return maxDiff > limit ? 1 : 0;
}
