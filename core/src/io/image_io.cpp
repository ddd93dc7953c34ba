#include "sf/io/image_io.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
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
  const std::string where = path.string();
  SF_TRY(checkInputFile(path));
  std::error_code ec;
  const std::uintmax_t fileBytes = fs::file_size(path, ec);
  if (ec) return Error::at(where, "cannot size: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::at(where, "cannot open");
  // Header: "Pf" or "PF", whitespace, width, whitespace, height, whitespace, scale, one
  // whitespace character, then the data. Read from at most the first 256 bytes.
  std::string head(256, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::size_t p = 0;
  auto skipSpace = [&] {
    std::size_t n = 0;
    while (p < head.size() && std::isspace(static_cast<unsigned char>(head[p]))) ++p, ++n;
    return n;
  };
  auto token = [&] {
    std::size_t b = p;
    while (p < head.size() && !std::isspace(static_cast<unsigned char>(head[p]))) ++p;
    return head.substr(b, p - b);
  };
  const std::string magic = token();
  if (magic != "Pf" && magic != "PF") return Error::at(where, "not a PFM file (it must start with \"Pf\" or \"PF\")");
  skipSpace();
  const std::string ws = token();
  skipSpace();
  const std::string hs = token();
  skipSpace();
  const std::string ss = token();
  if (p >= head.size() || !std::isspace(static_cast<unsigned char>(head[p])))
    return Error::at(where, "PFM header is cut short or malformed");
  ++p;  // the one whitespace character before the data
  const auto w = parseInt(ws), h = parseInt(hs);
  const auto scale = parseDouble(ss);
  if (!w || !h || !scale)
    return Error::at(where, "PFM header \"" + magic + " " + ws + " " + hs + " " + ss +
                                "\" is malformed (expected width, height and scale)");
  if (*w < 1 || *h < 1 || *w > 1000000 || *h > 1000000)
    return Error::at(where, "PFM header declares a " + ws + "x" + hs + " image (each side must lie in [1, 1000000])");
  if (!std::isfinite(*scale) || *scale == 0.0)
    return Error::at(where, "PFM scale \"" + ss + "\" must be a finite, non-zero number");
  const std::uint64_t pixels = static_cast<std::uint64_t>(*w) * static_cast<std::uint64_t>(*h);
  const std::uint64_t maxPixels = inputLimits().maxImagePixels;
  if (pixels > maxPixels)
    return Error::at(where, "PFM header declares " + ws + "x" + hs + " pixels, over the limit of " +
                                std::to_string(maxPixels / 1000000) + " megapixels (--max-image-pixels)");
  const int ch = magic == "PF" ? 3 : 1;
  const std::uint64_t dataBytes = pixels * static_cast<std::uint64_t>(ch) * sizeof(float);
  if (fileBytes < p || fileBytes - p < dataBytes)
    return Error::at(where, "PFM data is cut short: the header declares " + ws + "x" + hs + " pixels (" +
                                std::to_string(dataBytes) + " bytes), the file holds " +
                                std::to_string(fileBytes - std::min<std::uintmax_t>(fileBytes, p)));
  const int W = static_cast<int>(*w), H = static_cast<int>(*h);
  in.clear();
  in.seekg(static_cast<std::streamoff>(p));
  std::vector<float> row(static_cast<std::size_t>(W) * static_cast<std::size_t>(ch));
  cv::Mat out(H, W, CV_32FC1);
  const bool bigEndian = *scale > 0;
  for (int y = 0; y < H; ++y) {  // bottom row first
    in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
    if (!in) return Error::at(where, "PFM data is cut short");
    float* o = out.ptr<float>(H - 1 - y);
    for (int x = 0; x < W; ++x) {
      float f = row[static_cast<std::size_t>(x) * static_cast<std::size_t>(ch)];
      if (bigEndian) {
        std::uint32_t u;
        std::memcpy(&u, &f, 4);
        u = __builtin_bswap32(u);
        std::memcpy(&f, &u, 4);
      }
      o[x] = f;
    }
  }
  return out;
}

}  // namespace sf::io
