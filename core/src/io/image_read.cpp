// Image input: every photo, texture and importance map is read here, after its header's declared
// size is checked, so that a few bytes claiming 100000 x 100000 pixels cannot make us allocate
// gigabytes (a "decompression bomb").
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <cstdint>
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sf/base/input_file.h"
#include "sf/base/library_quiet.h"
#include "sf/io/image_io.h"

namespace sf::io {
namespace fs = std::filesystem;

namespace {

std::uint32_t be16(const std::uint8_t* p) { return (std::uint32_t{p[0]} << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) { return (be16(p) << 16) | be16(p + 2); }
std::uint32_t le16(const std::uint8_t* p) { return (std::uint32_t{p[1]} << 8) | p[0]; }
std::uint32_t le32(const std::uint8_t* p) { return (le16(p + 2) << 16) | le16(p); }
std::uint32_t le24(const std::uint8_t* p) { return (std::uint32_t{p[2]} << 16) | le16(p); }

std::optional<cv::Size> sizeOf(std::uint64_t w, std::uint64_t h) {
  // cv::Size holds ints; anything wider is absurd anyway and is reported as the largest int.
  auto clamp = [](std::uint64_t v) { return static_cast<int>(std::min<std::uint64_t>(v, 0x7fffffff)); };
  return cv::Size(clamp(w), clamp(h));
}

// JPEG: walk the marker segments up to the first start-of-frame.
std::optional<cv::Size> jpegSize(std::ifstream& in) {
  in.seekg(2);
  for (int guard = 0; guard < 4096; ++guard) {
    std::uint8_t m[4];
    if (!in.read(reinterpret_cast<char*>(m), 2)) return std::nullopt;
    if (m[0] != 0xFF) return std::nullopt;
    while (m[1] == 0xFF) {  // fill bytes
      if (!in.read(reinterpret_cast<char*>(m + 1), 1)) return std::nullopt;
    }
    const std::uint8_t marker = m[1];
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) continue;
    if (!in.read(reinterpret_cast<char*>(m), 2)) return std::nullopt;
    const std::uint32_t len = be16(m);
    if (len < 2) return std::nullopt;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      std::uint8_t f[5];
      if (!in.read(reinterpret_cast<char*>(f), 5)) return std::nullopt;
      return sizeOf(be16(f + 3), be16(f + 1));
    }
    in.seekg(len - 2, std::ios::cur);
  }
  return std::nullopt;
}

// TIFF: the first IFD's ImageWidth (256) and ImageLength (257).
std::optional<cv::Size> tiffSize(std::ifstream& in, bool little) {
  auto u16 = [&](const std::uint8_t* p) { return little ? le16(p) : be16(p); };
  auto u32 = [&](const std::uint8_t* p) { return little ? le32(p) : be32(p); };
  std::uint8_t h[8];
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(h), 8)) return std::nullopt;
  in.seekg(u32(h + 4));
  std::uint8_t n[2];
  if (!in.read(reinterpret_cast<char*>(n), 2)) return std::nullopt;
  std::uint64_t w = 0, ht = 0;
  for (std::uint32_t i = 0, count = std::min<std::uint32_t>(u16(n), 4096); i < count; ++i) {
    std::uint8_t e[12];
    if (!in.read(reinterpret_cast<char*>(e), 12)) break;
    const std::uint32_t tag = u16(e), type = u16(e + 2);
    const std::uint32_t v = type == 3 ? u16(e + 8) : u32(e + 8);
    if (tag == 256) w = v;
    if (tag == 257) ht = v;
  }
  if (w == 0 && ht == 0) return std::nullopt;
  return sizeOf(w, ht);
}

// PNM (P1-P6) and PFM: "P6 <w> <h> ..." with comments.
std::optional<cv::Size> pnmSize(std::ifstream& in) {
  in.seekg(2);
  long v[2] = {0, 0};
  for (long& x : v) {
    int c = in.get();
    while (c == '#' || std::isspace(c)) {
      if (c == '#')
        while (c != '\n' && c != EOF) c = in.get();
      c = in.get();
    }
    if (!std::isdigit(c)) return std::nullopt;
    for (int digits = 0; std::isdigit(c) && digits < 12; ++digits, c = in.get()) x = x * 10 + (c - '0');
  }
  return sizeOf(static_cast<std::uint64_t>(v[0]), static_cast<std::uint64_t>(v[1]));
}

}  // namespace

