// A study of whether emphasis draws the eye (Cole et al. 2006, §4.1): the stimuli of one scene
// (its thirteen versions for two focal points), the manifest that names them, and the analysis of
// fixation logs (E_f per condition against its control) or of a proxy viewer (E_s).
//
//   manifest.json  {"format": "stylefocus-study", "version": 1, "name": "...", "scene": "...",
//                   "size": [w, h], "uniform_level": 1,
//                   "focal_points": [{"name": "a", "focus": "3d:...", "emphasis": "emphasis-a.pfm"}],
//                   "stimuli": [{"file": "1-uniform.png", "type": 1},
//                               {"file": "4-emphasis-a.png", "type": 4, "focal_point": "a"}, ...]}
//
// File names in a manifest are relative to its folder and stay inside it.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/eval/fixations.h"
#include "sf/eval/permutation_test.h"
#include "sf/eval/stimuli.h"
#include "sf/importance/saliency.h"

namespace sf::eval {

struct FocalPoint {
  std::string name;      // a short name: letters, digits, '-' and '_'
  std::string focus;     // as --focus reads it (focus::parseFocus)
  std::string emphasis;  // its E(p) map, a .pfm file
};

struct Stimulus {
  std::string file;
  int type = 1;            // 1..8
  std::string focalPoint;  // the focal point's name; empty for the controls (types 1-3)
};

struct StudyManifest {
  std::string name;   // the study (a scene); fixation logs may name stimuli "<name>/<file>"
  std::string scene;  // what was rendered, for the record
  int width = 0, height = 0;
  float uniformLevel = 1.f;  // E at which the uniform channels are held
  std::vector<FocalPoint> focalPoints;
  std::vector<Stimulus> stimuli;
};

// A study's name from its model's file: the stem, with every character that is not a letter,
// digit, '-' or '_' made '_' ("Fallingwater (copy).dae" -> "Fallingwater__copy_").
std::string studyNameFor(const std::filesystem::path& model);

// The paper's plan for one scene: the three controls once, types 4-8 for each focal point (13
// stimuli for two), named "<type>-<slug>[-<focal point>].png", the E maps "emphasis-<name>.pfm".
// Errors: a study name or focal point name that is not a plain word, no focal point, two with
// one name.
Result<StudyManifest> planStudy(std::string name, std::vector<FocalPoint> focalPoints);

std::string studyToJson(const StudyManifest& m);
// Errors name the file, the line and the field.
Result<StudyManifest> parseStudy(const std::string& text, const std::string& where);
Result<StudyManifest> loadStudy(const std::filesystem::path& manifestPath);

// A manifest with its folder and its focal points' E maps, loaded and checked against its size.
struct LoadedStudy {
  std::filesystem::path manifestPath;  // its files are found beside it
  StudyManifest manifest;
  std::vector<cv::Mat> emphasis;  // per focal point, CV_32F
};
Result<LoadedStudy> openStudy(const std::filesystem::path& manifestPath);

// One test condition (types 4-8) against its control, over every study and focal point.
struct ConditionResult {
  StimulusType test, control;
  PermutationResult stats;  // values: E_f of each viewer's path; strata: (study, focal point)
};

struct PathMeasure {  // one row of the per-path table
  std::string study, viewer, image, focalPoint;
  int type = 0;
  double emphasis = 0;  // E_f
};

struct FixationAnalysis {
  std::vector<ConditionResult> conditions;  // the test types present, in order
  std::vector<PathMeasure> paths;           // a control's path once per focal point
  std::vector<std::string> unknownImages;   // images of the log that are no stimulus (fillers)
  std::vector<std::string> emptyPaths;      // "viewer on image": no time on the image, left out
};

// E_f of every path on a stimulus (a control's under each focal point's E), then each test type
// against its control (permutationTest with `permutations` and `seed`). A path with no time on
// its image (one fixation without a duration, or all off the picture) carries no E_f: it is left
// out and listed.
Result<FixationAnalysis> analyseFixations(const std::vector<LoadedStudy>& studies, const std::vector<FixationPath>& paths,
                                          int permutations = 10000, std::uint64_t seed = 1);

// Pictures of a study to look at (sf/eval/scan_paths.h), named "<study>/<stimulus stem>.<what>.png"
// for the caller to write.
struct StudyPicture {
  std::string name;
  cv::Mat image;
};

// The proxy viewer on each test stimulus and its control, under the test's focal point's E.
struct ProxyMeasure {
  std::string study, focalPoint;
  StimulusType test, control;
  double testEs = 0, controlEs = 0;  // E_s
};
// `images`: the stimuli in the manifest's order when they are at hand (just rendered); empty:
// each is read from its file beside the manifest. Each stimulus's predicted density is made
// once. `pictures` set: each stimulus with its density over it ("predicted") is added there.
Result<std::vector<ProxyMeasure>> analyseProxy(const LoadedStudy& study, importance::SaliencyModel model,
                                               std::span<const cv::Mat> images = {},
                                               std::vector<StudyPicture>* pictures = nullptr);

// Each stimulus that has fixations with its viewers' paths over it ("fixations").
Result<std::vector<StudyPicture>> scanPathPictures(const std::vector<LoadedStudy>& studies,
                                                   const std::vector<FixationPath>& paths);

// The tables as CSV, a header and a row per measure.
std::string pathMeasuresCsv(const std::vector<PathMeasure>& rows);  // study,viewer,image,type,focal_point,e_f
std::string conditionsCsv(const std::vector<ConditionResult>& rows);
std::string proxyMeasuresCsv(const std::vector<ProxyMeasure>& rows);  // study,focal_point,test_type,...

}  // namespace sf::eval
