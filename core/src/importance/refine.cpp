// Chen et al., §IV.A: eq. 2 (cross-bilateral filtering of the importance map with the image's
// colours as the range guide) and eq. 3 (averaging importance inside mean-shift segments,
// Comaniciu & Meer 2002, via cv::pyrMeanShiftFiltering followed by connected labelling).
#include "sf/importance/refine.h"

#include <cmath>
#include <map>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "sf/base/strings.h"

namespace sf::importance {

namespace {
Status checkInputs(const cv::Mat& I, const cv::Mat& image) {
  if (image.empty() || I.empty()) return Error{"refine: empty image or map"};
  if (I.type() != CV_32F) return Error{"refine: the importance map must be 1-channel float"};
  if (image.type() != CV_8UC3) return Error{"refine: the image must be 8-bit BGR"};
  if (I.size() != image.size()) return Error{"refine: the map and the image differ in size"};
  return okStatus();
}
// The image and the map at the working width (unchanged when the image is no wider), and the
// scale taken: both refinements work there and scale their result back.
struct Working {
  cv::Mat image, map;
  double scale = 1.0;
};
Working workingCopies(const cv::Mat& I, const cv::Mat& image, int workingWidth) {
  Working w{image, I, 1.0};
  if (workingWidth <= 0 || image.cols <= workingWidth) return w;
  w.scale = static_cast<double>(workingWidth) / image.cols;
  // An explicit size: a wide strip (10000 x 1) must not round to zero rows.
  const cv::Size ws(workingWidth, std::max(1, static_cast<int>(std::lround(image.rows * w.scale))));
  cv::resize(image, w.image, ws, 0, 0, cv::INTER_AREA);
  cv::resize(I, w.map, w.image.size(), 0, 0, cv::INTER_AREA);
  return w;
}

// A segment is thin when over 60 % of its pixels touch another segment (4-neighbours): a band
// k px across has 2/k of them on its sides, so bands up to 3 px are thin; a compact segment that
// thin would be smaller than the minimum size. Each thin segment takes the label of the
// neighbouring segment, not thin itself where one exists, whose mean colour is nearest its own.
void mergeThinSegments(const cv::Mat& image, cv::Mat& labels, int count) {
  const auto n = static_cast<std::size_t>(count);
  std::vector<int> area(n, 0), edge(n, 0);
  std::vector<cv::Vec3d> colour(n, cv::Vec3d(0, 0, 0));
  std::vector<std::map<int, int>> neighbours(n);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int a = labels.at<int>(y, x);
      const auto ua = static_cast<std::size_t>(a);
      area[ua]++;
      const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
      colour[ua] += cv::Vec3d(c[0], c[1], c[2]);
      bool onEdge = false;
      const cv::Point nb[4] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& q : nb) {
        if (q.x < 0 || q.y < 0 || q.x >= labels.cols || q.y >= labels.rows) continue;
        const int b = labels.at<int>(q);
        if (b == a) continue;
        onEdge = true;
        neighbours[ua][b]++;
      }
      if (onEdge) edge[ua]++;
    }
  std::vector<char> thin(n, 0);
  bool any = false;
  for (std::size_t l = 0; l < n; ++l) {
    if (area[l] == 0) continue;
    colour[l] /= static_cast<double>(area[l]);
    thin[l] = edge[l] * 10 > area[l] * 6;
    any = any || thin[l];
  }
  if (!any) return;
  std::vector<int> target(n);
  for (std::size_t l = 0; l < n; ++l) {
    target[l] = static_cast<int>(l);
    if (!thin[l]) continue;
    double best = 0;
    bool bestThin = true;
    for (const auto& [b, shared] : neighbours[l]) {
      const auto ub = static_cast<std::size_t>(b);
      const double d = cv::norm(colour[l] - colour[ub]);
      const bool better = target[l] == static_cast<int>(l) || (bestThin && !thin[ub]) ||
                          (bestThin == static_cast<bool>(thin[ub]) && d < best);
      if (better) {
        target[l] = b;
        best = d;
        bestThin = thin[ub];
      }
    }
  }
  // A thin segment whose chosen neighbour is thin too follows that one's choice (at most a few
  // steps: a thin neighbour is taken only where no other exists).
  for (std::size_t l = 0; l < n; ++l)
    for (int step = 0; step < 4 && thin[static_cast<std::size_t>(target[l])] &&
                       target[static_cast<std::size_t>(target[l])] != target[l];
         ++step)
      target[l] = target[static_cast<std::size_t>(target[l])];
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) labels.at<int>(y, x) = target[static_cast<std::size_t>(labels.at<int>(y, x))];
}
}  // namespace

Result<RefineKind> parseRefine(const std::string& name) {
  std::string s = toLower(name);
  if (s.empty() || s == "none") return RefineKind::None;
  if (s == "cbf" || s == "bilateral" || s == "cross-bilateral") return RefineKind::CrossBilateral;
  if (s == "segments" || s == "meanshift" || s == "mean-shift") return RefineKind::Segments;
  return Error{"unknown refinement \"" + name + "\" (cbf or segments)"};
}

Result<cv::Mat> refineCrossBilateral(const cv::Mat& I, const cv::Mat& image, const RefineOptions& o) {
  SF_TRY(checkInputs(I, image));
  const auto [img, map, s] = workingCopies(I, image, o.workingWidthPx);
  const double sigmaS = std::max(0.5, o.sigmaSpatialPx * s);
  const int d = 2 * static_cast<int>(std::ceil(2.0 * sigmaS)) + 1;
  cv::Mat joint;
  img.convertTo(joint, CV_32FC3);  // same depth as the map, values still in 0..255
  cv::Mat out;
  cv::ximgproc::jointBilateralFilter(joint, map, out, d, o.sigmaRange, sigmaS, cv::BORDER_REFLECT_101);
  if (s < 1.0) cv::resize(out, out, image.size(), 0, 0, cv::INTER_LINEAR);
  cv::min(cv::max(out, 0.0), 1.0, out);
  return out;
}

