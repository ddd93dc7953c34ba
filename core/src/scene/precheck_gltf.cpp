// glTF / GLB pre-check. The JSON is parsed here (nesting checked first) and what Assimp 5.2
// would trust is checked: the node graph (children in range, one parent each, no cycles, depth
// within kMaxNodeDepth, computed iteratively), the buffers (files inside the model's folder,
// regular, as long as they declare), buffer views and accessors within their buffers, attribute
// counts equal to the POSITION count, and every index below that count. Images are checked as
// textures are (missing tolerated, escapes refused).
#include <array>
#include <charconv>
#include <cstring>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "precheck_formats.h"
#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/scene/model_precheck.h"

namespace sf::scene::precheck {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::uint32_t le32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

std::optional<std::int64_t> integer(const json& o, const char* key) {
  auto it = o.find(key);
  if (it == o.end() || !it->is_number_integer()) return std::nullopt;
  return it->get<std::int64_t>();
}

std::string base64Decode(std::string_view in) {
  static const auto table = [] {
    std::array<int, 256> t{};
    t.fill(-1);
    const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(a[i])] = i;
    return t;
  }();
  std::string out;
  out.reserve(in.size() / 4 * 3);
  unsigned acc = 0;
  int bits = 0;
  for (char c : in) {
    int v = table[static_cast<unsigned char>(c)];
    if (v < 0) continue;  // '=' padding and whitespace
    acc = (acc << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

std::string percentDecode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    int v = 0;
    if (s[i] == '%' && i + 2 < s.size() && std::from_chars(s.data() + i + 1, s.data() + i + 3, v, 16).ptr == s.data() + i + 3) {
      out.push_back(static_cast<char>(v));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

int componentSize(std::int64_t type) {
  switch (type) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
    default: return 0;
  }
}

int componentsOf(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

struct Buffer {
  std::string owned;
  std::string_view data;
  bool known = false;  // false: a data: URI that is not base64 (left to Assimp)
};

struct View {
  std::int64_t buffer = 0, offset = 0, length = 0, stride = 0;
};

}  // namespace

Result<GlbParts> splitGlb(const fs::path& path, std::string_view b) {
  if (b.size() < 20 || b.substr(0, 4) != "glTF") return at(path, "not a GLB file (no \"glTF\" header)");
  const std::uint32_t version = le32(b, 4), length = le32(b, 8);
  if (version != 2) return at(path, "GLB version " + std::to_string(version) + "; only glTF 2.0 is read");
  if (length > b.size()) return at(path, "the GLB header declares " + std::to_string(length) + " bytes, but the file has " + std::to_string(b.size()) + " (cut short)");
  GlbParts parts;
  std::size_t at_ = 12;
  for (int chunk = 0; at_ + 8 <= length; ++chunk) {
    const std::uint32_t n = le32(b, at_), type = le32(b, at_ + 4);
    if (n > length - at_ - 8) return at(path, "GLB chunk " + std::to_string(chunk) + " declares " + std::to_string(n) + " bytes, past the end of the file");
    std::string_view data = b.substr(at_ + 8, n);
    if (chunk == 0) {
      if (type != 0x4E4F534Au) return at(path, "the first GLB chunk is not JSON");
      parts.json = data;
    } else if (type == 0x004E4942u && !parts.hasBin) {
      parts.bin = data;
      parts.hasBin = true;
    }
    at_ += 8 + n;
  }
  if (parts.json.empty()) return at(path, "the GLB file has no JSON chunk");
  return parts;
}

Status gltf(const fs::path& path, std::string_view bytes, bool binary) {
  GlbParts parts;
  if (binary) {
    SF_ASSIGN(parts, splitGlb(path, bytes));
  } else {
    parts.json = bytes;
  }
  if (int line = jsonNestingExceeds(parts.json, inputLimits().maxJsonDepth))
    return at(path, binary ? 0 : line, "the JSON nests deeper than " + std::to_string(inputLimits().maxJsonDepth) + " levels");
  json j;
  try {
    j = json::parse(parts.json.begin(), parts.json.end());
  } catch (const json::parse_error& e) {
    return at(path, "the glTF JSON is damaged or cut short (at byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object()) return at(path, "the glTF JSON is not an object");
  auto arrayOf = [&](const char* key) -> const json& {
    static const json empty = json::array();
    auto it = j.find(key);
    return it != j.end() && it->is_array() ? *it : empty;
  };

  // --- the node graph
  const json& nodes = arrayOf("nodes");
  const std::int64_t nn = static_cast<std::int64_t>(nodes.size());
  std::vector<std::int64_t> parent(nodes.size(), -1);
  for (std::int64_t i = 0; i < nn; ++i) {
    const json& node = nodes[static_cast<std::size_t>(i)];
    if (!node.is_object()) return at(path, "nodes[" + std::to_string(i) + "] is not an object");
    auto ch = node.find("children");
    if (ch == node.end()) continue;
    if (!ch->is_array()) return at(path, "nodes[" + std::to_string(i) + "].children is not an array");
    for (const auto& c : *ch) {
      if (!c.is_number_integer() || c.get<std::int64_t>() < 0 || c.get<std::int64_t>() >= nn)
        return at(path, "nodes[" + std::to_string(i) + "].children names node " + c.dump() + ", but there are " + plural(static_cast<std::uint64_t>(nn), "node", "nodes"));
      const std::int64_t k = c.get<std::int64_t>();
      if (k == i) return at(path, "node " + std::to_string(i) + " is its own child (a cycle)");
      if (parent[static_cast<std::size_t>(k)] >= 0)
        return at(path, "node " + std::to_string(k) + " is a child of both node " + std::to_string(parent[static_cast<std::size_t>(k)]) +
                            " and node " + std::to_string(i) + " (glTF nodes form a tree)");
      parent[static_cast<std::size_t>(k)] = i;
    }
  }
  std::vector<std::pair<std::int64_t, int>> stack;
  std::int64_t reached = 0;
  for (std::int64_t r = 0; r < nn; ++r) {
    if (parent[static_cast<std::size_t>(r)] >= 0) continue;
    stack.emplace_back(r, 1);
    while (!stack.empty()) {
      auto [n, d] = stack.back();
      stack.pop_back();
      ++reached;
      if (d > kMaxNodeDepth)
        return at(path, "nodes nest " + std::to_string(d) + " deep (node " + std::to_string(n) + "), over the limit of " + std::to_string(kMaxNodeDepth));
      auto ch = nodes[static_cast<std::size_t>(n)].find("children");
      if (ch != nodes[static_cast<std::size_t>(n)].end())
        for (const auto& c : *ch) stack.emplace_back(c.get<std::int64_t>(), d + 1);
    }
  }
  if (reached < nn) {
    std::int64_t k = 0;
    std::vector<char> seen(nodes.size(), 0);
    // A node not reached from a root lies on (or under) a cycle; name one on the cycle.
    for (std::int64_t r = 0; r < nn; ++r) {
      if (parent[static_cast<std::size_t>(r)] < 0) continue;
      k = r;
      while (!seen[static_cast<std::size_t>(k)] && parent[static_cast<std::size_t>(k)] >= 0) {
        seen[static_cast<std::size_t>(k)] = 1;
        k = parent[static_cast<std::size_t>(k)];
      }
      if (parent[static_cast<std::size_t>(k)] >= 0) break;
    }
    return at(path, "node " + std::to_string(k) + " is its own ancestor (the nodes' children form a cycle)");
  }
  for (const auto& sc : arrayOf("scenes")) {
    auto sn = sc.find("nodes");
    if (sn == sc.end() || !sn->is_array()) continue;
    for (const auto& n : *sn)
      if (!n.is_number_integer() || n.get<std::int64_t>() < 0 || n.get<std::int64_t>() >= nn)
        return at(path, "a scene names node " + n.dump() + ", but there are " + plural(static_cast<std::uint64_t>(nn), "node", "nodes"));
  }

  // --- buffers, the files they name, and their declared lengths
  std::vector<Buffer> buffers(arrayOf("buffers").size());
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const json& b = arrayOf("buffers")[i];
    const std::string where = "buffers[" + std::to_string(i) + "]";
    auto len = b.is_object() ? integer(b, "byteLength") : std::nullopt;
    if (!len || *len < 0) return at(path, where + " has no valid byteLength");
    auto uri = b.find("uri");
    Buffer& buf = buffers[i];
    if (uri == b.end()) {
      if (!binary || i != 0 || !parts.hasBin) return at(path, where + " has no uri and there is no GLB binary chunk");
      buf.data = parts.bin;
      buf.known = true;
    } else {
      if (!uri->is_string()) return at(path, where + ".uri is not a string");
      const std::string u = uri->get<std::string>();
      if (u.starts_with("data:")) {
        if (auto c = u.find(";base64,"); c != std::string::npos) {
          buf.owned = base64Decode(std::string_view(u).substr(c + 8));
          buf.data = buf.owned;
          buf.known = true;
        }
      } else {
        std::string name = u;
        std::error_code ec;
        if (!fs::exists(path.parent_path() / name, ec)) name = percentDecode(u);
        auto file = resolveReferencedFile(path, name, "buffer");
        if (!file.ok()) return file.error();
        auto text = readFileText(*file);
        if (!text.ok()) return text.error();
        buf.owned = std::move(text.value());
        buf.data = buf.owned;
        buf.known = true;
      }
    }
    if (buf.known && buf.data.size() < static_cast<std::uint64_t>(*len))
      return at(path, where + " declares " + std::to_string(*len) + " bytes, but holds only " + std::to_string(buf.data.size()));
  }
  // Images: the files are textures, tolerated when missing, refused when they escape.
  for (const auto& im : arrayOf("images")) {
    auto uri = im.is_object() ? im.find("uri") : im.end();
    if (uri == im.end() || !uri->is_string() || uri->get<std::string>().starts_with("data:")) continue;
    auto f = presentReferencedFile(path, uri->get<std::string>(), "image");
    if (!f.ok()) return f.error();
  }

  // --- buffer views and accessors within their buffers
  std::vector<View> views;
  for (const auto& v : arrayOf("bufferViews")) {
    const std::string where = "bufferViews[" + std::to_string(views.size()) + "]";
    View w;
    if (!v.is_object()) return at(path, where + " is not an object");
    const std::int64_t buffer = integer(v, "buffer").value_or(-1);
    const std::int64_t length = integer(v, "byteLength").value_or(-1);
    w.offset = integer(v, "byteOffset").value_or(0);
    w.stride = integer(v, "byteStride").value_or(0);
    if (buffer < 0 || buffer >= static_cast<std::int64_t>(buffers.size()))
      return at(path, where + " names no existing buffer");
    if (length < 0 || w.offset < 0 || w.stride < 0 || w.stride > 252) return at(path, where + " has a bad byteLength, byteOffset or byteStride");
    w.buffer = buffer;
    w.length = length;
    const Buffer& b = buffers[static_cast<std::size_t>(w.buffer)];
    if (b.known && static_cast<std::uint64_t>(w.offset) + static_cast<std::uint64_t>(w.length) > b.data.size())
      return at(path, where + " reaches byte " + std::to_string(w.offset + w.length) + " of buffer " + std::to_string(w.buffer) +
                          ", which holds " + std::to_string(b.data.size()));
    views.push_back(w);
  }
  const json& accessors = arrayOf("accessors");
  auto accessorCount = [&](std::int64_t a) -> std::int64_t { return integer(accessors[static_cast<std::size_t>(a)], "count").value_or(-1); };
  for (std::size_t a = 0; a < accessors.size(); ++a) {
    const json& acc = accessors[a];
    const std::string where = "accessors[" + std::to_string(a) + "]";
    if (!acc.is_object()) return at(path, where + " is not an object");
    auto count = integer(acc, "count");
    auto ctype = integer(acc, "componentType");
    auto type = acc.find("type");
    const int cs = ctype ? componentSize(*ctype) : 0;
    const int nc = type != acc.end() && type->is_string() ? componentsOf(type->get<std::string>()) : 0;
    if (!count || *count < 0 || *count > 0xFFFFFFFFll) return at(path, where + " has no valid count");
    if (cs == 0 || nc == 0) return at(path, where + " has an unknown componentType or type");
    auto view = integer(acc, "bufferView");
    if (!view) continue;  // all zeros (or sparse)
    if (*view < 0 || *view >= static_cast<std::int64_t>(views.size())) return at(path, where + " names no existing bufferView");
    const View& w = views[static_cast<std::size_t>(*view)];
    const std::int64_t off = integer(acc, "byteOffset").value_or(0);
    const std::int64_t elem = cs * nc;
    const std::int64_t stride = w.stride ? w.stride : elem;
    if (off < 0 || (*count > 0 && off + stride * (*count - 1) + elem > w.length))
      return at(path, where + ": " + std::to_string(*count) + " values do not fit in bufferViews[" + std::to_string(*view) + "] (" +
                          std::to_string(w.length) + " bytes)");
  }

  // --- primitives: attribute counts and index values
  const json& meshes = arrayOf("meshes");
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    auto prims = meshes[m].is_object() ? meshes[m].find("primitives") : meshes[m].end();
    if (prims == meshes[m].end() || !prims->is_array()) continue;
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const json& prim = (*prims)[p];
      const std::string where = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
      auto attrs = prim.is_object() ? prim.find("attributes") : prim.end();
      if (attrs == prim.end() || !attrs->is_object()) return at(path, where + " has no attributes");
      std::int64_t nv = -1;
      for (const auto& [name, a] : attrs->items())
        if (!a.is_number_integer() || a.get<std::int64_t>() < 0 || a.get<std::int64_t>() >= static_cast<std::int64_t>(accessors.size()))
          return at(path, where + ": attribute " + name + " names no existing accessor");
      if (auto pos = attrs->find("POSITION"); pos != attrs->end()) nv = accessorCount(pos->get<std::int64_t>());
      if (nv < 0) return at(path, where + " has no POSITION attribute");
      for (const auto& [name, a] : attrs->items())
        if (accessorCount(a.get<std::int64_t>()) != nv)
          return at(path, where + ": attribute " + name + " has " + std::to_string(accessorCount(a.get<std::int64_t>())) +
                              " values, but POSITION has " + std::to_string(nv));
      auto ind = integer(prim, "indices");
      if (!ind) continue;
      if (*ind < 0 || *ind >= static_cast<std::int64_t>(accessors.size())) return at(path, where + ": indices names no existing accessor");
      const json& acc = accessors[static_cast<std::size_t>(*ind)];
      const std::int64_t ct = integer(acc, "componentType").value_or(0);
      if (ct != 5121 && ct != 5123 && ct != 5125) return at(path, where + ": the index accessor is not of unsigned integers");
      auto view = integer(acc, "bufferView");
      if (!view) continue;
      const View& w = views[static_cast<std::size_t>(*view)];
      const Buffer& b = buffers[static_cast<std::size_t>(w.buffer)];
      if (!b.known) continue;
      const int cs = componentSize(ct);
      const std::int64_t stride = w.stride ? w.stride : cs;
      const std::int64_t count = integer(acc, "count").value_or(0);
      const char* base = b.data.data() + w.offset + integer(acc, "byteOffset").value_or(0);
      for (std::int64_t k = 0; k < count; ++k) {
        std::uint32_t v = 0;
        std::memcpy(&v, base + k * stride, static_cast<std::size_t>(cs));
        if (v >= static_cast<std::uint64_t>(nv))
          return at(path, where + ": index " + std::to_string(k) + " names vertex " + std::to_string(v) + ", but there are " +
                              plural(static_cast<std::uint64_t>(nv), "vertex", "vertices"));
      }
    }
  }
  return okStatus();
}

}  // namespace sf::scene::precheck
