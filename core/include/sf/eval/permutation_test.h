// A stratified permutation test for "test > control" (beyond the paper: Cole et al. 2006, §4.1,
// ran a two-way ANOVA over conditions and scenes). Each viewer sees one version of a scene, so
// test and control values come from different viewers: the samples are unpaired. Within each
// stratum (a scene and focal point) the test/control labels are exchangeable under the null
// hypothesis; shuffling them there keeps a scene's own pull on the eye out of the statistic. No
// distribution is assumed, so it holds for the few viewers a study has.
#pragma once

#include <cstdint>
#include <vector>

namespace sf::eval {

struct LabelledValue {
  double value = 0;
  int stratum = 0;
  bool test = false;
};

struct PermutationResult {
  int nTest = 0, nControl = 0;
  double meanTest = 0, meanControl = 0;
  double difference = 0;  // the statistic: mean over strata of (mean test − mean control), each
                          // stratum weighted by its number of values; strata with only one
                          // kind of label carry no information and are left out
  int permutations = 0;
  double pValue = 1;      // one-sided, (1 + #{permuted ≥ observed}) / (1 + permutations)
};

// `permutations` random relabellings (a fixed-seed generator: the same input gives the same p).
PermutationResult permutationTest(const std::vector<LabelledValue>& values, int permutations = 10000,
                                  std::uint64_t seed = 1);

}  // namespace sf::eval
