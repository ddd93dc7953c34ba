// Bad arguments: every action refuses them with a message naming the action and the field, and
// applies nothing. The list below is every action type (a new type must be added to it).
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "model_test_util.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;
using nlohmann::json;

namespace {

// The error `a` gives on `d`, which must fail.
std::string refusal(const Document& d, const Action& a) {
  auto r = applyAction(d, a);
  EXPECT_FALSE(r.ok()) << a.type << " " << a.args.dump() << " was accepted";
  return r.ok() ? std::string() : r.error().message;
}

void expectHas(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "\"" << message << "\" lacks \"" << part << "\"";
}

}  // namespace

TEST(StudioActionErrors, EveryTypeIsTestedAndRefusesMissingArguments) {
  const std::set<std::string> tested{
      "set_param",  "reset_param",    "set_style",         "set_focus",    "set_camera",           "set_time",
      "add_key",    "move_key",       "delete_key",        "set_easing",   "set_mode",             "open_image",
      "add_importance", "remove_importance", "set_importance_options", "add_stroke", "remove_stroke",
      "add_style",  "remove_style",   "move_style",        "set_level",    "set_levels"};
  const auto& types = actionTypes();
  EXPECT_EQ(std::set<std::string>(types.begin(), types.end()), tested);
  const Document d = imageDoc();
  for (const auto& t : types) {
    const std::string m = refusal(d, act(t));
    EXPECT_EQ(m.rfind(t + ": ", 0), 0u) << m;  // the action named first
  }
}

TEST(StudioActionErrors, UnknownTypeAndFieldSuggestTheNearest) {
  const Document d = startDoc();
  expectHas(refusal(d, act("set_parm", {{"key", "focus.d1"}, {"value", 0.2}})), "did you mean \"set_param\"");
  const std::string m = refusal(d, act("set_param", {{"key", "focus.d1"}, {"vlaue", 0.2}}));
  expectHas(m, "set_param: unknown field \"vlaue\" (did you mean \"value\"?)");
  // Null arguments are no arguments.
  EXPECT_EQ(refusal(d, Action{"add_key", nullptr}), "add_key: missing \"time\"");
  auto parsed = actionFromJson(json{{"type", "add_kye"}, {"args", json::object()}}, "script.txt:3");
  ASSERT_FALSE(parsed.ok());
  expectHas(parsed.error().message, "script.txt:3: unknown action \"add_kye\" (did you mean \"add_key\"?)");
}

TEST(StudioActionErrors, SceneActionsNameTheField) {
  Document d = startDoc();
  d = applied(d, act("add_key", {{"time", 1}}));
  expectHas(refusal(d, act("set_param", {{"key", "focus.d1"}, {"value", 7}})), "set_param: focus.d1: value 7 is out of range");
  expectHas(refusal(d, act("set_param", {{"key", "focus.d1"}, {"value", "far"}})), "set_param: focus.d1: expected a number");
  expectHas(refusal(d, act("set_param", {{"key", "focus.d9"}, {"value", 0.1}})), "set_param: unknown key \"focus.d9\" (did you mean");
  expectHas(refusal(d, act("set_param", {{"key", "lines.texture_weak"}, {"value", "chak"}})), "did you mean \"chalk\"");
  expectHas(refusal(d, act("reset_param", {{"key", "blurr.at_lo"}})), "reset_param: unknown key \"blurr.at_lo\"");
  expectHas(refusal(d, act("set_style", {{"name", "blueprnt"}})), "set_style: name: unknown style \"blueprnt\" (did you mean \"blueprint\"?)");
  expectHas(refusal(d, act("set_focus", {{"focus", {{"model", "3d"}, {"point", {1, 2}}}}})), "set_focus: \"focus.point\" must be [x, y, z]");
  expectHas(refusal(d, act("set_focus", {{"focus", {{"model", "4d"}}}})), "set_focus: unknown focus model \"4d\"");
  expectHas(refusal(d, act("set_camera", {{"camera", {{"eye", {1, 1, 1}}, {"target", {1, 1, 1}}}}})), "set_camera: camera eye and target coincide");
  expectHas(refusal(d, act("set_camera", {{"camera", {{"auto", {{"fov_deg", 500}}}}}})), "set_camera: \"camera.auto.fov_deg\" = 500 is out of range");
  expectHas(refusal(d, act("set_time", {{"time", -1}})), "set_time: time: -1 is outside");
  expectHas(refusal(d, act("set_mode", {{"mode", "imag"}})), "set_mode: mode: \"imag\" is not scene or image (did you mean \"image\"?)");
  expectHas(refusal(d, act("add_key", {{"time", "soon"}})), "add_key: time: expected a number");
  expectHas(refusal(d, act("move_key", {{"index", 3}, {"time", 2}})), "move_key: index: 3 is outside 0 … 0");
  expectHas(refusal(d, act("delete_key", {{"index", -1}})), "delete_key: index:");
  expectHas(refusal(d, act("set_easing", {{"index", 0}, {"easing", "smoth"}})), "set_easing: easing: unknown easing \"smoth\" (did you mean \"smooth\"?)");
  expectHas(refusal(startDoc(), act("delete_key", {{"index", 0}})), "delete_key: index: there is nothing to index");
}

