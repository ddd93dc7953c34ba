// `--focus` text -> sf::focus::parseFocus. Property: a focus that parses prints
// (focusToString) to text that parses again.
#include "fuzz_common.h"
#include "sf/focus/focus.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = sf::focus::parseFocus(text);
  if (!r.ok()) return 0;
  const std::string printed = sf::focus::focusToString(*r);
  auto again = sf::focus::parseFocus(printed);
  if (!again.ok()) sf::fuzz::fail("fuzz_focus", "\"" + printed + "\" (printed from a parsed focus) does not parse: " + again.error().message);
  if (again->model != r->model) sf::fuzz::fail("fuzz_focus", "the model changed in \"" + printed + "\"");
  return 0;
}
