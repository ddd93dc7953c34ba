// PLY pre-check: the header must end (end_header) within 64 KB, every element count times the
// fewest bytes an instance can take must fit in the body, and every face index must name an
// existing vertex. Assimp 5.2 loops forever on a header without end_header, reads past the end
// of a binary file with an unterminated header, reserves memory for whatever count the header
// declares, and clamps or trips an assertion on bad face indices.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <optional>
#include <vector>

#include "precheck_formats.h"

namespace sf::scene::precheck {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

enum class Format { Ascii, Little, Big };

struct Property {
  std::string name;
  bool list = false;
  int countSize = 0;  // bytes of the list count (binary)
  bool countSigned = false;
  int size = 0;       // bytes of the value / list item (binary)
  bool isSigned = false;
  bool isFloat = false;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  int headerLine = 0;
  std::vector<Property> props;
};

// Bytes of a PLY scalar type; 0 for an unknown name.
int typeSize(std::string_view t, bool* isSigned, bool* isFloat) {
  *isFloat = t == "float" || t == "float32" || t == "double" || t == "float64";
  *isSigned = *isFloat || t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) w.push_back(line.substr(i, j - i));
    i = j;
  }
  return w;
}

bool isFaceIndexList(const Element& e, const Property& p) {
  return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

// Reads binary scalars of either byte order.
struct BinaryBody {
  std::string_view b;
  std::size_t at = 0;
  bool big = false;
  bool have(std::size_t n) const { return b.size() - at >= n; }
  // An integer (or a float, truncated: a float list count is nonsense but legal) of `size` bytes.
  std::int64_t integer(int size, bool isSigned, bool isFloat) {
    unsigned char v[8] = {};
    std::memcpy(v, b.data() + at, static_cast<std::size_t>(size));
    at += static_cast<std::size_t>(size);
    if (big) std::reverse(v, v + size);
    if (isFloat) {
      if (size == 4) { float f; std::memcpy(&f, v, 4); return f >= -9e18f && f <= 9e18f ? static_cast<std::int64_t>(f) : -1; }
      double d; std::memcpy(&d, v, 8); return d >= -9e18 && d <= 9e18 ? static_cast<std::int64_t>(d) : -1;
    }
    std::uint64_t u = 0;
    std::memcpy(&u, v, 8);  // little-endian host (as the caches assume)
    if (isSigned && size < 8 && (u >> (size * 8 - 1)) & 1) u |= ~std::uint64_t{0} << (size * 8);
    return static_cast<std::int64_t>(u);
  }
};

// Whitespace-separated tokens of the ASCII body, counting lines.
struct AsciiBody {
  std::string_view b;
  std::size_t at = 0;
  int line = 1;
  std::optional<std::string_view> next() {
    while (at < b.size() && (b[at] == ' ' || b[at] == '\t' || b[at] == '\r' || b[at] == '\n')) line += b[at++] == '\n';
    if (at >= b.size()) return std::nullopt;
    std::size_t s = at;
    while (at < b.size() && b[at] != ' ' && b[at] != '\t' && b[at] != '\r' && b[at] != '\n') ++at;
    return b.substr(s, at - s);
  }
  static std::optional<std::int64_t> integer(std::string_view t) {
    std::int64_t v = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || p != t.data() + t.size()) return std::nullopt;
    return v;
  }
};

}  // namespace

