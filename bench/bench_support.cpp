#include "bench_support.h"

#include <algorithm>
#include <fstream>
#include <string>

namespace sf::bench {

void Reporter::report(const std::string& name, double value, const std::string& unit,
                      const std::string& note) {
  figures_.push_back({name, value, unit, note});
}
void Reporter::skip(const std::string& caseName, const std::string& why) {
  skipped_.emplace_back(caseName, why);
}

std::vector<Case>& registry() {
  static std::vector<Case> r;
  return r;
}

std::filesystem::path sharedAsset(const std::string& rel) {
  std::filesystem::path p = std::filesystem::path(SF_BENCH_SHARED_DIR) / "assets" / rel;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path();
}

double medianMs(const std::function<void()>& fn, int runs, int warmup) {
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    auto a = std::chrono::steady_clock::now();
    fn();
    auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::milli>(b - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

double peakMemoryMB() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0;
}

bool resetPeakMemory() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  return static_cast<bool>(f);
}

}  // namespace sf::bench
