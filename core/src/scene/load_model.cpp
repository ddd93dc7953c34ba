// Model import through Assimp. The scene is flattened into world space (node transforms applied),
// converted to Y-up, and kept as one vertex/index array with per-vertex component ids, so the
// renderer draws it in one call and a segmentation focus can address any node, mesh or material.
#include "sf/scene/load_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/paths.h"
#include "sf/base/strings.h"
#include "sf/scene/scene_cache.h"

namespace sf::scene {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kLoaderVersion = 4;  // bump when the processed result changes

glm::mat4 toGlm(const aiMatrix4x4& m) {
  // Assimp is row-major with translation in the last column (a4, b4, c4).
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                   m.b4, m.c4, m.d4);
}

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t cacheKey(const fs::path& path, const LoadOptions& opt) {
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(path, ec);
  std::string s = canon.string();
  std::uint64_t h = 1469598103934665603ull;
  h = fnv1a(h, s.data(), s.size());
  auto size = fs::file_size(path, ec);
  h = fnv1a(h, &size, sizeof size);
  auto mtime = fs::last_write_time(path, ec).time_since_epoch().count();
  h = fnv1a(h, &mtime, sizeof mtime);
  int up = opt.upAxis ? static_cast<int>(*opt.upAxis) : -1;
  h = fnv1a(h, &up, sizeof up);
  int tex = opt.loadTextures;
  h = fnv1a(h, &tex, sizeof tex);
  h = fnv1a(h, &kLoaderVersion, sizeof kLoaderVersion);
  return h;
}

// Rotation taking the given up axis to +Y (right-handed).
glm::mat4 upToY(UpAxis a) {
  switch (a) {
    case UpAxis::Y: return glm::mat4(1.f);
    case UpAxis::Z: return glm::rotate(glm::mat4(1.f), glm::radians(-90.f), glm::vec3(1, 0, 0));
    case UpAxis::X: return glm::rotate(glm::mat4(1.f), glm::radians(90.f), glm::vec3(0, 0, 1));
  }
  return glm::mat4(1.f);
}

struct Importer {
  const aiScene* ai = nullptr;
  fs::path dir;
  bool loadTextures = true;
  Scene out;
  std::map<std::string, int> textureByPath;
  std::string warning;

  int loadTexture(const aiMaterial* mat) {
    if (!loadTextures || mat->GetTextureCount(aiTextureType_DIFFUSE) == 0) return -1;
    aiString p;
    if (mat->GetTexture(aiTextureType_DIFFUSE, 0, &p) != AI_SUCCESS) return -1;
    std::string key = p.C_Str();
    if (auto it = textureByPath.find(key); it != textureByPath.end()) return it->second;
    cv::Mat img;
    if (const aiTexture* emb = ai->GetEmbeddedTexture(p.C_Str())) {
      if (emb->mHeight == 0) {  // compressed (PNG/JPEG) bytes
        cv::Mat raw(1, static_cast<int>(emb->mWidth), CV_8UC1, emb->pcData);
        img = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
      } else {  // raw BGRA texels
        img = cv::Mat(static_cast<int>(emb->mHeight), static_cast<int>(emb->mWidth), CV_8UC4,
                      emb->pcData).clone();
      }
    } else {
      std::string rel = key;
      std::replace(rel.begin(), rel.end(), '\\', '/');
      fs::path f = dir / rel;
      std::error_code ec;
      if (!fs::exists(f, ec)) f = dir / fs::path(rel).filename();
      if (fs::exists(f, ec)) img = cv::imread(f.string(), cv::IMREAD_UNCHANGED);
    }
    int index = -1;
    if (!img.empty()) {
      cv::Mat rgba;
      if (img.depth() != CV_8U) img.convertTo(img, CV_8U, img.depth() == CV_16U ? 1 / 257.0 : 255.0);
      switch (img.channels()) {
        case 1: cv::cvtColor(img, rgba, cv::COLOR_GRAY2RGBA); break;
        case 3: cv::cvtColor(img, rgba, cv::COLOR_BGR2RGBA); break;
        default: cv::cvtColor(img, rgba, cv::COLOR_BGRA2RGBA); break;
      }
      Texture t;
      t.name = key;
      t.width = rgba.cols;
      t.height = rgba.rows;
      t.rgba.assign(rgba.data, rgba.data + rgba.total() * 4);
      out.textures.push_back(std::move(t));
      index = static_cast<int>(out.textures.size() - 1);
    } else if (warning.empty()) {
      warning = "texture \"" + key + "\" not found";
    }
    textureByPath[key] = index;
    return index;
  }

