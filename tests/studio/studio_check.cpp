// The studio tests' helper (issue 14): reads what a scripted studio session left behind.
//   studio_check near A.json B.json [KEY...]   A and B equal as JSON, numbers within 1e-4,
//                                              top-level KEYs left out (exit 1 with the first difference)
//   studio_check current DUMP.json             the current document of a --dump-session history
//   studio_check get FILE.json /json/pointer   one value (JSON)
//   studio_check compose-args DUMP.json OUT.png STROKES.json   `stylefocus compose` arguments for
//                                              the dumped document's image mode, one a line
//   studio_check diff A.png B.png X Y W H      the mean absolute difference (0-255) of two
//                                              screenshots inside a rectangle (the viewport)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sf/studio/history.h"
#include "sf/studio/image_job.h"

namespace {
using nlohmann::json;

json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "studio_check: %s: cannot read\n", path.c_str());
    std::exit(2);
  }
  return json::parse(in);
}

bool near(const json& a, const json& b, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    if (std::abs(a.get<double>() - b.get<double>()) <= 1e-4) return true;
    std::fprintf(stderr, "studio_check: %s: %s != %s\n", where.c_str(), a.dump().c_str(), b.dump().c_str());
    return false;
  }
  if (a.type() != b.type()) {
    std::fprintf(stderr, "studio_check: %s: %s != %s\n", where.c_str(), a.dump().c_str(), b.dump().c_str());
    return false;
  }
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !near(it.value(), b.at(it.key()), where + "/" + it.key())) {
        if (!b.contains(it.key())) std::fprintf(stderr, "studio_check: %s/%s: missing on the right\n", where.c_str(), it.key().c_str());
        return false;
      }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) {
        std::fprintf(stderr, "studio_check: %s/%s: missing on the left\n", where.c_str(), it.key().c_str());
        return false;
      }
    return true;
  }
  if (a.is_array()) {
    if (a.size() != b.size()) {
      std::fprintf(stderr, "studio_check: %s: %zu != %zu elements\n", where.c_str(), a.size(), b.size());
      return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!near(a[i], b[i], where + "/" + std::to_string(i))) return false;
    return true;
  }
  if (a != b) std::fprintf(stderr, "studio_check: %s: %s != %s\n", where.c_str(), a.dump().c_str(), b.dump().c_str());
  return a == b;
}

sf::studio::History historyOf(const std::string& path) {
  auto h = sf::studio::History::fromJson(readJson(path), path);
  if (!h) {
    std::fprintf(stderr, "studio_check: %s\n", h.error().message.c_str());
    std::exit(2);
  }
  return *h;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "near" && argc >= 4) {
    json a = readJson(argv[2]), b = readJson(argv[3]);
    for (int i = 4; i < argc; ++i) {
      a.erase(argv[i]);
      b.erase(argv[i]);
    }
    return near(a, b, "") ? 0 : 1;
  }
  if (cmd == "current" && argc == 3) {
    std::cout << sf::studio::documentToJson(historyOf(argv[2]).current()).dump(2) << "\n";
    return 0;
  }
  if (cmd == "get" && argc == 4) {
    std::cout << readJson(argv[2]).at(json::json_pointer(argv[3])).dump() << "\n";
    return 0;
  }
  if (cmd == "compose-args" && argc == 5) {
    const auto h = historyOf(argv[2]);
    auto text = sf::studio::jobTextFor(h.current().image, argv[4]);
    if (!text) {
      std::fprintf(stderr, "studio_check: %s\n", text.error().message.c_str());
      return 2;
    }
    for (const auto& a : sf::studio::composeArgsFor(*text, h.current().image.input, argv[3])) std::cout << a << "\n";
    return 0;
  }
  if (cmd == "diff" && argc == 8) {
    const cv::Mat a = cv::imread(argv[2]), b = cv::imread(argv[3]);
    const cv::Rect r(std::atoi(argv[4]), std::atoi(argv[5]), std::atoi(argv[6]), std::atoi(argv[7]));
    const cv::Rect whole(0, 0, a.cols, a.rows);
    if (a.empty() || b.empty() || a.size() != b.size() || (r & whole) != r) {
      std::fprintf(stderr, "studio_check: diff: unreadable screenshots, sizes that differ, or a rectangle outside them\n");
      return 2;
    }
    cv::Mat d;
    cv::absdiff(a(r), b(r), d);
    const cv::Scalar m = cv::mean(d);
    std::cout << (m[0] + m[1] + m[2]) / 3.0 << "\n";
    return 0;
  }
  std::fprintf(stderr, "usage: studio_check near|current|get|compose-args|diff ...\n");
  return 2;
}
