// Fixation logs and E_f, the mean emphasis under a fixation path (Cole et al. 2006, §4.1).
#include "sf/eval/fixations.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/strings.h"

namespace sf::eval {
namespace {

// One CSV record: comma-separated fields, double quotes around a field that holds commas
// ("" inside a quoted field is a quote). Records do not span lines.
Result<std::vector<std::string>> splitCsvLine(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) return Error{"a quoted field is not closed"};
  for (auto& f : fields) f = trim(f);
  return fields;
}

}  // namespace

Result<std::vector<FixationPath>> parseFixationCsv(const std::string& text, const std::string& where) {
  if (!isValidUtf8(text)) return Error{where + ": not UTF-8 text (a fixation log is a CSV file)"};
  const char* required[] = {"viewer", "image", "t", "x", "y"};
  std::map<std::string, int> column;  // name -> index
  std::size_t columns = 0;
  std::map<std::pair<std::string, std::string>, FixationPath> paths;
  std::vector<std::pair<std::string, std::string>> order;  // first appearance, for a stable output
  int lineNo = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    const std::string at = where + ":" + std::to_string(lineNo);
    auto fields = splitCsvLine(line);
    if (!fields) return Error{at + ": " + fields.error().message};
    if (column.empty()) {  // the header
      for (std::size_t i = 0; i < fields->size(); ++i) column.emplace(toLower((*fields)[i]), static_cast<int>(i));
      for (const char* name : required)
        if (!column.count(name))
          return Error{at + ": the header has no \"" + name +
                       "\" column (a fixation log starts with a header such as viewer,image,t,x,y[,duration])"};
      columns = fields->size();
      if (end == text.size()) break;
      continue;
    }
    if (fields->size() != columns)
      return Error{at + ": " + std::to_string(fields->size()) + " fields, the header has " + std::to_string(columns)};
    auto number = [&](const char* name) -> Result<double> {
      const std::string& s = (*fields)[static_cast<std::size_t>(column.at(name))];
      auto v = parseDouble(s);
      if (!v || !std::isfinite(*v))
        return Error{at + ": column \"" + std::string(name) + "\": \"" + s + "\" is not a finite number"};
      return *v;
    };
    Fixation f;
    f.line = lineNo;
    SF_ASSIGN(f.t, number("t"));
    SF_ASSIGN(f.x, number("x"));
    SF_ASSIGN(f.y, number("y"));
    if (column.count("duration")) {
      SF_ASSIGN(f.duration, number("duration"));
      if (f.duration < 0) return Error{at + ": column \"duration\": must not be negative"};
    }
    if (f.t < 0) return Error{at + ": column \"t\": must not be negative (seconds from the stimulus's onset)"};
    const std::string& viewer = (*fields)[static_cast<std::size_t>(column.at("viewer"))];
    const std::string& image = (*fields)[static_cast<std::size_t>(column.at("image"))];
    if (viewer.empty() || image.empty()) return Error{at + ": the viewer and the image must be named"};
    auto key = std::make_pair(viewer, image);
    auto [it, inserted] = paths.try_emplace(key);
    if (inserted) {
      it->second.viewer = viewer;
      it->second.image = image;
      order.push_back(key);
    }
    it->second.fixations.push_back(f);
    if (end == text.size()) break;
  }
  if (column.empty()) return Error{where + ": empty (a fixation log starts with a header such as viewer,image,t,x,y)"};
  std::vector<FixationPath> out;
  out.reserve(order.size());
  for (const auto& key : order) {
    FixationPath p = std::move(paths.at(key));
    std::stable_sort(p.fixations.begin(), p.fixations.end(), [](const Fixation& a, const Fixation& b) { return a.t < b.t; });
    for (std::size_t i = 1; i < p.fixations.size(); ++i)
      if (p.fixations[i].t == p.fixations[i - 1].t)
        return Error{where + ":" + std::to_string(std::max(p.fixations[i].line, p.fixations[i - 1].line)) + ": viewer \"" +
                     p.viewer + "\" has two fixations at t = " + formatNumber(p.fixations[i].t) + " on \"" + p.image +
                     "\" (lines " + std::to_string(std::min(p.fixations[i].line, p.fixations[i - 1].line)) + " and " +
                     std::to_string(std::max(p.fixations[i].line, p.fixations[i - 1].line)) + ")"};
    out.push_back(std::move(p));
  }
  return out;
}

Result<std::vector<FixationPath>> loadFixationCsv(const std::filesystem::path& path) {
  SF_TRY(checkInputFile(path));
  SF_ASSIGN(auto text, readFileText(path));
  return parseFixationCsv(text, path.string());
}

namespace {

// E at (x, y) in pixel coordinates (pixel centres at +0.5), bilinear, clamped at the border;
// nothing outside [0, w) x [0, h).
std::optional<double> sampleAt(const cv::Mat& e, double x, double y) {
  if (!(x >= 0 && y >= 0 && x < e.cols && y < e.rows)) return std::nullopt;
  const double fx = std::clamp(x - 0.5, 0.0, e.cols - 1.0), fy = std::clamp(y - 0.5, 0.0, e.rows - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, e.cols - 1), y1 = std::min(y0 + 1, e.rows - 1);
  const double ax = fx - x0, ay = fy - y0;
  const double top = (1 - ax) * e.at<float>(y0, x0) + ax * e.at<float>(y0, x1);
  const double bottom = (1 - ax) * e.at<float>(y1, x0) + ax * e.at<float>(y1, x1);
  return (1 - ay) * top + ay * bottom;
}

}  // namespace

Result<double> emphasisUnderFixations(const FixationPath& path, const cv::Mat& emphasis) {
  if (emphasis.empty() || emphasis.type() != CV_32FC1) return Error{"the emphasis map must be one float channel"};
  const auto& f = path.fixations;
  double integral = 0, time = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    // With durations each fixation counts for its own (the gaps are saccades); without, a
    // fixation lasts until the next.
    const double dt = f[i].duration >= 0 ? f[i].duration : (i + 1 < f.size() ? f[i + 1].t - f[i].t : 0.0);
    if (dt <= 0) continue;
    const auto e = sampleAt(emphasis, f[i].x, f[i].y);
    if (!e) continue;
    integral += *e * dt;
    time += dt;
  }
  if (time <= 0)
    return Error{"viewer \"" + path.viewer + "\" on \"" + path.image + "\": no time on the image (" +
                 std::to_string(f.size()) + (f.size() == 1 ? " fixation" : " fixations") +
                 (f.size() == 1 && f[0].duration < 0 ? ", and the log has no duration" : "") + ")"};
  return integral / time;
}

}  // namespace sf::eval