  void addMesh(const aiNode* node, const aiMesh* m, const glm::mat4& xf) {
    const glm::mat3 nxf = glm::transpose(glm::inverse(glm::mat3(xf)));
    const aiMaterial* mat = m->mMaterialIndex < ai->mNumMaterials ? ai->mMaterials[m->mMaterialIndex] : nullptr;

    Component c;
    c.meshName = m->mName.C_Str();
    std::string nodeName = node->mName.C_Str();
    // Assimp invents names for unnamed COLLADA nodes and meshes ("$ColladaAutoName$_12"): a
    // user cannot know them, so fall back to the next real name (mesh, then material).
    auto invented = [](const std::string& n) { return n.empty() || n[0] == '$' || n == "defaultobject"; };
    if (invented(c.meshName)) c.meshName.clear();
    c.name = !invented(nodeName) ? nodeName : c.meshName;
    if (c.name.empty() && mat) {
      aiString mn;
      if (mat->Get(AI_MATKEY_NAME, mn) == AI_SUCCESS && !invented(mn.C_Str()))
        c.name = std::string(mn.C_Str()) + "_" + std::to_string(out.components.size());
    }
    if (c.name.empty()) c.name = "component_" + std::to_string(out.components.size());
    if (mat) {
      aiString mn;
      if (mat->Get(AI_MATKEY_NAME, mn) == AI_SUCCESS) c.materialName = mn.C_Str();
      aiColor4D d;
      if (mat->Get(AI_MATKEY_COLOR_DIFFUSE, d) == AI_SUCCESS && c.materialName != AI_DEFAULT_MATERIAL_NAME) {
        c.materialColour = glm::vec3(d.r, d.g, d.b);
        c.hasMaterialColour = true;
      }
      if (m->HasTextureCoords(0)) c.textureIndex = loadTexture(mat);
    }
    const auto id = static_cast<std::uint32_t>(out.components.size());

    if (m->mPrimitiveTypes & aiPrimitiveType_LINE) {
      // Authored line primitives (SketchUp COLLADA <lines>): kept for the line work.
      auto base = static_cast<std::uint32_t>(out.lines.points.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D& p = m->mVertices[v];
        out.lines.points.emplace_back(xf * glm::vec4(p.x, p.y, p.z, 1.f));
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 2) continue;
        out.lines.segments.push_back(base + face.mIndices[0]);
        out.lines.segments.push_back(base + face.mIndices[1]);
        out.lines.componentOfSegment.push_back(id);
      }
      // A lines-only mesh still becomes a component (so its lines can be addressed).
      c.firstIndex = static_cast<std::uint32_t>(out.mesh.indices.size());
      c.indexCount = 0;
      out.components.push_back(std::move(c));
      return;
    }
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;

    auto base = static_cast<std::uint32_t>(out.mesh.positions.size());
    bool textured = c.textureIndex >= 0;
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      out.mesh.positions.emplace_back(xf * glm::vec4(p.x, p.y, p.z, 1.f));
      glm::vec3 n(0.f, 1.f, 0.f);
      if (m->HasNormals()) {
        n = nxf * glm::vec3(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z);
        float l = glm::length(n);
        n = l > 0 && std::isfinite(l) ? n / l : glm::vec3(0.f, 1.f, 0.f);
      }
      out.mesh.normals.push_back(n);
      out.mesh.componentOfVertex.push_back(id);
      if (textured || !out.mesh.uvs.empty()) {
        if (out.mesh.uvs.size() < base) out.mesh.uvs.resize(base, glm::vec2(0.f));
        glm::vec2 uv(0.f);
        if (m->HasTextureCoords(0)) uv = glm::vec2(m->mTextureCoords[0][v].x, m->mTextureCoords[0][v].y);
        out.mesh.uvs.push_back(uv);
      }
    }
    c.firstIndex = static_cast<std::uint32_t>(out.mesh.indices.size());
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) out.mesh.indices.push_back(base + face.mIndices[k]);
    }
    c.indexCount = static_cast<std::uint32_t>(out.mesh.indices.size()) - c.firstIndex;
    out.components.push_back(std::move(c));
  }

  void walk(const aiNode* node, const glm::mat4& parent) {
    glm::mat4 xf = parent * toGlm(node->mTransformation);
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      unsigned mi = node->mMeshes[i];
      if (mi < ai->mNumMeshes) addMesh(node, ai->mMeshes[mi], xf);
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) walk(node->mChildren[i], xf);
  }
};

