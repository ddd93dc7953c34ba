// Image output: PNG/JPEG through OpenCV, float maps as PFM (and EXR where OpenCV has it),
// all written atomically.
#pragma once

#include <filesystem>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::io {

// 8-bit BGR/BGRA/gray images; the format follows the extension (.png, .jpg, .bmp, .tif).
Status writeImage(const std::filesystem::path& path, const cv::Mat& image);
// A single-channel CV_32F map as PFM (.pfm) or EXR (.exr).
Status writeFloatImage(const std::filesystem::path& path, const cv::Mat& map);
// Reads PFM written by writeFloatImage (or any PFM, grey or colour -> first channel).
Result<cv::Mat> readPfm(const std::filesystem::path& path);

}  // namespace sf::io
