// The tables `stylefocus study` and `stylefocus evaluate` print.
#pragma once

#include <string>
#include <vector>

#include "sf/eval/study.h"

namespace sf::cli {

// The proxy viewer's E_s per test stimulus against its control, on stdout.
void printProxyTable(const std::vector<eval::ProxyMeasure>& rows, const std::string& model);
// E_f per test condition against its control, with the permutation test's p, on stdout.
void printConditionsTable(const eval::FixationAnalysis& a);

}  // namespace sf::cli
