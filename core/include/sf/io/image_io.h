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

// An image as the styles read it, 8-bit BGR: 16-bit is scaled by 1/257, float and other depths by
// 255 (so [0, 1] spans 0..255, saturating); grey is repeated, alpha dropped. Other channel counts
// are an error.
Result<cv::Mat> toBgr8(const cv::Mat& image);
// A render's normal layer as compose reads it: 3 channels (alpha dropped), 16-bit scaled to
// 8-bit, float kept (normals in [-1, 1]; other depths become float). Other channel counts are an
// error.
Result<cv::Mat> toNormalLayer(const cv::Mat& normals);
// readImage (unchanged) then toBgr8 / toNormalLayer; errors name the file and `what` it is.
Result<cv::Mat> readBgr8(const std::filesystem::path& path, std::string_view what);
Result<cv::Mat> readNormalLayer(const std::filesystem::path& path, std::string_view what);

// 8-bit BGR/BGRA/gray images; the format follows the extension (.png, .jpg, .bmp, .tif).
Status writeImage(const std::filesystem::path& path, const cv::Mat& image);
// A single-channel CV_32F map as PFM (.pfm) or EXR (.exr).
Status writeFloatImage(const std::filesystem::path& path, const cv::Mat& map);
// Reads PFM written by writeFloatImage (or any PFM, grey or colour -> first channel).
Result<cv::Mat> readPfm(const std::filesystem::path& path);

}  // namespace sf::io