// Removes whitespace after every '>' and before every '<' (outside comments this changes no
// COLLADA meaning: element text is whitespace-separated numbers or names).
std::string trimXmlText(const std::string& in) {
  std::string out;
  out.reserve(in.size());
  bool afterTag = false;
  for (char c : in) {
    bool ws = c == ' ' || c == '\t' || c == '\r' || c == '\n';
    if (afterTag && ws) continue;
    afterTag = false;
    if (c == '<') {
      while (!out.empty() && (out.back() == ' ' || out.back() == '\t' || out.back() == '\r' || out.back() == '\n'))
        out.pop_back();
    }
    if (c == '\r' || c == '\n') c = ' ';
    out.push_back(c);
    if (c == '>') afterTag = true;
  }
  return out;
}

std::optional<UpAxis> declaredUpAxis(const aiScene* s, const std::string& ext) {
  // COLLADA, IFC and glTF are already converted to Y-up by Assimp; FBX states its axis in
  // metadata and is not converted.
  if (ext != ".fbx" || !s->mMetaData) return std::nullopt;
  int32_t axis = 1, sign = 1;
  s->mMetaData->Get("UpAxis", axis);
  s->mMetaData->Get("UpAxisSign", sign);
  if (axis == 2) return UpAxis::Z;
  if (axis == 0) return UpAxis::X;
  return UpAxis::Y;
}

}  // namespace

Result<Scene> loadModel(const fs::path& path, const LoadOptions& opt) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error::at(path.string(), "no such file");
  if (fs::is_directory(path, ec)) return Error::at(path.string(), "is a folder, not a model file");
  if (fs::file_size(path, ec) == 0) return Error::at(path.string(), "the file is empty");

  const std::uint64_t key = cacheKey(path, opt);
  fs::path cacheFile;
  if (opt.useCache && !cacheDir().empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.sfscene", static_cast<unsigned long long>(key));
    cacheFile = cacheDir() / "scenes" / name;
    if (auto cached = readSceneCache(cacheFile, key)) return std::move(*cached);
  }

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT);
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.f);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure | aiProcess_FindInvalidData;
  const aiScene* ai = nullptr;
  try {
    ai = importer.ReadFile(path.string(), flags);
  } catch (const std::exception& e) {
    return Error::at(path.string(), std::string("cannot import: ") + e.what());
  }
  std::string ext = toLower(path.extension().string());
  // COLLADA text is read once: for the up-axis check below and, when needed, the retry.
  std::string daeText;
  if (ext == ".dae") {
    auto text = readFileText(path);
    if (text.ok()) daeText = std::move(text.value());
  }
  if ((!ai || !ai->mRootNode) && !daeText.empty()) {
    // Assimp 5.2's COLLADA number parser fails on whitespace leading an element's text (SketchUp
    // writes "<color>\r\n    0 0 0 1\r\n</color>"): retry from memory with text trimmed.
    // Textures are resolved by us, not Assimp, so no relative paths break.
    {
      std::string fixed = trimXmlText(daeText);
      try {
        ai = importer.ReadFileFromMemory(fixed.data(), fixed.size(), flags, "dae");
      } catch (const std::exception& e) {
        return Error::at(path.string(), std::string("cannot import: ") + e.what());
      }
    }
  }
  if (!ai || !ai->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown import error";
    if (why.find("contains no faces") != std::string::npos || why.find("no meshes") != std::string::npos)
      return Error::at(path.string(), "the file contains no geometry (no faces)");
    if (why.find("No suitable reader") != std::string::npos) {
      if (importer.IsExtensionSupported(ext))
        return Error::at(path.string(), "cannot import: the file is damaged or cut short (not readable as " + ext + ")");
      return Error::at(path.string(), "cannot import: \"" + ext + "\" is not a model format Assimp reads");
    }
    return Error::at(path.string(), "cannot import: " + trim(why));
  }
  if (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    return Error::at(path.string(), "the file is incomplete (cut short or missing data)");

  Importer imp;
  imp.ai = ai;
  imp.dir = path.parent_path();
  imp.loadTextures = opt.loadTextures;
  UpAxis declared = opt.upAxis ? *opt.upAxis : declaredUpAxis(ai, ext).value_or(UpAxis::Y);
  // Files Assimp converts report Z-up in metadata for information; we record what was declared.
  if (!opt.upAxis && (ext == ".dae" || ext == ".ifc")) {
    int32_t axis = 1;
    if (ai->mMetaData && ai->mMetaData->Get("UpAxis", axis) && axis == 2) imp.out.sourceUp = UpAxis::Z;
  }
  bool convertHere = opt.upAxis || ext == ".fbx";
  if (!opt.upAxis && ext == ".dae" && !daeText.empty() && daeText.find("<up_axis") == std::string::npos) {
    // COLLADA 1.4.1 requires an <asset> block; files without one come from exporters (SketchUp
    // derived, the stylized-focus authors' tools) whose convention is Z-up, as the spec's Y-up
    // default would lay them on their side. --up / the scene file's "up" overrides this.
    declared = UpAxis::Z;
    convertHere = true;
  }
  imp.walk(ai->mRootNode, convertHere ? upToY(declared) : glm::mat4(1.f));
  if (convertHere) imp.out.sourceUp = declared;
  if (ai->mMetaData) {
    double scale = 1.0;
    float scalef = 1.f;
    if (ai->mMetaData->Get("UnitScaleFactor", scale)) imp.out.unitScale = static_cast<float>(scale);
    else if (ai->mMetaData->Get("UnitScaleFactor", scalef)) imp.out.unitScale = scalef;
  }

  Scene& s = imp.out;
  s.sourcePath = path.string();
  if (s.mesh.indices.empty() && s.lines.segments.empty())
    return Error::at(path.string(), "the file contains no geometry (no triangles or lines)");
  if (s.mesh.indices.empty())
    return Error::at(path.string(), "the file contains lines but no surfaces to render");
  for (auto i : s.mesh.indices)
    if (i >= s.mesh.positions.size())
      return Error::at(path.string(), "a face refers to a vertex that does not exist");
  for (const auto& p : s.mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Error::at(path.string(), "vertex positions contain NaN or infinity");
    s.bounds.extend(p);
  }
  for (const auto& p : s.lines.points) s.bounds.extend(p);
  if (!s.mesh.uvs.empty()) s.mesh.uvs.resize(s.mesh.positions.size(), glm::vec2(0.f));

  if (!cacheFile.empty()) (void)writeSceneCache(cacheFile, s, key);  // a cache failure is not fatal
  return std::move(s);
}

