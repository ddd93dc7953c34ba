// Chen et al., §IV: importance maps read from and written to files, and combined.
#include "sf/importance/map_io.h"

#include <cstdlib>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/strings.h"

namespace sf::importance {

namespace fs = std::filesystem;

namespace {
// OpenCV 4.6 reads and writes OpenEXR only when this is set before the first EXR call.
void enableExr() { ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0); }
}  // namespace

Result<cv::Mat> loadImportanceMap(const fs::path& path, const cv::Size& expected) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error::at(path.string(), "no such file");
  enableExr();
  cv::Mat m = cv::imread(path.string(), cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH);
  if (m.empty()) return Error::at(path.string(), "cannot read as an image (PNG, EXR, PFM, ...)");
  if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  if (m.channels() == 3) {
    std::vector<cv::Mat> ch;
    cv::split(m, ch);
    m = ch[0] * (1.0 / 3) + ch[1] * (1.0 / 3) + ch[2] * (1.0 / 3);  // equal channels stay exact
  }
  cv::Mat I;
  switch (m.depth()) {
    case CV_8U: m.convertTo(I, CV_32F, 1.0 / 255.0); break;
    case CV_16U: m.convertTo(I, CV_32F, 1.0 / 65535.0); break;
    case CV_32F:
    case CV_64F: m.convertTo(I, CV_32F); break;
    default: return Error::at(path.string(), "unsupported pixel type (use 8/16-bit or float)");
  }
  cv::patchNaNs(I, 0.0);
  cv::min(cv::max(I, 0.0), 1.0, I);
  if (expected.width > 0 && I.size() != expected) {
    std::ostringstream s;
    s << "the map is " << I.cols << "x" << I.rows << " but the image is " << expected.width << "x"
      << expected.height << " (sizes must match)";
    return Error::at(path.string(), s.str());
  }
  return I;
}

Status saveImportanceMap(const fs::path& path, const cv::Mat& I) {
  if (I.empty() || I.type() != CV_32F) return Error::at(path.string(), "no importance map to save");
  const std::string ext = toLower(path.extension().string());
  cv::Mat out;
  if (ext == ".png") I.convertTo(out, CV_16U, 65535.0);
  else if (ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") I.convertTo(out, CV_8U, 255.0);
  else if (ext == ".exr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff") out = I;
  else return Error::at(path.string(), "unknown map format \"" + ext + "\" (png, exr, pfm, tiff, jpg)");
  enableExr();
  return produceFileAtomic(path, [&](const fs::path& tmp) -> Status {
    try {
      if (!cv::imwrite(tmp.string(), out)) return Error::at(path.string(), "cannot write");
    } catch (const cv::Exception& e) {
      return Error::at(path.string(), std::string("cannot write: ") + e.what());
    }
    return okStatus();
  });
}

Result<CombineOp> parseCombineOp(const std::string& name) {
  std::string s = toLower(name);
  if (s == "multiply" || s == "mul" || s == "x" || s == "*") return CombineOp::Multiply;
  if (s == "min") return CombineOp::Min;
  if (s == "max") return CombineOp::Max;
  if (s == "mean" || s == "average") return CombineOp::Mean;
  return Error{"unknown combination \"" + name + "\" (multiply, min, max, mean)"};
}

Result<cv::Mat> combineMaps(const cv::Mat& a, const cv::Mat& b, CombineOp op) {
  if (a.empty() || b.empty()) return Error{"combine: an importance map is empty"};
  if (a.size() != b.size()) return Error{"combine: the importance maps differ in size"};
  if (a.type() != CV_32F || b.type() != CV_32F) return Error{"combine: maps must be float"};
  cv::Mat out;
  switch (op) {
    case CombineOp::Multiply: out = a.mul(b); break;
    case CombineOp::Min: cv::min(a, b, out); break;
    case CombineOp::Max: cv::max(a, b, out); break;
    case CombineOp::Mean: out = 0.5 * (a + b); break;
  }
  return out;
}

}  // namespace sf::importance
