// Scene files with a wrong type, a non-finite number or deep nesting in any field get one clear
// error naming the file, the line and the field; nothing throws.
#include <gtest/gtest.h>

#include "sf/base/input_file.h"
#include "sf/io/scene_file.h"

using namespace sf;

namespace {
std::string sceneText(const std::string& extra) {
  return "{\n\"format\": \"stylefocus-scene\",\n\"version\": 1,\n\"model\": \"m.obj\"" +
         (extra.empty() ? std::string() : ",\n" + extra) + "\n}\n";
}
std::string errorOf(const std::string& text) {
  auto s = io::parseSceneFile(text, "scene.json", "");
  return s.ok() ? std::string("(accepted)") : s.error().message;
}
}  // namespace

TEST(SceneFileHostile, EveryFieldOfTheWrongTypeIsNamed) {
  struct Case {
    std::string field, value, expect;
  };
  const std::vector<Case> cases = {
      {"format", "3", "\"format\""},          {"version", "\"1\"", "\"version\""},
      {"version", "18446744073709551617", "\"version\""},
      {"model", "5", "\"model\""},            {"model", "[\"a\"]", "\"model\""},
      {"up", "1", "\"up\""},                  {"camera", "5", "\"camera\""},
      {"camera", "[1,2,3]", "\"camera\""},    {"camera", "{\"auto\": 3}", "\"camera.auto\""},
      {"camera", "{\"eye\": \"x\", \"target\": [0,0,0]}", "\"camera.eye\""},
      {"camera", "{\"auto\": {\"fov_deg\": \"wide\"}}", "\"camera.auto.fov_deg\""},
      {"light", "\"left\"", "\"light\""},     {"light", "{\"azimuth_deg\": [1]}", "\"light.azimuth_deg\""},
      {"focus", "7", "\"focus\""},            {"focus", "{\"model\": \"3d\", \"point\": 1}", "\"focus.point\""},
      {"focus", "{\"model\": \"segment\", \"values\": [{\"pattern\": \"a\", \"value\": \"x\"}]}", "\"focus.values\""},
      {"style", "1", "\"style\""},            {"style", "{}", "\"style\""},
      {"set", "[1]", "\"set\""},              {"set", "{\"blur.at_lo\": \"x\"}", "blur.at_lo"},
      {"colour_rules", "{}", "\"colour_rules\""},
      {"output", "5", "\"output\""},          {"output", "[640, 480]", "\"output\""},
      {"output", "\"640x480\"", "\"output\""}, {"output", "{\"width\": \"640\"}", "\"output.width\""},
      {"output", "{\"width\": 4294967297}", "\"output.width\""},
      {"output", "{\"width\": 640.5}", "\"output.width\""},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(sceneText("\"" + c.field + "\": " + c.value));
    EXPECT_EQ(e.rfind("scene.json:", 0), 0u) << c.field << " = " << c.value << ": " << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.field << " = " << c.value << ": " << e;
    // The line of the field (line 5: after format, version and model; a repeated key is found
    // where it first appears).
    const std::string line = c.field == "format" ? "scene.json:2" : c.field == "version" ? "scene.json:3" : c.field == "model" ? "scene.json:4" : "scene.json:5";
    EXPECT_NE(e.find(line), std::string::npos) << c.field << " = " << c.value << ": " << e;
  }
}

TEST(SceneFileHostile, InfiniteNumbersAreRefused) {
  for (const std::string& f : {
           std::string("\"camera\": {\"eye\": [1e999, 0, 0], \"target\": [0, 0, 0]}"),
           std::string("\"camera\": {\"eye\": [1e300, 0, 0], \"target\": [0, 0, 0]}"),
           std::string("\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0], \"up\": [0, 0, 0]}"),
           std::string("\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0], \"fov_deg\": 1e999}"),
           std::string("\"camera\": {\"auto\": {\"azimuth_deg\": -1e999}}"),
           std::string("\"light\": {\"elevation_deg\": 1e999}"),
           std::string("\"focus\": {\"model\": \"3d\", \"point\": [0, 1e999, 0]}"),
           std::string("\"focus\": {\"model\": \"2d\", \"point\": [1e999, 0]}"),
           std::string("\"focus\": {\"model\": \"segment\", \"values\": [{\"pattern\": \"a\", \"value\": 1e999}]}"),
           std::string("\"set\": {\"blur.at_lo\": 1e999}"),
           std::string("\"colour_rules\": [{\"pattern\": \"a\", \"colour\": [1e999, 0, 0]}]"),
       }) {
    const std::string e = errorOf(sceneText(f));
    EXPECT_NE(e.find("scene.json:5"), std::string::npos) << f << ": " << e;
  }
}

TEST(SceneFileHostile, DeepNestingIsRefusedBeforeParsing) {
  std::string deep = "{\"format\": \"stylefocus-scene\", \"version\": 1, \"model\": \"m.obj\", \"set\": ";
  for (int i = 0; i < 100000; ++i) deep += "{\"a\":";
  deep += "1";
  for (int i = 0; i < 100000; ++i) deep += "}";
  deep += "}";
  const std::string e = errorOf(deep);
  EXPECT_NE(e.find("nested deeper"), std::string::npos) << e.substr(0, 200);
  const std::string arr = std::string(200000, '[') + std::string(200000, ']');
  EXPECT_NE(errorOf(arr).find("nested deeper"), std::string::npos);
}

TEST(SceneFileHostile, InvalidJsonNamesTheLine) {
  const std::string e = errorOf("{\n\"format\": \"stylefocus-scene\",\n\"version\": 1,\n\"model\": \"m.obj\",,\n}\n");
  EXPECT_EQ(e.rfind("scene.json:4", 0), 0u) << e;
  EXPECT_NE(errorOf("{\"model\": \"\xff\"}").find("invalid JSON"), std::string::npos);
}
