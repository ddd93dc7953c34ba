// Chen et al., §IV: importance maps from files (a painted mask, or the E(p) a 3D render wrote),
// combination of maps, and saving them for reuse.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::importance {

// Reads an 8-bit or 16-bit PNG (or any 8/16-bit image OpenCV reads), or a float EXR / PFM /
// TIFF, into I in [0, 1] (CV_32F). Colour files use their first channel after conversion to
// grey. `expected` (when non-empty) must match the file's size: the error says both sizes.
Result<cv::Mat> loadImportanceMap(const std::filesystem::path& path, const cv::Size& expected = {});

// Writes I: .png as 16-bit, .jpg as 8-bit, .exr / .pfm / .tiff as float. Atomic (temp file +
// rename).
Status saveImportanceMap(const std::filesystem::path& path, const cv::Mat& importance);

enum class CombineOp { Multiply, Min, Max, Mean };
Result<CombineOp> parseCombineOp(const std::string& name);
// Element-wise combination (e.g. saliency x gradient); sizes must match.
Result<cv::Mat> combineMaps(const cv::Mat& a, const cv::Mat& b, CombineOp op);

}  // namespace sf::importance
