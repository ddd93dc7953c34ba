// Image files -> sf::io::readImage (every photo and texture read) and sf::io::readPfm.
//   byte 0 picks the file extension and the call (the bytes are written to a scratch file, since
//   both read paths; OpenCV picks the decoder by content, the extension matters for PFM/EXR)
//   rest: the file
#include <array>

#include <opencv2/imgcodecs.hpp>

#include "fuzz_common.h"
#include "sf/io/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  if (size < 1) return 0;
  static constexpr std::array<const char*, 10> exts{".png", ".jpg", ".bmp", ".webp", ".ppm",
                                                    ".tif", ".hdr", ".exr", ".pfm", ".pgm"};
  static constexpr std::array<int, 4> flags{cv::IMREAD_COLOR, cv::IMREAD_UNCHANGED,
                                            cv::IMREAD_GRAYSCALE, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR};
  const char* ext = exts[data[0] % exts.size()];
  const int flag = flags[(data[0] / exts.size()) % flags.size()];
  const bool pfm = (data[0] / (exts.size() * flags.size())) & 1;
  auto path = sf::fuzz::writeScratch("image", ext, data + 1, size - 1);
  if (pfm) {
    auto r = sf::io::readPfm(path);
    if (r.ok() && (r->empty() || r->channels() != 1))
      sf::fuzz::fail("fuzz_image", "readPfm returned an empty or multi-channel map");
  } else {
    auto r = sf::io::readImage(path, flag, "image");
    if (r.ok()) {
      if (r->empty()) sf::fuzz::fail("fuzz_image", "readImage returned an empty image");
      if (r->total() > sf::inputLimits().maxImagePixels)
        sf::fuzz::fail("fuzz_image", "readImage returned more pixels than the limit");
    }
  }
  return 0;
}
