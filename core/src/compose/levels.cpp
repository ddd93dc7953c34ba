// Chen et al., §IV (levels) and §V.A, eq. 8 (hat weights), with the end-weight slip fixed.
#include "sf/compose/levels.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sf/base/strings.h"

namespace sf::compose {

std::vector<float> evenLevels(int n) {
  std::vector<float> e;
  if (n <= 0) return e;
  if (n == 1) return {1.f};
  for (int i = 0; i < n; ++i) e.push_back(1.f - static_cast<float>(i) / static_cast<float>(n - 1));
  return e;
}

Status checkLevels(const std::vector<float>& levels, std::size_t styleCount,
                   const std::string& where) {
  if (levels.size() != styleCount) {
    return Error::at(where, std::to_string(levels.size()) + " levels given for " +
                                std::to_string(styleCount) + " styles (one level per style)");
  }
  for (std::size_t i = 0; i < levels.size(); ++i) {
    float e = levels[i];
    if (!std::isfinite(e) || e < 0.f || e > 1.f) {
      std::ostringstream s;
      s << "level " << i << " is " << e << ": levels must be finite numbers in [0, 1]";
      return Error::at(where, s.str());
    }
    if (i > 0 && !(e < levels[i - 1])) {
      std::ostringstream s;
      s << "levels must decrease strictly (1 >= E_0 > E_1 > ... >= 0), but E_" << i << " = " << e
        << " is not below E_" << i - 1 << " = " << levels[i - 1];
      return Error::at(where, s.str());
    }
  }
  return okStatus();
}

Result<std::vector<float>> parseLevels(const std::string& text, std::size_t styleCount,
                                       const std::string& where) {
  auto nums = parseNumberList(text);
  if (!nums) return Error::at(where, "\"" + text + "\" is not a comma-separated list of numbers");
  for (std::size_t i = 0; i < nums->size(); ++i)
    if (!std::isfinite((*nums)[i]))
      return Error::at(where, "\"" + text + "\": level " + std::to_string(i) +
                                  " is not a finite number (levels lie in [0, 1])");
  std::vector<float> e(nums->begin(), nums->end());
  SF_TRY(checkLevels(e, styleCount, where));
  return e;
}

WeightPair weightPair(float I, const std::vector<float>& E) {
  WeightPair p;
  const int n = static_cast<int>(E.size());
  if (n <= 1) return p;
  if (!(I < E[0])) return p;  // at or above E_0: the first style alone (slip fixed), NaN too
  if (!(I > E[n - 1])) {      // at or below E_{N-1}: the last style alone (slip fixed)
    p.first = p.second = n - 1;
    return p;
  }
  // E_{i+1} < I < E_0: find i with E_{i+1} < I <= E_i.
  int i = 0;
  while (i + 1 < n && !(E[i + 1] < I)) ++i;
  p.first = i;
  p.second = i + 1;
  p.t = (E[i] - I) / (E[i] - E[i + 1]);  // eq. 8: W_{i+1} = |I - E_i| / |E_{i+1} - E_i|
  if (I == E[i]) p.t = 0.f;               // exactly style i at its level
  return p;
}

float hatWeight(float I, const std::vector<float>& levels, std::size_t i) {
  WeightPair p = weightPair(I, levels);
  float w = 0.f;
  if (static_cast<std::size_t>(p.first) == i) w += 1.f - p.t;
  if (static_cast<std::size_t>(p.second) == i) w += p.t;
  if (p.first == p.second && static_cast<std::size_t>(p.first) == i) w = 1.f;
  return w;
}

}  // namespace sf::compose