Result<cv::Mat> meanShiftLabels(const cv::Mat& image, const RefineOptions& o, int* count) {
  if (image.empty() || image.type() != CV_8UC3) return Error{"segments: the image must be 8-bit BGR"};
  cv::Mat filtered;
  cv::pyrMeanShiftFiltering(image, filtered, o.meanShiftSpatialPx, o.meanShiftColour, 0);
  // Connected regions of (nearly) equal filtered colour are the segments.
  cv::Mat labels(image.size(), CV_32S, cv::Scalar(-1));
  int next = 0;
  std::vector<cv::Point> stack;
  const int tol = 2;
  auto close = [&](const cv::Vec3b& a, const cv::Vec3b& b) {
    return std::abs(a[0] - b[0]) <= tol && std::abs(a[1] - b[1]) <= tol && std::abs(a[2] - b[2]) <= tol;
  };
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (labels.at<int>(y, x) >= 0) continue;
      const int id = next++;
      labels.at<int>(y, x) = id;
      stack.assign(1, cv::Point(x, y));
      while (!stack.empty()) {
        cv::Point p = stack.back();
        stack.pop_back();
        const cv::Vec3b c = filtered.at<cv::Vec3b>(p);
        const cv::Point nb[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
        for (const auto& q : nb) {
          if (q.x < 0 || q.y < 0 || q.x >= image.cols || q.y >= image.rows) continue;
          if (labels.at<int>(q) >= 0 || !close(filtered.at<cv::Vec3b>(q), c)) continue;
          labels.at<int>(q) = id;
          stack.push_back(q);
        }
      }
    }
  }
  // Tiny segments (mean-shift leaves a few at borders and corners) join the neighbouring
  // segment they share most border with, as EDISON's minimum region size does.
  const int minSize = std::max(o.minSegmentPx, 1);
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<int> size(static_cast<std::size_t>(next), 0);
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x) size[static_cast<std::size_t>(labels.at<int>(y, x))]++;
    std::vector<std::map<int, int>> border(static_cast<std::size_t>(next));
    bool any = false;
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x) {
        const int a = labels.at<int>(y, x);
        if (size[static_cast<std::size_t>(a)] >= minSize) continue;
        any = true;
        const cv::Point nb[4] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
        for (const auto& q : nb) {
          if (q.x < 0 || q.y < 0 || q.x >= labels.cols || q.y >= labels.rows) continue;
          const int b = labels.at<int>(q);
          if (b != a) border[static_cast<std::size_t>(a)][b]++;
        }
      }
    if (!any) break;
    std::vector<int> target(static_cast<std::size_t>(next));
    for (int l = 0; l < next; ++l) {
      target[static_cast<std::size_t>(l)] = l;
      int best = 0;
      for (const auto& [b, c] : border[static_cast<std::size_t>(l)])
        if (c > best && size[static_cast<std::size_t>(b)] >= minSize) {
          best = c;
          target[static_cast<std::size_t>(l)] = b;
        }
    }
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x)
        labels.at<int>(y, x) = target[static_cast<std::size_t>(labels.at<int>(y, x))];
  }
  // Thin segments — the bands of in-between colours that mean shift leaves along a soft or
  // anti-aliased edge, at most about 3 px across — join the neighbour closest in colour: their
  // own mean importance, taken where the map crosses the edge, would draw a grey outline between
  // the two regions they separate (beyond the paper).
  mergeThinSegments(image, labels, next);
  // Renumber densely.
  std::vector<int> dense(static_cast<std::size_t>(next), -1);
  int used = 0;
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      int& l = labels.at<int>(y, x);
      if (dense[static_cast<std::size_t>(l)] < 0) dense[static_cast<std::size_t>(l)] = used++;
      l = dense[static_cast<std::size_t>(l)];
    }
  if (count) *count = used;
  return labels;
}

Result<cv::Mat> refineSegments(const cv::Mat& I, const cv::Mat& image, const RefineOptions& o) {
  SF_TRY(checkInputs(I, image));
  const auto [img, map, s] = workingCopies(I, image, o.workingWidthPx);
  RefineOptions so = o;
  so.meanShiftSpatialPx = static_cast<float>(std::max(1.0, o.meanShiftSpatialPx * s));
  int n = 0;
  SF_ASSIGN(cv::Mat labels, meanShiftLabels(img, so, &n));
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::vector<int> cnt(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto l = static_cast<std::size_t>(labels.at<int>(y, x));
      sum[l] += map.at<float>(y, x);
      cnt[l]++;
    }
  cv::Mat out(img.size(), CV_32F);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto l = static_cast<std::size_t>(labels.at<int>(y, x));
      out.at<float>(y, x) = static_cast<float>(sum[l] / cnt[l]);  // eq. 3
    }
  if (s < 1.0) cv::resize(out, out, image.size(), 0, 0, cv::INTER_LINEAR);
  return out;
}

Result<cv::Mat> refine(RefineKind kind, const cv::Mat& I, const cv::Mat& image, const RefineOptions& o) {
  switch (kind) {
    case RefineKind::None: return I.clone();
    case RefineKind::CrossBilateral: return refineCrossBilateral(I, image, o);
    case RefineKind::Segments: return refineSegments(I, image, o);
  }
  return I.clone();
}

}  // namespace sf::importance
