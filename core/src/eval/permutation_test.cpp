// A stratified permutation test of test > control (see the header).
#include "sf/eval/permutation_test.h"

#include <algorithm>
#include <map>
#include <random>

namespace sf::eval {
namespace {

struct Stratum {
  std::vector<double> values;  // every value of the stratum
  std::vector<char> test;      // its labels, shuffled in place
  int nTest = 0;
};

double statistic(const std::vector<Stratum>& strata, double totalWeight) {
  double s = 0;
  for (const auto& st : strata) {
    double sumT = 0, sumC = 0;
    for (std::size_t i = 0; i < st.values.size(); ++i) (st.test[i] ? sumT : sumC) += st.values[i];
    const double nT = st.nTest, nC = static_cast<double>(st.values.size()) - st.nTest;
    s += static_cast<double>(st.values.size()) * (sumT / nT - sumC / nC);
  }
  return s / totalWeight;
}

}  // namespace

PermutationResult permutationTest(const std::vector<LabelledValue>& values, int permutations, std::uint64_t seed) {
  PermutationResult r;
  std::map<int, Stratum> byStratum;
  double sumT = 0, sumC = 0;
  for (const auto& v : values) {
    auto& st = byStratum[v.stratum];
    st.values.push_back(v.value);
    st.test.push_back(v.test ? 1 : 0);
    st.nTest += v.test ? 1 : 0;
    (v.test ? r.nTest : r.nControl) += 1;
    (v.test ? sumT : sumC) += v.value;
  }
  if (r.nTest) r.meanTest = sumT / r.nTest;
  if (r.nControl) r.meanControl = sumC / r.nControl;
  std::vector<Stratum> strata;
  double weight = 0;
  for (auto& [id, st] : byStratum)
    if (st.nTest > 0 && st.nTest < static_cast<int>(st.values.size())) {
      weight += static_cast<double>(st.values.size());
      strata.push_back(std::move(st));
    }
  if (strata.empty()) return r;  // nothing to compare: p = 1
  r.difference = statistic(strata, weight);
  std::mt19937_64 rng(seed);
  int atLeast = 0;
  const double tolerance = 1e-12 * (1 + std::abs(r.difference));  // ties count as "at least"
  for (int i = 0; i < permutations; ++i) {
    for (auto& st : strata) std::shuffle(st.test.begin(), st.test.end(), rng);
    if (statistic(strata, weight) >= r.difference - tolerance) ++atLeast;
  }
  r.permutations = permutations;
  r.pValue = (1.0 + atLeast) / (1.0 + permutations);
  return r;
}

}  // namespace sf::eval
