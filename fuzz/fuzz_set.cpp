// `--set key=value`: each input line is split at its first '=' and applied to one Style through
// the params table (ParamTable::setFromString over sf::style::styleParams()), in order, as the
// CLI does. Property: whatever --set accepted is within the table's ranges, so the style saves
// and loads again (only the d1 >= d0 relation between two keys is checked later, at resolve time).
#include "fuzz_common.h"
#include "sf/style/style.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  const auto& table = sf::style::styleParams();
  sf::style::Style st;
  std::string_view in(reinterpret_cast<const char*>(data), size);
  while (!in.empty()) {
    auto nl = in.find('\n');
    std::string_view line = in.substr(0, nl);
    in = nl == std::string_view::npos ? std::string_view() : in.substr(nl + 1);
    auto eq = line.find('=');
    std::string key(line.substr(0, eq));
    std::string value(eq == std::string_view::npos ? std::string_view() : line.substr(eq + 1));
    auto s = table.setFromString(st, key, value);
    if (!s.ok() && s.error().message.empty()) sf::fuzz::fail("fuzz_set", "an error without a message");
  }
  if (st.d1 < st.d0) return 0;
  auto back = sf::style::parseStyle(sf::style::styleToJson(st), "set.style.json");
  if (!back.ok()) sf::fuzz::fail("fuzz_set", "--set accepted values that do not save and load: " + back.error().message);
  return 0;
}
