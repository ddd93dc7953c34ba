// The pre-check's entry point: what the content is (by its signature) against what the
// extension promises, then the format's own check (precheck_*.cpp).
#include "sf/scene/model_precheck.h"

#include <cstring>

#include "precheck_formats.h"
#include "sf/base/strings.h"

namespace sf::scene {
namespace fs = std::filesystem;

namespace precheck {

int lineAt(std::string_view bytes, std::size_t offset) {
  offset = std::min(offset, bytes.size());
  int line = 1;
  for (std::size_t i = 0; i < offset; ++i) line += bytes[i] == '\n';
  return line;
}

std::string plural(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace precheck

namespace {

enum class Kind { Unknown, Gltf, Glb, Ply, Xml, Off, Stl };

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Gltf: return "glTF";
    case Kind::Glb: return "binary glTF (GLB)";
    case Kind::Ply: return "PLY";
    case Kind::Xml: return "XML (COLLADA)";
    case Kind::Off: return "OFF";
    case Kind::Stl: return "STL";
    case Kind::Unknown: break;
  }
  return "model";
}

std::string aFileOf(Kind k) {
  switch (k) {
    case Kind::Gltf: return "a glTF (JSON) file";
    case Kind::Xml: return "an XML (COLLADA) file";
    case Kind::Off: return "an OFF file";
    default: return std::string("a ") + kindName(k) + " file";
  }
}

const char* kindExtension(Kind k) {
  switch (k) {
    case Kind::Gltf: return ".gltf";
    case Kind::Glb: return ".glb";
    case Kind::Ply: return ".ply";
    case Kind::Xml: return ".dae";
    case Kind::Off: return ".off";
    case Kind::Stl: return ".stl";
    case Kind::Unknown: break;
  }
  return "";
}

Kind kindOfExtension(const std::string& ext) {
  if (ext == ".gltf") return Kind::Gltf;
  if (ext == ".glb") return Kind::Glb;
  if (ext == ".ply") return Kind::Ply;
  if (ext == ".dae") return Kind::Xml;
  if (ext == ".off") return Kind::Off;
  if (ext == ".stl") return Kind::Stl;
  return Kind::Unknown;
}

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

std::string_view skipSpace(std::string_view s) {
  if (startsWith(s, "\xEF\xBB\xBF")) s.remove_prefix(3);  // UTF-8 byte order mark
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) ++i;
  return s.substr(i);
}

// The kinds a content signature identifies for sure. STL, OBJ, FBX, 3DS, IFC are left Unknown
// (no signature, or one that other formats share).
Kind sniff(std::string_view bytes) {
  if (startsWith(bytes, "glTF")) return Kind::Glb;
  if (startsWith(bytes, "ply\n") || startsWith(bytes, "ply\r")) return Kind::Ply;
  std::string_view t = skipSpace(bytes);
  if (startsWith(t, "{")) return Kind::Gltf;
  if (startsWith(t, "<")) return Kind::Xml;
  // OFF: the first word (after comments) is OFF, COFF, NOFF, STCNOFF, 4OFF, ...
  while (startsWith(t, "#")) {
    auto nl = t.find('\n');
    t = nl == std::string_view::npos ? std::string_view{} : skipSpace(t.substr(nl));
  }
  std::size_t w = 0;
  while (w < t.size() && w < 16 && std::strchr("STCN4nOF", t[w]) && t[w] != '\0') ++w;
  if (w >= 3 && t.substr(0, w).ends_with("OFF") && (w == t.size() || std::strchr(" \t\r\n", t[w])))
    return Kind::Off;
  return Kind::Unknown;
}

}  // namespace

Status precheckModel(const fs::path& path, std::string_view bytes) {
  const std::string ext = toLower(path.extension().string());
  const Kind want = kindOfExtension(ext);
  const Kind got = sniff(bytes);
  if (got != Kind::Unknown && got != want) {
    // A signature that names another format: Assimp would pick an importer by extension and
    // misread the file, or pick one by content and hide the mix-up.
    if (want != Kind::Unknown || got == Kind::Ply || got == Kind::Glb || got == Kind::Gltf ||
        got == Kind::Off)
      return precheck::at(path, "the content is " + aFileOf(got) +
                                    ", not " + (want == Kind::Unknown ? ext.substr(ext.empty() ? 0 : 1) : std::string(kindName(want))) +
                                    " (rename it " + kindExtension(got) + ")");
  }
  if (got == Kind::Unknown && want != Kind::Unknown && want != Kind::Stl) {
    const char* expect = want == Kind::Gltf ? "a JSON object ('{')" : want == Kind::Glb ? "the \"glTF\" signature"
                         : want == Kind::Ply ? "\"ply\""
                         : want == Kind::Xml ? "an XML element ('<')" : "an OFF header";
    return precheck::at(path, "not " + aFileOf(want) + ": it does not start with " + expect);
  }
  switch (want) {
    case Kind::Gltf: return precheck::gltf(path, bytes, false);
    case Kind::Glb: return precheck::gltf(path, bytes, true);
    case Kind::Ply: return precheck::ply(path, bytes);
    case Kind::Xml: return precheck::collada(path, bytes);
    case Kind::Off: return precheck::off(path, bytes);
    case Kind::Stl: return precheck::stl(path, bytes);
    case Kind::Unknown: break;
  }
  if (ext == ".obj") return precheck::obj(path, bytes);
  return okStatus();
}

}  // namespace sf::scene