Status ply(const fs::path& path, std::string_view bytes) {
  // --- header
  std::size_t end = std::string_view::npos;
  const std::string_view head = bytes.substr(0, kMaxHeaderBytes);
  for (std::size_t pos = head.find("end_header"); pos != std::string_view::npos; pos = head.find("end_header", pos + 1)) {
    if (pos == 0 || bytes[pos - 1] != '\n') continue;
    std::size_t e = pos + 10;
    while (e < bytes.size() && (bytes[e] == ' ' || bytes[e] == '\r')) ++e;
    if (e < bytes.size() && bytes[e] == '\n') { end = e + 1; break; }
  }
  if (end == std::string_view::npos)
    return at(path, "no \"end_header\" line in the first 64 KB: the PLY header is damaged or cut short");
  std::optional<Format> format;
  std::vector<Element> elements;
  int lineNo = 0;
  std::size_t lineStart = 0;
  while (lineStart < end) {
    std::size_t nl = bytes.find('\n', lineStart);
    std::string_view line = bytes.substr(lineStart, nl - lineStart);
    lineStart = nl + 1;
    ++lineNo;
    auto w = words(line);
    if (lineNo == 1 || w.empty() || w[0] == "comment" || w[0] == "obj_info" || w[0] == "end_header") continue;
    if (w[0] == "format") {
      if (w.size() < 2) return at(path, lineNo, "\"format\" without a format");
      if (w[1] == "ascii") format = Format::Ascii;
      else if (w[1] == "binary_little_endian") format = Format::Little;
      else if (w[1] == "binary_big_endian") format = Format::Big;
      else return at(path, lineNo, "unknown PLY format \"" + std::string(w[1]) + "\"");
    } else if (w[0] == "element") {
      if (w.size() != 3) return at(path, lineNo, "an element line needs a name and a count");
      Element e;
      e.name = w[1];
      e.headerLine = lineNo;
      auto [p, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
      if (ec != std::errc{} || p != w[2].data() + w[2].size() || e.count > 0xFFFFFFFFull)
        return at(path, lineNo, "element \"" + e.name + "\" has count \"" + std::string(w[2]) +
                                    "\", not a count below 2^32");
      elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (elements.empty()) return at(path, lineNo, "a property before any element");
      Property p;
      bool ok = false;
      if (w.size() == 5 && w[1] == "list") {
        bool countFloat = false;
        p.list = true;
        p.countSize = typeSize(w[2], &p.countSigned, &countFloat);
        p.size = typeSize(w[3], &p.isSigned, &p.isFloat);
        p.name = w[4];
        ok = p.countSize > 0 && p.size > 0 && !countFloat;
      } else if (w.size() == 3) {
        p.size = typeSize(w[1], &p.isSigned, &p.isFloat);
        p.name = w[2];
        ok = p.size > 0;
      }
      if (!ok) return at(path, lineNo, "cannot read the property line \"" + std::string(line) + "\"");
      elements.back().props.push_back(std::move(p));
    } else {
      return at(path, lineNo, "unknown PLY header line \"" + std::string(w[0]) + "\"");
    }
  }
  if (!format) return at(path, "the PLY header has no \"format\" line");

  // --- what the header promises against the body's size (before anything is read or reserved)
  const std::string_view body = bytes.substr(end);
  std::uint64_t nv = 0;
  long double need = 0;
  for (const auto& e : elements) {
    if (e.name == "vertex") nv = e.count;
    std::uint64_t minBytes = 0;
    for (const auto& p : e.props)
      minBytes += *format == Format::Ascii ? 2 : static_cast<std::uint64_t>(p.list ? p.countSize : p.size);
    need += static_cast<long double>(e.count) * static_cast<long double>(minBytes);
    if (need > static_cast<long double>(body.size()) + 1)
      return at(path, e.headerLine, "the header declares " + std::to_string(e.count) + " " + e.name +
                                        " elements, needing at least " + std::to_string(static_cast<std::uint64_t>(need)) +
                                        " bytes, but the file holds only " + std::to_string(body.size()) +
                                        " bytes after the header");
  }

  // --- the body: list counts and face indices
  auto badIndex = [&](std::uint64_t face, std::int64_t v, int line) {
    std::string what = "face " + std::to_string(face) + " names vertex " + std::to_string(v) + ", but there are " +
                       plural(nv, "vertex", "vertices");
    return line > 0 ? at(path, line, what) : at(path, what);
  };
  if (*format == Format::Ascii) {
    AsciiBody r{body, 0, lineNo + 1};
    for (const auto& e : elements) {
      for (std::uint64_t i = 0; i < e.count; ++i) {
        for (const auto& p : e.props) {
          auto t = r.next();
          if (!t) return at(path, "the file is cut short: " + e.name + " " + std::to_string(i) + " of " +
                                      std::to_string(e.count) + " is missing");
          if (!p.list) continue;
          auto n = AsciiBody::integer(*t);
          if (!n || *n < 0 || *n > (1 << 20))
            return at(path, r.line, e.name + " " + std::to_string(i) + ": list length \"" + std::string(*t) + "\" is not a count");
          if (isFaceIndexList(e, p) && *n == 0) return at(path, r.line, "face " + std::to_string(i) + " has no vertices");
          for (std::int64_t k = 0; k < *n; ++k) {
            auto v = r.next();
            if (!v) return at(path, "the file is cut short inside " + e.name + " " + std::to_string(i));
            if (!isFaceIndexList(e, p)) continue;
            auto idx = AsciiBody::integer(*v);
            if (!idx) return at(path, r.line, "face " + std::to_string(i) + ": \"" + std::string(*v) + "\" is not a vertex index");
            if (*idx < 0 || static_cast<std::uint64_t>(*idx) >= nv) return badIndex(i, *idx, r.line);
          }
        }
      }
    }
    return okStatus();
  }
  BinaryBody r{body, 0, *format == Format::Big};
  for (const auto& e : elements) {
    bool fixed = true;
    std::uint64_t size = 0;
    for (const auto& p : e.props) {
      fixed = fixed && !p.list;
      size += static_cast<std::uint64_t>(p.size);
    }
    if (fixed) {
      if ((body.size() - r.at) / std::max<std::uint64_t>(size, 1) < e.count && size > 0)
        return at(path, "the file is cut short inside the " + e.name + " elements");
      r.at += static_cast<std::size_t>(e.count * size);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const auto& p : e.props) {
        if (!p.list) {
          if (!r.have(static_cast<std::size_t>(p.size))) return at(path, "the file is cut short inside " + e.name + " " + std::to_string(i));
          r.at += static_cast<std::size_t>(p.size);
          continue;
        }
        if (!r.have(static_cast<std::size_t>(p.countSize))) return at(path, "the file is cut short inside " + e.name + " " + std::to_string(i));
        std::int64_t n = r.integer(p.countSize, p.countSigned, false);
        if (n < 0 || !r.have(static_cast<std::size_t>(n) * static_cast<std::size_t>(p.size)))
          return at(path, e.name + " " + std::to_string(i) + ": a list of " + std::to_string(n) +
                              " items does not fit in the file");
        if (!isFaceIndexList(e, p)) {
          r.at += static_cast<std::size_t>(n) * static_cast<std::size_t>(p.size);
          continue;
        }
        if (n == 0) return at(path, "face " + std::to_string(i) + " has no vertices");
        for (std::int64_t k = 0; k < n; ++k) {
          std::int64_t v = r.integer(p.size, p.isSigned, p.isFloat);
          if (v < 0 || static_cast<std::uint64_t>(v) >= nv) return badIndex(i, v, 0);
        }
      }
    }
  }
  return okStatus();
}

}  // namespace sf::scene::precheck
