// Images as read brought to what the styles take: 8-bit BGR colour, 3-channel normals.
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sf/io/image_io.h"

namespace sf::io {

namespace {
std::string channelsError(const char* wanted, int got) {
  return std::string("expected ") + wanted + ", got " + std::to_string(got) + " channel" + (got == 1 ? "" : "s");
}

Result<cv::Mat> readAs(const std::filesystem::path& path, std::string_view what,
                       Result<cv::Mat> (*convert)(const cv::Mat&)) {
  SF_ASSIGN(cv::Mat m, readImage(path, cv::IMREAD_UNCHANGED, what));
  auto c = convert(m);
  if (!c) return Error::at(path.string(), std::string(what) + ": " + c.error().message);
  return c;
}
}  // namespace

Result<cv::Mat> toBgr8(const cv::Mat& image) {
  if (image.empty()) return Error{"the image is empty"};
  const int n = image.channels();
  if (n != 1 && n != 3 && n != 4) return Error{channelsError("1 (grey), 3 (colour) or 4 (with alpha)", n)};
  cv::Mat m = image;
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 257);
  else if (m.depth() != CV_8U) m.convertTo(m, CV_8U, 255.0);
  if (n == 1) cv::cvtColor(m, m, cv::COLOR_GRAY2BGR);
  if (n == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  return m;
}

Result<cv::Mat> toNormalLayer(const cv::Mat& normals) {
  if (normals.empty()) return Error{"the normal layer is empty"};
  const int n = normals.channels();
  if (n != 3 && n != 4) return Error{channelsError("a normal layer of 3 channels (4 with alpha)", n)};
  cv::Mat m = normals;
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 257);
  else if (m.depth() != CV_8U && m.depth() != CV_32F) m.convertTo(m, CV_32F);
  if (n == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  return m;
}

Result<cv::Mat> readBgr8(const std::filesystem::path& path, std::string_view what) {
  return readAs(path, what, &toBgr8);
}

Result<cv::Mat> readNormalLayer(const std::filesystem::path& path, std::string_view what) {
  return readAs(path, what, &toNormalLayer);
}

}  // namespace sf::io
