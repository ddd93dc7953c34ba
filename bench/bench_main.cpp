// sf_bench [--json FILE] [--filter SUBSTRING] [--exact]: runs every registered case (or those whose
// name contains SUBSTRING, or equals it with --exact), prints a table.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_support.h"
#include "sf/base/allocator.h"

int main(int argc, char** argv) {
  sf::tuneAllocatorForFrames();  // as the CLI does
  std::string jsonPath, filter;
  bool exact = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json") && i + 1 < argc) jsonPath = argv[++i];
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) filter = argv[++i];
    else if (!std::strcmp(argv[i], "--exact")) exact = true;
    else {
      std::fprintf(stderr, "usage: sf_bench [--json FILE] [--filter SUBSTRING] [--exact]\n");
      return 2;
    }
  }
  sf::bench::Reporter r;
  for (const auto& c : sf::bench::registry()) {
    if (!filter.empty() && (exact ? c.name != filter : c.name.find(filter) == std::string::npos)) continue;
    std::fprintf(stderr, "running %s ...\n", c.name.c_str());
    c.run(r);
  }
  std::printf("\n%-34s %12s  %-5s  %s\n", "figure", "value", "unit", "target / reference");
  std::printf("%s\n", std::string(90, '-').c_str());
  nlohmann::json j = nlohmann::json::object();
  if (!jsonPath.empty()) {  // merge with figures already there (other runs, other filters)
    std::ifstream in(jsonPath);
    if (in) j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_object()) j = nlohmann::json::object();
  }
  for (const auto& f : r.figures()) {
    std::printf("%-34s %12.2f  %-5s  %s\n", f.name.c_str(), f.value, f.unit.c_str(), f.note.c_str());
    j[f.name] = {{"value", f.value}, {"unit", f.unit}};
  }
  for (const auto& [name, why] : r.skipped()) std::printf("%-34s %12s  %-5s  %s\n", name.c_str(), "skipped", "", why.c_str());
  if (!jsonPath.empty()) {
    std::ofstream out(jsonPath);
    out << j.dump(2) << "\n";
    std::printf("\nwrote %s\n", jsonPath.c_str());
  }
  return 0;
}