std::optional<cv::Size> declaredImageSize(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::array<std::uint8_t, 32> h{};
  in.read(reinterpret_cast<char*>(h.data()), h.size());
  const auto got = static_cast<std::size_t>(in.gcount());
  in.clear();
  const std::uint8_t* p = h.data();
  if (got >= 24 && be32(p) == 0x89504E47u && be32(p + 12) == 0x49484452u)  // PNG IHDR
    return sizeOf(be32(p + 16), be32(p + 20));
  if (got >= 3 && p[0] == 0xFF && p[1] == 0xD8 && p[2] == 0xFF) return jpegSize(in);
  if (got >= 26 && p[0] == 'B' && p[1] == 'M') {
    const auto w = static_cast<std::int32_t>(le32(p + 18)), ht = static_cast<std::int32_t>(le32(p + 22));
    return sizeOf(static_cast<std::uint64_t>(std::abs(static_cast<long long>(w))),
                  static_cast<std::uint64_t>(std::abs(static_cast<long long>(ht))));
  }
  if (got >= 30 && be32(p) == 0x52494646u && be32(p + 8) == 0x57454250u) {  // RIFF....WEBP
    if (be32(p + 12) == 0x56503858u) return sizeOf(le24(p + 24) + 1, le24(p + 27) + 1);  // VP8X
    if (be32(p + 12) == 0x5650384Cu) {                                                    // VP8L
      const std::uint32_t b = le32(p + 21);
      return sizeOf((b & 0x3FFF) + 1, ((b >> 14) & 0x3FFF) + 1);
    }
    if (be32(p + 12) == 0x56503820u) return sizeOf(le16(p + 26) & 0x3FFF, le16(p + 28) & 0x3FFF);  // VP8
  }
  if (got >= 8 && p[0] == 'I' && p[1] == 'I' && p[2] == 42 && p[3] == 0) return tiffSize(in, true);
  if (got >= 8 && p[0] == 'M' && p[1] == 'M' && p[2] == 0 && p[3] == 42) return tiffSize(in, false);
  if (got >= 3 && p[0] == 'P' && ((p[1] >= '1' && p[1] <= '6') || p[1] == 'f' || p[1] == 'F')) return pnmSize(in);
  return std::nullopt;
}

Result<cv::Mat> readImage(const fs::path& path, int cvFlags, std::string_view what) {
  const std::string where = path.string();
  const std::string w(what);
  if (Status st = checkInputFile(path); !st.ok()) return Error{w + " " + st.error().message};
  const std::uint64_t maxPixels = inputLimits().maxImagePixels;
  if (auto size = declaredImageSize(path)) {
    const auto pixels = static_cast<std::uint64_t>(size->width) * static_cast<std::uint64_t>(size->height);
    if (size->width <= 0 || size->height <= 0)
      return Error::at(where, w + ": the header declares a " + std::to_string(size->width) + "x" +
                                  std::to_string(size->height) + " image");
    if (pixels > maxPixels)
      return Error::at(where, w + ": the header declares " + std::to_string(size->width) + "x" +
                                  std::to_string(size->height) + " pixels, over the limit of " +
                                  std::to_string(maxPixels / 1000000) + " megapixels (--max-image-pixels)");
  }
  cv::Mat m;
  try {
    LibraryQuiet quiet;
    m = cv::imread(path.string(), cvFlags);
  } catch (const cv::Exception&) {
    m.release();
  } catch (const std::exception&) {
    m.release();
  }
  if (m.empty()) return Error::at(where, w + ": cannot read as an image (damaged, or not an image format OpenCV reads)");
  if (static_cast<std::uint64_t>(m.total()) > maxPixels)
    return Error::at(where, w + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                                " pixels, over the limit (--max-image-pixels)");
  return m;
}

}  // namespace sf::io
