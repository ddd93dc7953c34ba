// Small string helpers used by parsers and error messages.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

std::vector<std::string> split(std::string_view s, char sep);
std::string trim(std::string_view s);
std::string toLower(std::string_view s);

// Shell-style glob: '*' any run, '?' one character, case-sensitive.
bool globMatch(std::string_view pattern, std::string_view text);

std::size_t editDistance(std::string_view a, std::string_view b);
// The candidate nearest to `word` (for "did you mean ...?"), or nullopt if none is close.
std::optional<std::string> nearestWord(std::string_view word,
                                       const std::vector<std::string>& candidates);

// Parses a float / int strictly (the whole string); nullopt on junk. parseDouble follows
// strtod's syntax, so "nan", "inf" and overflows such as "1e999" (infinity) parse: callers that
// need real numbers check with isFinite / allFinite and say so ("must be finite numbers").
std::optional<double> parseDouble(std::string_view s);
std::optional<long> parseInt(std::string_view s);
// "a,b,c" -> numbers; nullopt when any part is not a number or the count differs from `n`
// (n = 0: any count).
std::optional<std::vector<double>> parseNumberList(std::string_view s, std::size_t n = 0);
// A number as messages and files show it: the shortest of iostream's default form ("0.5",
// "1e+18", "12"), the same text on every locale.
std::string formatNumber(double v);
// True when every number is finite (not NaN, not infinite).
bool allFinite(const std::vector<double>& v);
// True when the text is valid UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool isValidUtf8(std::string_view s);

}  // namespace sf
