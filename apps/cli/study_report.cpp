// The tables `stylefocus study` and `stylefocus evaluate` print (study_report.h).
#include "study_report.h"

#include <cstdio>

namespace sf::cli {

void printProxyTable(const std::vector<eval::ProxyMeasure>& rows, const std::string& model) {
  std::printf("proxy viewer (%s saliency; a prediction, not gaze): E_s = sum E(x) P(x)\n", model.c_str());
  std::printf("  %-4s %-34s %-12s %8s %8s %7s\n", "type", "stimulus", "focal point", "E_s", "control", "ratio");
  for (const auto& r : rows)
    std::printf("  %-4d %-34s %-12s %8.4f %8.4f %7.3f  (against type %d)\n", r.test.number, r.test.slug, r.focalPoint.c_str(),
                r.testEs, r.controlEs, r.controlEs > 0 ? r.testEs / r.controlEs : 0.0, r.control.number);
}

void printConditionsTable(const eval::FixationAnalysis& a) {
  std::printf("E_f, the mean emphasis under the fixations (Cole et al. 2006, section 4.1), test against control;\n"
              "p: one-sided stratified permutation test (%d relabellings within each scene and focal point)\n",
              a.conditions.empty() ? 0 : a.conditions.front().stats.permutations);
  std::printf("  %-4s %-34s %7s %7s %8s %8s %8s %8s\n", "type", "condition", "n test", "n ctrl", "E_f", "control", "diff", "p");
  for (const auto& c : a.conditions)
    std::printf("  %-4d %-34s %7d %7d %8.4f %8.4f %+8.4f %8.4f  (against type %d)\n", c.test.number, c.test.slug, c.stats.nTest,
                c.stats.nControl, c.stats.meanTest, c.stats.meanControl, c.stats.difference, c.stats.pValue, c.control.number);
}

}  // namespace sf::cli