TEST(StudioActionErrors, ImageActionsNameTheField) {
  const Document d = imageDoc();
  expectHas(refusal(d, act("open_image", {{"path", "tree.jpg"}})), "open_image: path: must be an absolute path");
  expectHas(refusal(d, act("set_param", {{"key", "lines.sigma_px"}, {"value", 99}})), "set_param: lines.sigma_px: value 99 is out of range");
  expectHas(refusal(d, act("add_importance", {{"source", "radial:1,2"}})), "add_importance: source:");
  expectHas(refusal(d, act("add_importance", {{"source", "salience"}})), "add_importance: source:");
  expectHas(refusal(d, act("remove_importance", {{"index", 1}})), "remove_importance: index: 1 is outside 0 … 0");
  expectHas(refusal(d, act("set_importance_options", {{"combine", "avg"}})), "set_importance_options: combine:");
  expectHas(refusal(d, act("set_importance_options", {{"centre_prior", 2}})), "set_importance_options: centre_prior: 2 is outside 0 … 1");
  expectHas(refusal(d, act("add_stroke", {{"points", {{1, 2}}}, {"radius_px", 5}, {"style", 3}})), "add_stroke: style: 3 is outside 0 … 2");
  expectHas(refusal(d, act("add_stroke", {{"points", {{1}}}, {"radius_px", 5}, {"style", 0}})), "add_stroke: points: each point must be [x, y]");
  expectHas(refusal(d, act("add_stroke", {{"points", {{1, 2}}}, {"radius_px", 0}, {"style", 0}})), "add_stroke: radius_px:");
  expectHas(refusal(d, act("remove_stroke", {{"index", 0}})), "remove_stroke: index: there is nothing to index");
  expectHas(refusal(d, act("add_style", {{"name", "sketch"}})), "add_style: name:");
  expectHas(refusal(d, act("add_style", {{"name", "smooth"}, {"at", 4}})), "add_style: at: 4 is outside 0 … 3");
  expectHas(refusal(d, act("move_style", {{"from", 0}, {"to", 3}})), "move_style: to: 3 is outside 0 … 2");
  expectHas(refusal(d, act("set_level", {{"index", 0}, {"value", 0}})), "set_level: value");
  expectHas(refusal(d, act("set_levels", {{"levels", {0.2, 0.5, 0}}})), "set_levels: levels");
  expectHas(refusal(d, act("set_levels", {{"levels", {1, 0}}})), "set_levels: levels");
  Document one = d;
  for (int i = 0; i < 2; ++i) one = applied(one, act("remove_style", {{"index", 0}}));
  expectHas(refusal(one, act("remove_style", {{"index", 0}})), "remove_style: index: the last style cannot be removed");
}