std::string describeScene(const Scene& s, bool listComponents) {
  std::ostringstream o;
  o << "file:        " << s.sourcePath << "\n";
  o << "triangles:   " << s.mesh.triangleCount() << "\n";
  o << "vertices:    " << s.mesh.positions.size() << "\n";
  o << "lines:       " << s.lines.segmentCount() << " authored segments\n";
  o << "components:  " << s.components.size() << "\n";
  o << "textures:    " << s.textures.size() << "\n";
  o << "up axis:     " << upAxisName(s.sourceUp) << " in the file (shown Y-up)\n";
  o << "unit scale:  " << s.unitScale << " m per file unit\n";
  glm::vec3 sz = s.bounds.size();
  o << "bounds:      [" << s.bounds.lo.x << ", " << s.bounds.lo.y << ", " << s.bounds.lo.z << "] .. ["
    << s.bounds.hi.x << ", " << s.bounds.hi.y << ", " << s.bounds.hi.z << "]\n";
  o << "size:        " << sz.x << " x " << sz.y << " x " << sz.z << " (diameter " << s.diameter() << ")\n";
  std::map<std::string, int> materials;
  for (const auto& c : s.components) materials[c.materialName]++;
  o << "materials:   " << materials.size() << "\n";
  if (listComponents) {
    o << "\ncomponents (name / mesh / material / triangles):\n";
    for (const auto& c : s.components)
      o << "  " << c.name << " / " << c.meshName << " / " << c.materialName << " / " << c.indexCount / 3
        << (c.hasMaterialColour ? "" : " (no colour)") << "\n";
    o << "\nmaterials (name: components):\n";
    for (const auto& [name, n] : materials) o << "  " << (name.empty() ? "(none)" : name) << ": " << n << "\n";
  }
  return o.str();
}

}  // namespace sf::scene
