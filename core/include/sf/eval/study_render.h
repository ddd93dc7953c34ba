// The stimuli of a study rendered (Cole et al. 2006, §4.1): for each focal point its emphasised
// render's E(p), and every stimulus of the plan with its style (sf/eval/stimuli.h).
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/eval/study.h"
#include "sf/frame/frame_setup.h"
#include "sf/frame/renderer.h"

namespace sf::eval {

struct StudyImages {
  std::vector<cv::Mat> stimuli;   // per plan.stimuli, CV_8UC3 BGR
  std::vector<cv::Mat> emphasis;  // per plan.focalPoints, CV_32F E(p)
};

struct StudyRenderOptions {
  int msaa = 4;
  bool lines = true;  // false: no stimulus draws lines (types 1, 3, 4... all without)
  std::function<void(int done, int total)> progress;
};

// `setups[f]` is the emphasised render of plan.focalPoints[f] (one camera, style and size for
// all). Each stimulus is a still (no hysteresis carried between them); the controls, which do not
// depend on the focus, are drawn with the first focal point's setup.
Result<StudyImages> renderStudy(frame::Renderer& renderer, const StudyManifest& plan,
                                std::span<const frame::RenderSetup> setups, const StudyRenderOptions& options = {});

}  // namespace sf::eval
