// Fixation logs and the paper's measure of where viewers looked (Cole et al. 2006, §4.1):
// E_f = 1/(t1 - t0) ∫ E(p(t)) dt, the mean emphasis under a viewer's fixation path p(t).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::eval {

struct Fixation {
  double t = 0;         // seconds from the stimulus's onset
  double x = 0, y = 0;  // pixels of the stimulus image, from its top-left corner
  double duration = -1; // seconds; < 0 when the log has no duration column
  int line = 0;         // the log's line, for messages
};

// One viewer's fixations on one stimulus, in time order.
struct FixationPath {
  std::string viewer;
  std::string image;
  std::vector<Fixation> fixations;
};

// A CSV log: a header naming the columns viewer, image, t, x and y (in any order; `duration` is
// optional, other columns are ignored), then one fixation per line. Blank lines and lines
// starting with '#' are skipped. Rows are grouped into paths by (viewer, image), each path in
// time order; a viewer's two rows at one time on one image are an error. Errors name the file
// and line (and column).
Result<std::vector<FixationPath>> parseFixationCsv(const std::string& text, const std::string& where);
Result<std::vector<FixationPath>> loadFixationCsv(const std::filesystem::path& path);

// E_f of one path over the emphasis map E (CV_32F, the stimulus's size, values in [0, 1]), the
// integral taken as a sum over fixations: with a duration column each fixation weighs its duration
// (the time between fixations is saccades); without, a fixation lasts until the next one's t and
// the last marks the end (t1). E at a point is bilinear between pixel centres. Time spent off the image is left out of both the integral and t1 - t0 (the viewer
// was not looking at the picture). An error when no time is left (one fixation without a
// duration, or every fixation off the image).
Result<double> emphasisUnderFixations(const FixationPath& path, const cv::Mat& emphasis);

}  // namespace sf::eval
