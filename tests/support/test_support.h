// Shared helpers for the test suite.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace sf::scene {
struct Scene;
}

namespace sf::test {

// The project's own house (assets/models/fzk_haus.obj), loaded once (a failed load fails the test).
const scene::Scene& house();

// ../shared/assets/<rel>, or an empty path when ../shared is absent (then GTEST_SKIP).
std::filesystem::path sharedAsset(const std::string& rel);
// tests/data/<rel>: small assets shipped with the project.
std::filesystem::path testData(const std::string& rel);
// A per-test folder under build/test-output/ for files a person can look at.
std::filesystem::path outputDir();

// outputDir()/name, emptied: a scratch folder of the test's own.
std::filesystem::path freshDir(const std::string& name);
// Writes `content` to outputDir()/folder/name (folders made) and returns its path.
std::filesystem::path writeFile(const std::string& folder, const std::string& name, const std::string& content);

// Writes actual.png (and expected.png + diff.png when given) under outputDir()/name, for
// failures a person should look at. Returns the folder.
std::filesystem::path dumpImages(const std::string& name, const cv::Mat& actual,
                                 const cv::Mat& expected = cv::Mat());

// Per-channel absolute differences of two 8-bit images of one size, in 8-bit steps.
struct ImageDiff {
  double mean = 0, p99 = 0, p999 = 0, max = 0;
};
ImageDiff imageDiff(const cv::Mat& a, const cv::Mat& b);

}  // namespace sf::test

// Skips the test, with a message naming what is missing, when a ../shared asset is absent.
#define SF_REQUIRE_SHARED_ASSET(var, rel)                                                  \
  const std::filesystem::path var = ::sf::test::sharedAsset(rel);                        \
  if (var.empty()) GTEST_SKIP() << "../shared/assets/" << (rel)                          \
                                << " is absent: this test needs the shared asset folder"
