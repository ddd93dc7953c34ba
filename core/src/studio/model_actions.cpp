// Actions (sf/studio/actions.h, issue 14; beyond the papers): their JSON form, the list of types
// and applyAction, which finds the type's handler and applies it to a copy of the document.
#include "sf/studio/actions.h"

#include <algorithm>

#include "model_action_handlers.h"
#include "sf/base/params.h"

namespace sf::studio {
using nlohmann::json;

namespace {

const std::vector<detail::ActionHandler>& allHandlers() {
  static const std::vector<detail::ActionHandler> all = [] {
    std::vector<detail::ActionHandler> v;
    for (const auto* group : {&detail::sceneActionHandlers(), &detail::keyframeActionHandlers(),
                              &detail::imageActionHandlers()})
      v.insert(v.end(), group->begin(), group->end());
    return v;
  }();
  return all;
}

Error unknownType(const std::string& type) {
  return Error{"unknown action \"" + type + "\"" + detail::didYouMean(type, actionTypes())};
}

}  // namespace

const std::vector<std::string>& actionTypes() {
  static const std::vector<std::string> types = [] {
    std::vector<std::string> v;
    for (const auto& h : allHandlers()) v.emplace_back(h.type);
    return v;
  }();
  return types;
}

json actionToJson(const Action& a) { return {{"type", a.type}, {"args", a.args}}; }

Result<Action> actionFromJson(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    return Error::at(where, "an action is {\"type\": ..., \"args\": {...}}, got " + sf::detail::shortDump(j));
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "type" && it.key() != "args")
      return Error::at(where, "unknown key \"" + it.key() + "\" in an action (type, args)");
  Action a;
  a.type = j["type"].get<std::string>();
  const auto& types = actionTypes();
  if (std::find(types.begin(), types.end(), a.type) == types.end()) return Error::at(where, unknownType(a.type).message);
  if (j.contains("args")) {
    if (!j["args"].is_object())
      return Error::at(where, a.type + ": \"args\" must be an object, got " + sf::detail::shortDump(j["args"]));
    a.args = j["args"];
  }
  return a;
}

Result<Document> applyAction(const Document& d, const Action& a) {
  const auto& all = allHandlers();
  const auto h = std::find_if(all.begin(), all.end(), [&](const detail::ActionHandler& x) { return a.type == x.type; });
  if (h == all.end()) return unknownType(a.type);
  Document out = d;
  static const json none = json::object();
  SF_TRY(h->apply(out, detail::Args(a.type, a.args.is_null() ? none : a.args)));  // null: no arguments
  return out;
}

}  // namespace sf::studio
