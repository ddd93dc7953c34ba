// Chen et al., §IV and §V.A: levels E_0 > ... > E_{N-1} on the importance scale, one per style,
// and the hat-function weights of eq. 8.
//
// Known slip fixed: as printed, eq. 8 with E_{-1} = 1 gives the first style the weight
// |I - 1| / |E_0 - 1|, which is 0 at I = 1 (and 0/0 when E_0 = 1); likewise the last style at
// I = 0. The intent — the first and last styles keep weight 1 beyond their levels — is what
// hatWeight() computes: W_0 = 1 for I >= E_0 and W_{N-1} = 1 for I <= E_{N-1}.
#pragma once

#include <string>
#include <vector>

#include "sf/base/result.h"

namespace sf::compose {

// 1 = E_0 > ... > E_{N-1} = 0, evenly spaced (§IV.B: "initially the interval is partitioned
// uniformly"). N = 1 gives {1}.
std::vector<float> evenLevels(int n);

// Checks 1 >= E_0 > E_1 > ... > E_{N-1} >= 0 and that there is one level per style. `where`
// names the source (a flag or a file) for the message.
Status checkLevels(const std::vector<float>& levels, std::size_t styleCount,
                   const std::string& where = "--levels");

// "1,0.5,0" -> levels (checked).
Result<std::vector<float>> parseLevels(const std::string& text, std::size_t styleCount,
                                       const std::string& where = "--levels");

// Eq. 8 (slip fixed): the weight of style i at importance I. Sums to 1 over i for every I.
float hatWeight(float I, const std::vector<float>& levels, std::size_t i);

// The two styles that can be non-zero at importance I (at most two, with hat weights) and the
// weight of the second: W_first = 1 - t, W_second = t. For N = 1, first = second = 0.
struct WeightPair {
  int first = 0;
  int second = 0;
  float t = 0.f;
};
WeightPair weightPair(float I, const std::vector<float>& levels);

}  // namespace sf::compose
