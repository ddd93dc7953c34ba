// Helpers of the studio model's tests: a default document and actions written briefly.
#pragma once

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sf/studio/actions.h"
#include "sf/studio/document.h"

namespace sf::studio::test {

inline Action act(const std::string& type, nlohmann::json args = nlohmann::json::object()) {
  return Action{type, std::move(args)};
}

// The embedded default scene (a failed load fails the test).
inline Document startDoc() {
  auto d = defaultDocument();
  EXPECT_TRUE(d.ok()) << d.error().message;
  return d.ok() ? *d : Document{};
}

// The document after `a`, which must apply.
inline Document applied(const Document& d, const Action& a) {
  auto r = applyAction(d, a);
  EXPECT_TRUE(r.ok()) << a.type << ": " << r.error().message;
  return r.ok() ? *r : d;
}

// An image-mode document (the path need not exist: actions read no file).
inline Document imageDoc() { return applied(startDoc(), act("open_image", {{"path", "/photos/tree.jpg"}})); }

}  // namespace sf::studio::test
