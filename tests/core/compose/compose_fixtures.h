// Small synthetic images for the compose tests (fixed seeds).
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace sf::test {

// A colourful image: a hue ramp, a dark square, and mild fixed-seed noise.
inline cv::Mat colourfulImage(int w = 96, int h = 64, int noise = 8) {
  cv::Mat hsv(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      hsv.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x * 170 / w), 200, static_cast<uchar>(120 + y * 100 / h));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  cv::rectangle(bgr, cv::Rect(w / 3, h / 3, w / 4, h / 3), cv::Scalar(30, 40, 50), cv::FILLED);
  if (noise > 0) {
    cv::Mat n(bgr.size(), CV_16SC3);
    cv::RNG rng(7);
    rng.fill(n, cv::RNG::UNIFORM, -noise, noise + 1);
    cv::Mat b16;
    bgr.convertTo(b16, CV_16SC3);
    b16 += n;
    b16.convertTo(bgr, CV_8UC3);
  }
  return bgr;
}

// A vertical step edge at x = edgeX (dark | bright), with fixed-seed noise.
inline cv::Mat stepImage(int w, int h, int edgeX, int noise = 10) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(200, 190, 180));
  img(cv::Rect(0, 0, edgeX, h)).setTo(cv::Scalar(40, 60, 90));
  cv::Mat n(img.size(), CV_16SC3);
  cv::RNG rng(11);
  rng.fill(n, cv::RNG::UNIFORM, -noise, noise + 1);
  cv::Mat b16;
  img.convertTo(b16, CV_16SC3);
  b16 += n;
  b16.convertTo(img, CV_8UC3);
  return img;
}

inline int maxAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  double mx = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &mx);
  return static_cast<int>(mx);
}

}  // namespace sf::test
