#include "test_support.h"

#include <fstream>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>

#include "sf/base/paths.h"
#include "sf/scene/load_model.h"
#include <vector>

namespace sf::test {
namespace fs = std::filesystem;

const scene::Scene& house() {
  static const scene::Scene s = [] {
    auto m = scene::loadModel(assetDir() / "models" / "fzk_haus.obj");
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
    return m.ok() ? *m : scene::Scene{};
  }();
  return s;
}

fs::path sharedAsset(const std::string& rel) {
  fs::path p = fs::path(SF_TEST_SHARED_DIR) / "assets" / rel;
  std::error_code ec;
  return fs::exists(p, ec) ? p : fs::path();
}

fs::path testData(const std::string& rel) { return fs::path(SF_TEST_DATA_DIR) / rel; }

fs::path outputDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path p = fs::path(SF_TEST_OUTPUT_DIR);
  if (info) p = p / info->test_suite_name() / info->name();
  fs::create_directories(p);
  return p;
}

fs::path freshDir(const std::string& name) {
  fs::path d = outputDir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path writeFile(const std::string& folder, const std::string& name, const std::string& content) {
  fs::path p = outputDir() / folder / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

static cv::Mat to8(const cv::Mat& m) {
  if (m.depth() == CV_8U) return m;
  cv::Mat o;
  m.convertTo(o, CV_8U, 255.0);
  return o;
}

fs::path dumpImages(const std::string& name, const cv::Mat& actual, const cv::Mat& expected) {
  fs::path dir = outputDir() / name;
  fs::create_directories(dir);
  cv::imwrite((dir / "actual.png").string(), to8(actual));
  if (!expected.empty()) {
    cv::imwrite((dir / "expected.png").string(), to8(expected));
    cv::Mat d;
    cv::absdiff(to8(actual), to8(expected), d);
    cv::imwrite((dir / "diff.png").string(), d * 4);
  }
  return dir;
}

ImageDiff imageDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  d = d.reshape(1);
  std::vector<uchar> v(d.begin<uchar>(), d.end<uchar>());
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  return {cv::mean(d)[0], static_cast<double>(v[v.size() * 99 / 100]), static_cast<double>(v[v.size() * 999 / 1000]),
          static_cast<double>(v.back())};
}

}  // namespace sf::test
