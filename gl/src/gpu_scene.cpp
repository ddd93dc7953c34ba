#include "sf/gl/gpu_scene.h"

#include <algorithm>
#include <cstring>

#include <glm/glm.hpp>

namespace sf::gl {

namespace {
struct Vertex {
  float pos[3];
  float normal[3];
  float uv[2];
  std::uint32_t component;
};

void describe(GLuint vao, GLuint vbo) {
  glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, pos));
  glEnableVertexArrayAttrib(vao, 1);
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
  glEnableVertexArrayAttrib(vao, 2);
  glVertexArrayAttribFormat(vao, 2, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, uv));
  glEnableVertexArrayAttrib(vao, 3);
  glVertexArrayAttribIFormat(vao, 3, 1, GL_UNSIGNED_INT, offsetof(Vertex, component));
  for (GLuint a = 0; a < 4; ++a) glVertexArrayAttribBinding(vao, a, 0);
}

std::vector<Vertex> indexedVertices(const scene::Mesh& m) {
  std::vector<Vertex> verts(m.positions.size());
  for (std::size_t i = 0; i < verts.size(); ++i) {
    Vertex& v = verts[i];
    std::memcpy(v.pos, &m.positions[i], sizeof v.pos);
    std::memcpy(v.normal, &m.normals[i], sizeof v.normal);
    if (!m.uvs.empty()) {
      v.uv[0] = m.uvs[i].x;
      v.uv[1] = m.uvs[i].y;
    } else {
      v.uv[0] = v.uv[1] = 0.f;
    }
    v.component = m.componentOfVertex[i];
  }
  return verts;
}

// An unindexed copy (vertex k is index k's vertex) with the normal of each corner, uploaded into
// a new buffer and vertex array.
void uploadUnindexed(const scene::Mesh& m, const std::vector<Vertex>& verts, auto&& normalOf, GLuint& vbo, GLuint& vao) {
  std::vector<Vertex> out(m.indices.size());
  for (std::size_t q = 0; q < m.indices.size(); ++q) {
    out[q] = verts[m.indices[q]];
    const glm::vec3 n = normalOf(q);
    std::memcpy(out[q].normal, &n, sizeof n);
  }
  glCreateBuffers(1, &vbo);
  glNamedBufferStorage(vbo, static_cast<GLsizeiptr>(std::max<std::size_t>(out.size(), 1) * sizeof(Vertex)),
                       out.empty() ? nullptr : out.data(), 0);
  glCreateVertexArrays(1, &vao);
  describe(vao, vbo);
}
}  // namespace

GpuScene::GpuScene(const scene::Scene& s, bool withFlat) : scene_(&s), components_(s.components.size()) {
  const auto& m = s.mesh;
  const std::vector<Vertex> verts = indexedVertices(m);
  glCreateBuffers(1, &vbo_);
  glNamedBufferStorage(vbo_, static_cast<GLsizeiptr>(verts.size() * sizeof(Vertex)), verts.data(), 0);
  glCreateBuffers(1, &ibo_);
  glNamedBufferStorage(ibo_, static_cast<GLsizeiptr>(m.indices.size() * 4), m.indices.data(), 0);
  glCreateVertexArrays(1, &vao_);
  describe(vao_, vbo_);
  glVertexArrayElementBuffer(vao_, ibo_);
  if (withFlat) {
    // Each corner with its triangle's face normal.
    uploadUnindexed(m, verts, [&](std::size_t q) {
      const std::size_t t = q - q % 3;
      const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
      const glm::vec3 n = glm::cross(b - a, c - a);
      const float len = glm::length(n);
      return len > 0.f ? n / len : m.normals[m.indices[t]];
    }, flatVbo_, flatVao_);
  }

  for (const auto& t : s.textures) {
    GLuint tex = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &tex);
    int levels = 1;
    for (int d = std::max(t.width, t.height); d > 1; d /= 2) ++levels;
    glTextureStorage2D(tex, levels, GL_SRGB8_ALPHA8, t.width, t.height);
    glTextureSubImage2D(tex, 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    glGenerateTextureMipmap(tex);
    glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_REPEAT);
    textures_.push_back(tex);
  }
  // Components are contiguous in the index buffer: merge neighbours sharing a texture.
  for (const auto& c : s.components) {
    if (c.indexCount == 0) continue;
    int tex = c.textureIndex;
    if (!ranges_.empty() && ranges_.back().texture == tex &&
        ranges_.back().firstIndex + static_cast<GLuint>(ranges_.back().count) == c.firstIndex) {
      ranges_.back().count += static_cast<GLsizei>(c.indexCount);
    } else {
      ranges_.push_back({c.firstIndex, static_cast<GLsizei>(c.indexCount), tex});
    }
  }
}

void GpuScene::setCornerNormals(const std::vector<glm::vec3>& corner) {
  if (cornerVao_) glDeleteVertexArrays(1, &cornerVao_);
  if (cornerVbo_) glDeleteBuffers(1, &cornerVbo_);
  const auto& m = scene_->mesh;
  uploadUnindexed(m, indexedVertices(m), [&](std::size_t q) { return q < corner.size() ? corner[q] : m.normals[m.indices[q]]; },
                  cornerVbo_, cornerVao_);
}

GpuScene::~GpuScene() {
  if (cornerVao_) glDeleteVertexArrays(1, &cornerVao_);
  if (cornerVbo_) glDeleteBuffers(1, &cornerVbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vbo_);
  if (flatVao_) glDeleteVertexArrays(1, &flatVao_);
  if (flatVbo_) glDeleteBuffers(1, &flatVbo_);
  glDeleteBuffers(1, &ibo_);
  if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
}

}  // namespace sf::gl
