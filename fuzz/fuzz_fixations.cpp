// Fixation log text -> sf::eval::parseFixationCsv, then E_f of every path over a small map
// (Cole et al. 2006, §4.1). Properties: every path is in time order with distinct times, and
// E_f, where a path has time on the map, lies in the map's range [0, 1].
#include <opencv2/core.hpp>

#include "fuzz_common.h"
#include "sf/eval/fixations.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = sf::eval::parseFixationCsv(text, "fuzz.log.csv");
  if (!r.ok()) {
    if (r.error().message.empty()) sf::fuzz::fail("fuzz_fixations", "an error without a message");
    return 0;
  }
  cv::Mat e(8, 16, CV_32F);
  for (int y = 0; y < e.rows; ++y)
    for (int x = 0; x < e.cols; ++x) e.at<float>(y, x) = static_cast<float>((x * 7 + y * 3) % 11) / 10.f;
  for (const auto& p : *r) {
    for (std::size_t i = 1; i < p.fixations.size(); ++i)
      if (!(p.fixations[i - 1].t < p.fixations[i].t)) sf::fuzz::fail("fuzz_fixations", "a path out of time order");
    auto ef = sf::eval::emphasisUnderFixations(p, e);
    if (ef.ok() && !(*ef >= -1e-9 && *ef <= 1 + 1e-9)) sf::fuzz::fail("fuzz_fixations", "E_f outside [0, 1]: " + std::to_string(*ef));
    if (!ef.ok() && ef.error().message.empty()) sf::fuzz::fail("fuzz_fixations", "an error without a message");
  }
  return 0;
}
