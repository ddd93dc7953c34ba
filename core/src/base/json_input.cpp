#include "sf/base/json_input.h"

#include <cmath>

#include "sf/base/input_file.h"

namespace sf {

Result<nlohmann::json> parseJsonText(std::string_view text, const std::string& where) {
  const int depth = inputLimits().maxJsonDepth;
  if (int line = jsonNestingExceeds(text, depth); line > 0)
    return Error::at(where, line, "JSON nested deeper than " + std::to_string(depth) + " levels");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the offset of the error: turn it into a line number.
    int line = 1;
    for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) line += text[i] == '\n';
    std::string msg = e.what();
    auto p = msg.find("parse error");
    return Error::at(where, line, "invalid JSON: " + (p == std::string::npos ? msg : msg.substr(p)));
  } catch (const nlohmann::json::out_of_range& e) {
    // 406: a number too large for a double (1e999). Locate it and the key it belongs to.
    std::string msg = e.what();
    const auto q0 = msg.find('\''), q1 = msg.rfind('\'');
    if (e.id == 406 && q0 != std::string::npos && q1 > q0 + 1) {
      const std::string number = msg.substr(q0 + 1, q1 - q0 - 1);
      const std::size_t at = text.find(number);
      int line = 1;
      std::string key;
      if (at != std::string_view::npos) {
        for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
        // The nearest "key": before the number, if any.
        std::size_t colon = text.rfind(':', at);
        if (colon != std::string_view::npos) {
          std::size_t close = text.rfind('"', colon);
          std::size_t open = close == std::string_view::npos || close == 0 ? std::string_view::npos
                                                                           : text.rfind('"', close - 1);
          if (open != std::string_view::npos && close - open - 1 <= 200)
            key = std::string(text.substr(open + 1, close - open - 1));
        }
        return Error::at(where, line, (key.empty() ? std::string() : "\"" + key + "\": ") + "the number " +
                                          number + " is out of range (numbers must be finite)");
      }
      return Error::at(where, "the number " + number + " is out of range (numbers must be finite)");
    }
    return Error::at(where, "invalid JSON: " + msg);
  } catch (const std::exception& e) {
    return Error::at(where, std::string("invalid JSON: ") + e.what());
  }
}

bool isFiniteNumber(const nlohmann::json& j) { return j.is_number() && std::isfinite(j.get<double>()); }

std::string jsonKind(const nlohmann::json& j) {
  using nlohmann::json;
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "a list";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "true/false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "something else";
  }
}

std::vector<std::size_t> jsonArrayObjectOffsets(std::string_view text, std::initializer_list<std::string_view> keys) {
  std::vector<std::size_t> out;
  std::size_t p = 0;
  for (std::string_view key : keys) {
    p = text.find("\"" + std::string(key) + "\"", p);
    if (p == std::string_view::npos) return out;
  }
  p = text.find('[', p);
  if (p == std::string_view::npos) return out;
  int depth = 0;
  for (std::size_t i = p; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      continue;
    }
    if (ch == '[' || ch == '{') {
      if (ch == '{' && depth == 1) out.push_back(i);
      ++depth;
    } else if (ch == ']' || ch == '}') {
      if (--depth == 0) break;
    }
  }
  return out;
}

int lineAtOffset(std::string_view text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace sf
