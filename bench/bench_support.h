// A small benchmark harness: cases register with SF_BENCH, measure what they like (usually a
// median of several runs) and report named figures; sf_bench prints a table and writes
// {"name": {"value": V, "unit": "ms"}, ...} to the --json file.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sf::bench {

struct Figure {
  std::string name;    // e.g. "city.load"
  double value = 0;
  std::string unit;    // "ms", "MB", ...
  std::string note;    // target or reference, printed in the table
};

class Reporter {
 public:
  void report(const std::string& name, double value, const std::string& unit,
              const std::string& note = "");
  // Marks a case as skipped (e.g. ../shared absent), with the reason.
  void skip(const std::string& caseName, const std::string& why);
  const std::vector<Figure>& figures() const { return figures_; }
  const std::vector<std::pair<std::string, std::string>>& skipped() const { return skipped_; }

 private:
  std::vector<Figure> figures_;
  std::vector<std::pair<std::string, std::string>> skipped_;
};

struct Case {
  std::string name;
  std::function<void(Reporter&)> run;
};
std::vector<Case>& registry();
struct Registrar {
  Registrar(const char* name, std::function<void(Reporter&)> fn) {
    registry().push_back({name, std::move(fn)});
  }
};

// ../shared/assets/<rel>, or empty when absent.
std::filesystem::path sharedAsset(const std::string& rel);

// Median wall time in ms of `runs` calls of fn (after `warmup` unmeasured calls).
double medianMs(const std::function<void()>& fn, int runs = 5, int warmup = 1);

// Peak resident memory of this process so far (VmHWM), in MB.
double peakMemoryMB();
// Resets the peak-memory counter (Linux clear_refs); returns false where unsupported.
bool resetPeakMemory();

}  // namespace sf::bench

#define SF_BENCH_CONCAT2_(a, b) a##b
#define SF_BENCH_CONCAT_(a, b) SF_BENCH_CONCAT2_(a, b)
#define SF_BENCH(name)                                                               \
  static void SF_BENCH_CONCAT_(sf_bench_fn_, __LINE__)(::sf::bench::Reporter&);      \
  static ::sf::bench::Registrar SF_BENCH_CONCAT_(sf_bench_reg_, __LINE__)(           \
      name, &SF_BENCH_CONCAT_(sf_bench_fn_, __LINE__));                              \
  static void SF_BENCH_CONCAT_(sf_bench_fn_, __LINE__)(::sf::bench::Reporter & r)
