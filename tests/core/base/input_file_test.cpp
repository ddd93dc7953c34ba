// Input checks shared by every reader: regular files only, referenced files stay in their
// folder, limits parsed and enforced, JSON nesting measured without recursion.
#include <fstream>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "sf/base/input_file.h"
#include "sf/io/image_io.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) { return sf::test::freshDir(name); }
struct LimitsGuard {
  sf::InputLimits saved = sf::inputLimits();
  ~LimitsGuard() { sf::setInputLimits(saved); }
};
}  // namespace

TEST(InputFile, RefusesFifosFoldersAndDevicesWithoutBlocking) {
  const fs::path d = freshDir("kinds");
  ASSERT_EQ(::mkfifo((d / "fifo.obj").c_str(), 0600), 0);
  auto fifo = sf::checkInputFile(d / "fifo.obj");
  ASSERT_FALSE(fifo.ok());
  EXPECT_NE(fifo.error().message.find("a FIFO, not a regular file"), std::string::npos) << fifo.error().message;
  auto folder = sf::checkInputFile(d);
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("a folder"), std::string::npos);
  auto dev = sf::checkInputFile("/dev/null");
  ASSERT_FALSE(dev.ok());
  EXPECT_NE(dev.error().message.find("character device"), std::string::npos);
  auto missing = sf::checkInputFile(d / "none.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no such file"), std::string::npos);
  std::ofstream(d / "ok.obj") << "v 0 0 0\n";
  EXPECT_TRUE(sf::checkInputFile(d / "ok.obj").ok());
}

TEST(InputFile, ReferencedFilesStayInsideTheReferringFilesFolder) {
  LimitsGuard guard;
  const fs::path d = freshDir("refs");
  fs::create_directories(d / "model" / "tex");
  std::ofstream(d / "model" / "tex" / "a.png") << "x";
  std::ofstream(d / "outside.png") << "x";
  const fs::path model = d / "model" / "m.obj";
  EXPECT_TRUE(sf::resolveReferencedFile(model, "tex/a.png", "texture").ok());
  EXPECT_TRUE(sf::resolveReferencedFile(model, "tex/../tex/a.png", "texture").ok());
  auto up = sf::resolveReferencedFile(model, "../outside.png", "texture");
  ASSERT_FALSE(up.ok());
  EXPECT_NE(up.error().message.find("outside the model's folder"), std::string::npos) << up.error().message;
  EXPECT_NE(up.error().message.find("texture \"../outside.png\""), std::string::npos);
  auto abs = sf::resolveReferencedFile(model, "/etc/passwd", "texture");
  ASSERT_FALSE(abs.ok());
  EXPECT_NE(abs.error().message.find("absolute path"), std::string::npos);
  // A symlink inside the folder that points out of it is an escape too.
  fs::create_symlink(d / "outside.png", d / "model" / "tex" / "link.png");
  EXPECT_FALSE(sf::resolveReferencedFile(model, "tex/link.png", "texture").ok());
  // With the user's consent, both are followed.
  sf::InputLimits l = sf::inputLimits();
  l.allowExternalFiles = true;
  sf::setInputLimits(l);
  EXPECT_TRUE(sf::resolveReferencedFile(model, "../outside.png", "texture").ok());
  EXPECT_TRUE(sf::resolveReferencedFile(model, "tex/link.png", "texture").ok());
  // Non-regular files stay refused even then.
  EXPECT_FALSE(sf::resolveReferencedFile(model, "/dev/stdin", "texture").ok());
}

TEST(InputFile, ParsesByteSizes) {
  EXPECT_EQ(sf::parseByteSize("8G"), 8'000'000'000ull);
  EXPECT_EQ(sf::parseByteSize("512M"), 512'000'000ull);
  EXPECT_EQ(sf::parseByteSize("1.5GB"), 1'500'000'000ull);
  EXPECT_EQ(sf::parseByteSize("2Gi"), 2ull << 30);
  EXPECT_EQ(sf::parseByteSize("300000"), 300000ull);
  EXPECT_FALSE(sf::parseByteSize("lots"));
  EXPECT_FALSE(sf::parseByteSize("-5"));
  EXPECT_FALSE(sf::parseByteSize("5X"));
  EXPECT_FALSE(sf::parseByteSize("1e999"));
  EXPECT_FALSE(sf::parseByteSize(""));
}

TEST(InputFile, MemoryEstimateOverTheLimitNamesBoth) {
  LimitsGuard guard;
  sf::InputLimits l = sf::inputLimits();
  l.memoryLimitBytes = 1'000'000'000;
  sf::setInputLimits(l);
  EXPECT_TRUE(sf::checkMemoryEstimate(999'000'000, "rendering").ok());
  auto st = sf::checkMemoryEstimate(41'000'000'000, "rendering 16384x16384");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message,
            "rendering 16384x16384 would need about 41 GB, over the memory limit of 1.0 GB (raise it with --memory-limit)");
}

TEST(InputFile, MeasuresJsonNestingIgnoringStrings) {
  EXPECT_EQ(sf::jsonNestingExceeds(R"({"a": [1, {"b": 2}]})", 3), 0);
  EXPECT_EQ(sf::jsonNestingExceeds(R"({"a": [1, {"b": 2}]})", 2), 1);
  EXPECT_EQ(sf::jsonNestingExceeds(R"({"a": "[[[[[[[[\"[[[["})", 2), 0) << "brackets inside strings do not count";
  std::string deep = "{\n\"x\":\n" + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_EQ(sf::jsonNestingExceeds(deep, 64), 3) << "the line where the limit is passed";
}

TEST(ReadImage, RefusesADecompressionBombFromItsHeader) {
  const fs::path d = freshDir("bomb");
  // A PNG signature and an IHDR declaring 100000 x 100000 pixels; no image data is needed.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 0x01, 0x86, 0xA0, 0, 0x01, 0x86, 0xA0, 8, 2, 0, 0, 0, 0, 0, 0, 0};
  std::ofstream(d / "bomb.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  auto size = sf::io::declaredImageSize(d / "bomb.png");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 100000);
  auto m = sf::io::readImage(d / "bomb.png", -1, "image");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("100000x100000"), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("--max-image-pixels"), std::string::npos);
}

TEST(ReadImage, ReadsTheDeclaredSizeOfCommonFormats) {
  const fs::path d = freshDir("formats");
  cv::Mat img(37, 53, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const char* ext : {".png", ".jpg", ".bmp", ".tif", ".webp", ".ppm"}) {
    const fs::path p = d / (std::string("a") + ext);
    ASSERT_TRUE(sf::io::writeImage(p, img).ok()) << ext;
    auto size = sf::io::declaredImageSize(p);
    ASSERT_TRUE(size) << ext;
    EXPECT_EQ(size->width, 53) << ext;
    EXPECT_EQ(size->height, 37) << ext;
    auto m = sf::io::readImage(p, 1, "image");
    ASSERT_TRUE(m.ok()) << ext;
    EXPECT_EQ(m->size(), img.size());
  }
}
