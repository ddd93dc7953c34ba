// Model import through Assimp. The scene is flattened into world space (node transforms applied),
// converted to Y-up, and kept as one vertex/index array with per-vertex component ids, so the
// renderer draws it in one call and a segmentation focus can address any node, mesh or material.
// Runs in the isolated child: plain single-threaded C++, no OpenCV, no TBB.
#include "assimp_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/strings.h"
#include "sf/scene/up_axis_inference.h"

namespace sf::scene {
namespace fs = std::filesystem;

namespace {

glm::mat4 toGlm(const aiMatrix4x4& m) {
  // Assimp is row-major with translation in the last column (a4, b4, c4).
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                   m.b4, m.c4, m.d4);
}

// Rotation taking the given up axis to +Y (right-handed).
glm::mat4 upToY(UpAxis a) {
  switch (a) {
    case UpAxis::Y: return glm::mat4(1.f);
    case UpAxis::Z: return glm::rotate(glm::mat4(1.f), glm::radians(-90.f), glm::vec3(1, 0, 0));
    case UpAxis::X: return glm::rotate(glm::mat4(1.f), glm::radians(90.f), glm::vec3(0, 0, 1));
    case UpAxis::NegY: return glm::rotate(glm::mat4(1.f), glm::radians(180.f), glm::vec3(1, 0, 0));
    case UpAxis::NegZ: return glm::rotate(glm::mat4(1.f), glm::radians(90.f), glm::vec3(1, 0, 0));
    case UpAxis::NegX: return glm::rotate(glm::mat4(1.f), glm::radians(-90.f), glm::vec3(0, 0, 1));
  }
  return glm::mat4(1.f);
}

struct Importer {
  const aiScene* ai = nullptr;
  fs::path dir;
  bool loadTextures = true;
  Scene out;
  std::map<std::string, int> textureByPath;

