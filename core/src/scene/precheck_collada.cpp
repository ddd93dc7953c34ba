// COLLADA pre-check, a cheap scan of the XML text (no parse): <node> nesting deeper than
// kMaxNodeDepth (Assimp's COLLADA reader and its post-processing recurse per level and overflow
// the stack), element nesting deeper than 4 x that, count="N" attributes larger than the file
// could hold (Assimp reserves N values up front), and <p>/<v>/<vcount>/<h> index lists holding a
// negative or absurd value (-2147483649 makes Assimp allocate gigabytes).
#include <charconv>
#include <cstring>

#include "precheck_formats.h"
#include "sf/scene/model_precheck.h"

namespace sf::scene::precheck {
namespace fs = std::filesystem;

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

Status collada(const fs::path& path, std::string_view b) {
  const std::size_t n = b.size();
  int depth = 0, nodeDepth = 0;
  std::size_t i = 0;
  auto skipPast = [&](std::string_view end) {
    std::size_t e = b.find(end, i);
    i = e == std::string_view::npos ? n : e + end.size();
  };
  while ((i = b.find('<', i)) != std::string_view::npos) {
    const std::size_t tag = i;
    std::string_view rest = b.substr(i);
    if (rest.starts_with("<!--")) { skipPast("-->"); continue; }
    if (rest.starts_with("<![CDATA[")) { skipPast("]]>"); continue; }
    if (rest.starts_with("<?")) { skipPast("?>"); continue; }
    if (rest.starts_with("<!")) { skipPast(">"); continue; }
    const bool closing = rest.starts_with("</");
    std::size_t s = i + (closing ? 2 : 1), e = s;
    while (e < n && !isSpace(b[e]) && b[e] != '>' && b[e] != '/') ++e;
    std::string_view name = b.substr(s, e - s);
    if (auto colon = name.find(':'); colon != std::string_view::npos) name = name.substr(colon + 1);
    // The end of the tag, skipping quoted attribute values.
    std::size_t t = e;
    char quote = 0;
    while (t < n && (quote || b[t] != '>')) {
      if (quote) { if (b[t] == quote) quote = 0; }
      else if (b[t] == '"' || b[t] == '\'') quote = b[t];
      ++t;
    }
    if (t >= n) return at(path, lineAt(b, tag), "the file is cut short inside the <" + std::string(name) + "> tag");
    i = t + 1;
    if (closing) {
      if (depth > 0) --depth;
      if (name == "node" && nodeDepth > 0) --nodeDepth;
      continue;
    }
    // count="N" on arrays, accessors and primitives: N values need at least N bytes.
    std::string_view attrs = b.substr(e, t - e);
    for (std::size_t c = attrs.find("count="); c != std::string_view::npos; c = attrs.find("count=", c + 6)) {
      if (c > 0 && !isSpace(attrs[c - 1])) continue;
      std::size_t v = c + 6;
      if (v < attrs.size() && (attrs[v] == '"' || attrs[v] == '\'')) ++v;
      std::uint64_t value = 0;
      auto [p, ec] = std::from_chars(attrs.data() + v, attrs.data() + attrs.size(), value);
      if (v < attrs.size() && attrs[v] == '-')
        return at(path, lineAt(b, tag), "<" + std::string(name) + "> has a negative count");
      if (ec == std::errc::result_out_of_range || (ec == std::errc{} && value > n))
        return at(path, lineAt(b, tag), "<" + std::string(name) + "> declares count=\"" +
                                             std::string(attrs.substr(v, static_cast<std::size_t>(p - (attrs.data() + v)))) +
                                             "\", more values than the file's " + std::to_string(n) + " bytes can hold");
    }
    if (t > 0 && b[t - 1] == '/') continue;  // <empty/>
    if (++depth > 4 * kMaxNodeDepth)
      return at(path, lineAt(b, tag), "XML elements nest deeper than " + std::to_string(4 * kMaxNodeDepth));
    if (name == "node" && ++nodeDepth > kMaxNodeDepth)
      return at(path, lineAt(b, tag), "<node> elements nest " + std::to_string(nodeDepth) + " deep, over the limit of " +
                                           std::to_string(kMaxNodeDepth));
    if (name == "p" || name == "v" || name == "vcount" || name == "h") {
      // Index lists: whitespace-separated non-negative integers smaller than the file.
      std::size_t k = i;
      while (k < n && b[k] != '<') {
        while (k < n && isSpace(b[k])) ++k;
        if (k >= n || b[k] == '<') break;
        std::size_t w = k;
        while (w < n && !isSpace(b[w]) && b[w] != '<') ++w;
        std::uint64_t value = 0;
        auto [p, ec] = std::from_chars(b.data() + k, b.data() + w, value);
        if (ec != std::errc{} || p != b.data() + w || value > n)
          return at(path, lineAt(b, k), "<" + std::string(name) + "> holds the index \"" + std::string(b.substr(k, std::min<std::size_t>(w - k, 40))) +
                                            "\", not an index into this file's data");
        k = w;
      }
      i = k;
    }
  }
  return okStatus();
}

}  // namespace sf::scene::precheck
