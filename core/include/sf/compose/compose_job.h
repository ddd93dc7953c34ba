// One composition as its user states it (Chen et al., §III–V): the styles by name, their levels,
// the importance sources, the settings overrides — the text `stylefocus compose` takes on its
// command line and stylefocus-studio's image mode holds. Parsed and checked once; run on an
// image; the same job gives the same bytes from either (issue 14).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/compose/compose.h"
#include "sf/importance/importance_spec.h"

namespace sf::compose {

struct ComposeJobText {
  std::string styles = "original,desaturate,lines";
  std::string levels;                          // "" = evenly spaced
  std::vector<std::string> importance{"saliency"};
  std::string combine = "multiply";
  std::string refine = "none";
  std::vector<std::string> sets;               // "key=value"
  float centrePrior = 0.3f;
};

struct ComposeJob {
  ComposeOptions options;
  std::vector<importance::ImportanceSpec> importance;
  importance::ImportanceContext context;
};

// Errors name the option: "--styles: ...", "--levels: ...", "--set ...", "--importance ...".
Result<ComposeJob> parseComposeJob(const ComposeJobText& text);

struct ComposeOutput {
  cv::Mat image;       // CV_8UC3 BGR
  cv::Mat importance;  // CV_32F in [0, 1]
  ComposeReport report;
};
// The importance map of `input` and the composition over it (an image; video frames go through
// sf/video/video_compose.h with the same job).
Result<ComposeOutput> runComposeJob(const ComposeJob& job, const StyleInput& input);

}  // namespace sf::compose
