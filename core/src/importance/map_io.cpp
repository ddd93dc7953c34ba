// Chen et al., §IV: importance maps read from and written to files, and combined.
#include "sf/importance/map_io.h"

#include <cstdlib>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/strings.h"
#include "sf/io/image_io.h"

namespace sf::importance {

namespace fs = std::filesystem;

namespace {
// OpenCV 4.6 reads and writes OpenEXR only when this is set before the first EXR call.
void enableExr() { ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0); }
}  // namespace

Result<cv::Mat> loadImportanceMap(const fs::path& path, const cv::Size& expected) {
  const std::string where = path.string();
  enableExr();
  cv::Mat m;
  if (toLower(path.extension().string()) == ".pfm") {
    SF_ASSIGN(m, io::readPfm(path));
  } else {
    SF_ASSIGN(m, io::readImage(path, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH, "importance map"));
  }
  if (m.empty() || m.rows == 0 || m.cols == 0) return Error::at(where, "importance map: the image is empty");
  if (m.dims != 2) return Error::at(where, "importance map: not a 2-D image");
  double scale = 1.0;
  switch (m.depth()) {
    case CV_8U: scale = 1.0 / 255.0; break;
    case CV_16U: scale = 1.0 / 65535.0; break;
    case CV_32F:
    case CV_64F: {
      cv::Point at;
      if (!cv::checkRange(m, true, &at, -1e30, 1e30)) {
        std::ostringstream s;
        s << "importance map: the value at pixel (" << at.x << ", " << at.y
          << ") is not a finite number (NaN, infinity or beyond 1e30)";
        return Error::at(where, s.str());
      }
      break;
    }
    default: return Error::at(where, "importance map: unsupported pixel type (use 8/16-bit or float)");
  }
  switch (m.channels()) {
    case 1: break;
    case 2: cv::extractChannel(m, m, 0); break;  // grey + alpha: the grey
    case 3:
    case 4: {  // grey from the colour channels (alpha ignored)
      std::vector<cv::Mat> ch;
      cv::split(m, ch);
      cv::Mat f[3];
      for (int c = 0; c < 3; ++c) ch[static_cast<std::size_t>(c)].convertTo(f[c], CV_64F);
      m = (f[0] + f[1] + f[2]) * (1.0 / 3);  // equal channels stay exact
      break;
    }
    default:
      return Error::at(where, "importance map: " + std::to_string(m.channels()) +
                                  " channels (use a grey, RGB or RGBA image)");
  }
  cv::Mat I;
  m.convertTo(I, CV_32F, scale);
  cv::min(cv::max(I, 0.0), 1.0, I);
  if (expected.width > 0 && I.size() != expected) {
    std::ostringstream s;
    s << "the map is " << I.cols << "x" << I.rows << " but the image is " << expected.width << "x"
      << expected.height << " (sizes must match)";
    return Error::at(where, s.str());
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
