// Study manifest text -> sf::eval::parseStudy (Cole et al. 2006, §4.1). Property: a manifest
// that parses saves to JSON that parses again to the same JSON.
#include "fuzz_common.h"
#include "sf/eval/study.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = sf::eval::parseStudy(text, "fuzz.manifest.json");
  if (!r.ok()) {
    if (r.error().message.empty()) sf::fuzz::fail("fuzz_study", "an error without a message");
    return 0;
  }
  const std::string saved = sf::eval::studyToJson(*r);
  auto again = sf::eval::parseStudy(saved, "saved.manifest.json");
  if (!again.ok()) sf::fuzz::fail("fuzz_study", "the saved manifest does not parse: " + again.error().message + "\n" + saved);
  if (sf::eval::studyToJson(*again) != saved) sf::fuzz::fail("fuzz_study", "save -> load -> save changed the manifest");
  return 0;
}
