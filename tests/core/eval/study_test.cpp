// A study's plan and manifest, and the analysis of a fixation log over it (Cole et al. 2006,
// §4.1): each test type against its control, a control's paths counted under each focal point.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sf/eval/study.h"

namespace sf::eval {
namespace {

StudyManifest twoPoints() {
  auto m = planStudy("house", {{"door", "2d:0.3,0.5", ""}, {"roof", "2d:0.7,0.3", ""}});
  EXPECT_TRUE(m.ok());
  m->width = 100;
  m->height = 50;
  m->scene = "house.obj";
  return *m;
}

TEST(Study, ThePlanIsThePapersThirteenVersions) {
  const StudyManifest m = twoPoints();
  ASSERT_EQ(m.stimuli.size(), 13u);  // three controls, 5 tests x 2 focal points
  std::set<std::string> files;
  for (const auto& s : m.stimuli) files.insert(s.file);
  EXPECT_EQ(files.size(), 13u);
  EXPECT_EQ(m.stimuli[0].file, "1-uniform.png");
  EXPECT_EQ(m.stimuli[3].file, "4-emphasis-door.png");
  EXPECT_EQ(m.focalPoints[1].emphasis, "emphasis-roof.pfm");
  EXPECT_FALSE(planStudy("x", {}).ok());
  EXPECT_FALSE(planStudy("my house", {{"a", "", ""}}).ok()) << "a name the manifest reader would refuse";
  EXPECT_FALSE(planStudy("x", {{"a", "", ""}, {"a", "", ""}}).ok());
  EXPECT_FALSE(planStudy("x", {{"a/b", "", ""}}).ok());
}

TEST(Study, AModelsFileNameMakesAStudyNameTheManifestReads) {
  EXPECT_EQ(studyNameFor("models/Fallingwater (copy).dae"), "Fallingwater__copy_");
  EXPECT_EQ(studyNameFor("0ad_napata_city_247k.obj"), "0ad_napata_city_247k");
  EXPECT_EQ(studyNameFor(".obj"), "_obj");  // a dot file's stem is its whole name
  EXPECT_EQ(studyNameFor(""), "study");
  for (const char* file : {"a b.obj", "Haus-ä.ifc", "x.y.z.ply"}) {
    auto m = planStudy(studyNameFor(file), {{"a", "", ""}});
    ASSERT_TRUE(m.ok()) << file << ": " << m.error().message;
    m->width = m->height = 8;
    auto back = parseStudy(studyToJson(*m), "m.json");
    EXPECT_TRUE(back.ok()) << file << ": " << (back.ok() ? "" : back.error().message);
  }
}

TEST(Study, TheManifestReadsBackAsWritten) {
  const StudyManifest m = twoPoints();
  auto back = parseStudy(studyToJson(m), "manifest.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->name, "house");
  EXPECT_EQ(back->width, 100);
  EXPECT_EQ(back->focalPoints.size(), 2u);
  EXPECT_EQ(back->focalPoints[1].focus, "2d:0.7,0.3");
  ASSERT_EQ(back->stimuli.size(), 13u);
  for (std::size_t i = 0; i < 13; ++i) {
    EXPECT_EQ(back->stimuli[i].file, m.stimuli[i].file);
    EXPECT_EQ(back->stimuli[i].type, m.stimuli[i].type);
    EXPECT_EQ(back->stimuli[i].focalPoint, m.stimuli[i].focalPoint);
  }
}

void expectError(std::string text, const std::string& from, const std::string& to, const std::string& part) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  auto m = parseStudy(text, "m.json");
  ASSERT_FALSE(m.ok()) << "accepted with " << to;
  EXPECT_NE(m.error().message.find(part), std::string::npos) << m.error().message;
}

TEST(Study, BadManifestsAreErrorsNamingTheLineAndField) {
  const std::string t = studyToJson(twoPoints());
  // The line of the fourth stimulus (stimuli[3]).
  const std::size_t file = t.find("\"4-emphasis-door.png\"");
  const std::string l = std::to_string(std::count(t.begin(), t.begin() + static_cast<long>(file), '\n'));  // the object opens a line above its "file"
  expectError(t, "\"stylefocus-study\"", "\"stylefocus-scene\"", "m.json: not a study manifest");
  expectError(t, "\"type\": 4,\n      \"focal_point\": \"door\"", "\"type\": 9,\n      \"focal_point\": \"door\"",
              "m.json:" + l + ": stimuli[3]: stimulus type 9: the paper's types are 1 to 8");
  expectError(t, "\"focal_point\": \"door\"", "\"focal_point\": \"window\"",
              "m.json:" + l + ": stimuli[3]: type 4 needs \"focal_point\", one of the focal_points' names");
  expectError(t, "\"file\": \"1-uniform.png\",\n      \"type\": 1", "\"file\": \"1-uniform.png\",\n      \"type\": 1, \"focal_point\": \"door\"",
              "stimuli[0]: type 1 is a control");
  expectError(t, "\"4-emphasis-door.png\"", "\"1-uniform.png\"", "stimuli[3]: \"1-uniform.png\" is named twice");
  expectError(t, "\"size\": [\n    100,\n    50\n  ]", "\"size\": [100]", "\"size\": must be [width, height]");
  expectError(t, "\"uniform_level\": 1.0", "\"uniform_level\": 2", "\"uniform_level\": a number in 0..1");
}

// Two studies in memory: E = 1 on the left half for every focal point of the first, E = 1 on
// the top half of the second.
std::vector<LoadedStudy> studies() {
  LoadedStudy a{"a/manifest.json", twoPoints(), {}};
  cv::Mat left(50, 100, CV_32F, cv::Scalar(0));
  left(cv::Rect(0, 0, 50, 50)).setTo(1);
  a.emphasis = {left, left};
  LoadedStudy b{"b/manifest.json", twoPoints(), {}};
  b.manifest.name = "city";
  cv::Mat top(50, 100, CV_32F, cv::Scalar(0));
  top(cv::Rect(0, 0, 100, 25)).setTo(1);
  b.emphasis = {top, top};
  return {a, b};
}

FixationPath at(const std::string& viewer, const std::string& image, double x, double y) {
  return {viewer, image, {{0, x, y, 1}}};
}

TEST(Study, FixationsOnTheEmphasisInTheTestsAndNotInTheControlsAreFound) {
  constexpr int kViewers = 8;  // per stimulus
  std::vector<FixationPath> log;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0, 100), y(0, 50);
  int v = 0;
  for (const std::string study : {"house", "city"})
    for (const auto& s : twoPoints().stimuli)
      for (int k = 0; k < kViewers; ++k) {
        // Test viewers look inside the emphasis (left or top); control viewers anywhere.
        const bool test = s.type >= 4;
        const double px = test && study == "house" ? x(rng) / 2 : x(rng);
        const double py = test && study == "city" ? y(rng) / 2 : y(rng);
        log.push_back(at("v" + std::to_string(++v), study + "/" + s.file, px, py));
      }
  log.push_back(at("w", "filler.png", 1, 1));
  auto r = analyseFixations(studies(), log, 2000);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->conditions.size(), 5u);
  for (const auto& c : r->conditions) {
    EXPECT_EQ(c.control.number, controlFor(c.test).number);
    EXPECT_EQ(c.stats.nTest, 2 * 2 * kViewers) << "two studies, two focal points";
    EXPECT_EQ(c.stats.nControl, 2 * 2 * kViewers) << "a control's viewers under each focal point";
    EXPECT_DOUBLE_EQ(c.stats.meanTest, 1.0);
    EXPECT_LT(c.stats.meanControl, 0.8);
    EXPECT_LT(c.stats.pValue, 0.01) << "type " << c.test.number;
  }
  EXPECT_EQ(r->unknownImages, std::vector<std::string>{"filler.png"});
  EXPECT_EQ(r->paths.size(), 2u * (3 * kViewers * 2 + 10 * kViewers)) << "a control's path once per focal point";
}

