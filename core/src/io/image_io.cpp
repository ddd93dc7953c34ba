#include "sf/io/image_io.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/strings.h"

namespace sf::io {
namespace fs = std::filesystem;

Status writeImage(const fs::path& path, const cv::Mat& image) {
  if (image.empty()) return Error::at(path.string(), "nothing to write (empty image)");
  std::string ext = toLower(path.extension().string());
  if (ext.empty()) return Error::at(path.string(), "give the output an extension (.png, .jpg)");
  std::vector<std::uint8_t> buf;
  try {
    if (!cv::imencode(ext, image, buf)) return Error::at(path.string(), "cannot encode as " + ext);
  } catch (const cv::Exception& e) {
    return Error::at(path.string(), "cannot encode as " + ext + " (unsupported format?)");
  }
  return writeFileAtomic(path, std::span<const std::uint8_t>(buf));
}

Status writeFloatImage(const fs::path& path, const cv::Mat& map) {
  if (map.empty() || map.type() != CV_32FC1) return Error::at(path.string(), "expected a one-channel float map");
  std::string ext = toLower(path.extension().string());
  if (ext == ".exr") {
    std::vector<std::uint8_t> buf;
    try {
      if (cv::imencode(".exr", map, buf)) return writeFileAtomic(path, std::span<const std::uint8_t>(buf));
    } catch (const cv::Exception&) {
    }
    return Error::at(path.string(), "this OpenCV build cannot write EXR; use .pfm");
  }
  if (ext != ".pfm") return Error::at(path.string(), "float maps are written as .pfm or .exr");
  // PFM: "Pf\nW H\n-1.0\n" then little-endian floats, bottom row first.
  std::ostringstream head;
  head << "Pf\n" << map.cols << " " << map.rows << "\n-1.0\n";
  std::string h = head.str();
  std::vector<std::uint8_t> buf(h.begin(), h.end());
  std::size_t rowBytes = static_cast<std::size_t>(map.cols) * sizeof(float);
  for (int y = map.rows - 1; y >= 0; --y) {
    const auto* row = map.ptr<std::uint8_t>(y);
    buf.insert(buf.end(), row, row + rowBytes);
  }
  return writeFileAtomic(path, std::span<const std::uint8_t>(buf));
}

Result<cv::Mat> readPfm(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::at(path.string(), "cannot open");
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  in >> magic >> w >> h >> scale;
  in.get();
  if ((magic != "Pf" && magic != "PF") || w <= 0 || h <= 0 || w > 65536 || h > 65536)
    return Error::at(path.string(), "not a PFM file");
  int ch = magic == "PF" ? 3 : 1;
  std::vector<float> data(static_cast<std::size_t>(w) * h * ch);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
  if (!in) return Error::at(path.string(), "PFM data is cut short");
  cv::Mat out(h, w, CV_32FC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.at<float>(h - 1 - y, x) = data[(static_cast<std::size_t>(y) * w + x) * ch];
  if (scale > 0) {  // big-endian data: swap bytes
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float& f = out.at<float>(y, x);
        std::uint32_t u;
        std::memcpy(&u, &f, 4);
        u = __builtin_bswap32(u);
        std::memcpy(&f, &u, 4);
      }
  }
  return out;
}

}  // namespace sf::io
