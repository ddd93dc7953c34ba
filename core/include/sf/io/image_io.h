// Image output: PNG/JPEG through OpenCV, float maps as PFM (and EXR where OpenCV has it),
// all written atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::io {

// Reads an image through OpenCV (`cvFlags` as for cv::imread) after checking that the file is a
// regular file and that the size its header declares stays within InputLimits::maxImagePixels
// (PNG, JPEG, BMP, WebP, PNM, TIFF, HDR headers are read; others rely on OpenCV's own limit).
// Errors name the file and `what` it is ("texture", "image", "importance map").
Result<cv::Mat> readImage(const std::filesystem::path& path, int cvFlags, std::string_view what);
// The width and height a file's header declares, or nullopt for formats it does not know.
std::optional<cv::Size> declaredImageSize(const std::filesystem::path& path);

// 8-bit BGR/BGRA/gray images; the format follows the extension (.png, .jpg, .bmp, .tif).
Status writeImage(const std::filesystem::path& path, const cv::Mat& image);
// A single-channel CV_32F map as PFM (.pfm) or EXR (.exr).
Status writeFloatImage(const std::filesystem::path& path, const cv::Mat& map);
// Reads PFM written by writeFloatImage (or any PFM, grey or colour -> first channel).
Result<cv::Mat> readPfm(const std::filesystem::path& path);

}  // namespace sf::io