  // Records the material's diffuse texture for resolveTextures (no decoding here: this may run
  // in the isolated child, which must not touch OpenCV's thread pool).
  int loadTexture(const aiMaterial* mat) {
    if (!loadTextures || mat->GetTextureCount(aiTextureType_DIFFUSE) == 0) return -1;
    aiString p;
    if (mat->GetTexture(aiTextureType_DIFFUSE, 0, &p) != AI_SUCCESS) return -1;
    std::string key = p.C_Str();
    if (auto it = textureByPath.find(key); it != textureByPath.end()) return it->second;
    Texture t;
    t.name = key;
    if (const aiTexture* emb = ai->GetEmbeddedTexture(p.C_Str())) {
      if (emb->mHeight == 0) {  // compressed (PNG/JPEG) bytes, decoded later
        const auto* b = reinterpret_cast<const std::uint8_t*>(emb->pcData);
        t.rgba.assign(b, b + emb->mWidth);
      } else if (emb->mWidth <= 65536 && emb->mHeight <= 65536) {  // raw BGRA texels
        t.width = static_cast<int>(emb->mWidth);
        t.height = static_cast<int>(emb->mHeight);
        t.rgba.resize(std::size_t{emb->mWidth} * emb->mHeight * 4);
        for (std::size_t i = 0; i < std::size_t{emb->mWidth} * emb->mHeight; ++i) {
          const aiTexel& x = emb->pcData[i];
          t.rgba[4 * i] = x.r;
          t.rgba[4 * i + 1] = x.g;
          t.rgba[4 * i + 2] = x.b;
          t.rgba[4 * i + 3] = x.a;
        }
      }
      if (t.rgba.empty()) {
        textureByPath[key] = -1;
        return -1;
      }
    }
    out.textures.push_back(std::move(t));
    const int index = static_cast<int>(out.textures.size() - 1);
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

  // Depth-first over the node tree with an explicit stack (a file may nest thousands deep).
  void walk(const aiNode* root, const glm::mat4& rootXf) {
    std::vector<std::pair<const aiNode*, glm::mat4>> stack{{root, rootXf}};
    while (!stack.empty()) {
      auto [node, parent] = stack.back();
      stack.pop_back();
      if (!node) continue;
      glm::mat4 xf = parent * toGlm(node->mTransformation);
      for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        unsigned mi = node->mMeshes[i];
        if (mi < ai->mNumMeshes) addMesh(node, ai->mMeshes[mi], xf);
      }
      // Children pushed last-first so that they are visited in file order, as before.
      for (unsigned i = node->mNumChildren; i-- > 0;) stack.emplace_back(node->mChildren[i], xf);
    }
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
  if (axis == 2) return sign < 0 ? UpAxis::NegZ : UpAxis::Z;
  if (axis == 0) return sign < 0 ? UpAxis::NegX : UpAxis::X;
  return sign < 0 ? UpAxis::NegY : UpAxis::Y;
}

// The formats that carry no up axis (nor units): the up axis is inferred from the geometry.
bool carriesNoUpAxis(const std::string& ext) {
  return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}

// The first bytes of the file, where exporters name themselves ("# Blender v2.79 OBJ File").
std::string fileHeader(const fs::path& path) {
  std::string head(4096, '\0');
  std::FILE* f = std::fopen(path.string().c_str(), "rb");
  if (!f) return {};
  head.resize(std::fread(head.data(), 1, head.size(), f));
  std::fclose(f);
  return head;
}

}  // namespace

bool isModelFormat(const fs::path& path) {
  const std::string ext = toLower(path.extension().string());
  if (ext.size() < 2) return false;
  static const Assimp::Importer importer;  // IsExtensionSupported reads only its readers' list
  return importer.IsExtensionSupported(ext);
}

Result<Scene> importWithAssimp(const fs::path& path, const LoadOptions& opt) {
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

  auto freshImporter = [&] {
    Importer imp;
    imp.ai = ai;
    imp.dir = path.parent_path();
    imp.loadTextures = opt.loadTextures;
    return imp;
  };
  Importer imp = freshImporter();
  UpAxis declared = opt.upAxis ? *opt.upAxis : declaredUpAxis(ai, ext).value_or(UpAxis::Y);
  imp.out.upSource = opt.upAxis ? UpSource::Override : UpSource::File;
  // Files Assimp converts report Z-up in metadata for information; we record what was declared.
  if (!opt.upAxis && (ext == ".dae" || ext == ".ifc")) {
    int32_t axis = 1;
    if (ai->mMetaData && ai->mMetaData->Get("UpAxis", axis) && axis == 2) imp.out.sourceUp = UpAxis::Z;
    if (ext == ".ifc") imp.out.sourceUp = UpAxis::Z;  // IFC's world is Z-up; Assimp converts it
    // Assimp 5.2's COLLADA reader converts <up_axis> without reporting it: read it here.
    if (const auto at = daeText.find("<up_axis>"); at != std::string::npos) {
      const std::string value = daeText.substr(at + 9, 24);
      if (value.find("Z_UP") != std::string::npos) imp.out.sourceUp = UpAxis::Z;
      if (value.find("X_UP") != std::string::npos) imp.out.sourceUp = UpAxis::X;
    }
  }
  bool convertHere = opt.upAxis || ext == ".fbx";
  imp.out.upReason = opt.upAxis                           ? "set by --up or the scene file's \"up\""
                     : ext == ".dae"                      ? "the file's <up_axis>"
                     : ext == ".ifc"                      ? "IFC is Z-up"
                     : ext == ".gltf" || ext == ".glb"    ? "glTF is Y-up"
                     : ext == ".fbx"                      ? "the file's UpAxis"
                                                          : "the format's default";
  if (!opt.upAxis && ext == ".dae" && !daeText.empty() && daeText.find("<up_axis") == std::string::npos) {
    // COLLADA 1.4.1 requires an <asset> block; files without one come from exporters (SketchUp
    // derived, the stylized-focus authors' tools) whose convention is Z-up, as the spec's Y-up
    // default would lay them on their side. --up / the scene file's "up" overrides this.
    declared = UpAxis::Z;
    convertHere = true;
    imp.out.upReason = "no <asset> block: the convention of the SketchUp-derived exporters that omit it";
  }
  const bool sketchUpUnits = !opt.upAxis && ext == ".dae" && !daeText.empty() && daeText.find("<asset") == std::string::npos;
  if (!opt.upAxis && carriesNoUpAxis(ext)) {
    // Nothing declared: the geometry, in the file's coordinates, says (or the convention stays).
    imp.walk(ai->mRootNode, glm::mat4(1.f));
    const UpInference inferred = inferUpAxis(imp.out.mesh, upConvention(ext, fileHeader(path)));
    if (inferred.up != UpAxis::Y) {
      imp = freshImporter();
      imp.walk(ai->mRootNode, upToY(inferred.up));
    }
    imp.out.sourceUp = inferred.up;
    imp.out.upSource = inferred.fromGeometry ? UpSource::Inferred : UpSource::Convention;
    imp.out.upReason = inferred.reason;
  } else {
    imp.walk(ai->mRootNode, convertHere ? upToY(declared) : glm::mat4(1.f));
    if (convertHere) imp.out.sourceUp = declared;
  }
  if (ai->mMetaData && ext == ".fbx") {
    // FBX's UnitScaleFactor is centimetres per file unit.
    double scale = 1.0;
    float scalef = 1.f;
    if (ai->mMetaData->Get("UnitScaleFactor", scale)) imp.out.unitScale = static_cast<float>(scale) * 0.01f;
    else if (ai->mMetaData->Get("UnitScaleFactor", scalef)) imp.out.unitScale = scalef * 0.01f;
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
  if (sketchUpUnits) {
    // No <asset>, so no <unit>: COLLADA's default is metres, but the exporters that omit the
    // block write SketchUp's internal inches as often as not.
    s.unitsSource = UnitsSource::Unknown;
    const glm::vec3 e = s.bounds.size();
    const float d = std::max({e.x, e.y, e.z});
    char why[200];
    std::snprintf(why, sizeof why, "no <unit>: %.4g units across, %.3g m as SketchUp's inches, %.4g m as metres", d,
                  d * 0.0254f, d);
    s.unitsReason = why;
  } else if (carriesNoUpAxis(ext)) {
    // glTF, COLLADA and IFC are in metres once Assimp has read them; FBX states its scale.
    const UnitsGuess units = guessUnits(s.bounds, ext);
    s.unitsSource = units.source;
    s.unitScale = units.metresPerUnit;
    s.unitsReason = units.reason;
  }

  return std::move(s);
}

}  // namespace sf::scene
