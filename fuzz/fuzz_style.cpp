// Style file text -> sf::style::parseStyle. Property: a style that parses saves to JSON that
// parses again to the same JSON.
#include "fuzz_common.h"
#include "sf/style/style.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = sf::style::parseStyle(text, "fuzz.style.json");
  if (!r.ok()) {
    if (r.error().message.empty()) sf::fuzz::fail("fuzz_style", "an error without a message");
    return 0;
  }
  const std::string saved = sf::style::styleToJson(*r);
  auto again = sf::style::parseStyle(saved, "saved.style.json");
  if (!again.ok()) sf::fuzz::fail("fuzz_style", "the saved style does not parse: " + again.error().message + "\n" + saved);
  if (sf::style::styleToJson(*again) != saved)
    sf::fuzz::fail("fuzz_style", "save -> load -> save changed the style");
  (void)sf::style::isUniform(*r);
  return 0;
}