TEST(Study, AFileNameAloneMatchesWhenOnlyOneStudyHasIt) {
  auto st = studies();
  st.pop_back();
  std::vector<FixationPath> log{at("v1", "4-emphasis-door.png", 10, 10), at("v2", "1-uniform.png", 90, 10)};
  auto r = analyseFixations(st, log, 100);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->conditions.size(), 1u);
  EXPECT_EQ(r->conditions[0].test.number, 4);
  EXPECT_DOUBLE_EQ(r->conditions[0].stats.meanTest, 1.0);
  EXPECT_DOUBLE_EQ(r->conditions[0].stats.meanControl, 0.0);
  // Two studies share every file name: a bare name is no stimulus.
  r = analyseFixations(studies(), log, 100);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->conditions.empty());
  EXPECT_EQ(r->unknownImages.size(), 2u);
}

TEST(Study, APathWithNoTimeOnItsImageIsLeftOutAndListed) {
  auto st = studies();
  st.pop_back();
  std::vector<FixationPath> log{at("v1", "4-emphasis-door.png", 10, 10), at("v2", "1-uniform.png", 90, 10),
                                {"v3", "4-emphasis-door.png", {{0, 10, 10, -1}}},  // one fixation, no duration
                                at("v4", "4-emphasis-door.png", 500, 10)};           // off the picture
  auto r = analyseFixations(st, log, 100);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->emptyPaths, (std::vector<std::string>{"viewer \"v3\" on \"4-emphasis-door.png\"",
                                                     "viewer \"v4\" on \"4-emphasis-door.png\""}));
  ASSERT_EQ(r->conditions.size(), 1u);
  EXPECT_EQ(r->conditions[0].stats.nTest, 1);
}

TEST(Study, TheCsvTablesHaveAHeaderAndARowEach) {
  std::vector<PathMeasure> rows{{"house", "v, 1", "a.png", "door", 4, 0.5}};
  EXPECT_EQ(pathMeasuresCsv(rows), "study,viewer,image,type,focal_point,e_f\nhouse,\"v, 1\",a.png,4,door,0.5\n");
}

}  // namespace
}  // namespace sf::eval
