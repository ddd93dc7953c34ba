// A Scene uploaded to the GPU: one vertex array (position, normal, uv, component) and one index
// buffer, plus the textures; draw ranges group consecutive components that share a texture. For
// flat shading a second, unindexed vertex array holds each triangle's own three vertices with its
// face normal (when asked for at construction): the face's lighting is then computed once per vertex rather
// than per fragment; a third holds the same vertices with per-corner normals (shading.normals =
// auto). Their positions are the same floats in the same order, so all draw the same depth.
#pragma once

#include <vector>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include "sf/scene/scene.h"

namespace sf::gl {

class GpuScene {
 public:
  // withFlat: also upload the per-triangle vertices (drawFlat).
  explicit GpuScene(const scene::Scene& s, bool withFlat = false);
  ~GpuScene();
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;

  struct DrawRange {
    GLuint firstIndex;
    GLsizei count;
    int texture;  // index into textures(), -1 for none
  };
  // Binds the vertex array and calls `perRange(texture)` before each draw.
  template <class F>
  void draw(F&& perRange) const {
    glBindVertexArray(vao_);
    for (const auto& r : ranges_) {
      perRange(r.texture);
      glDrawElements(GL_TRIANGLES, r.count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(r.firstIndex) * 4));
    }
  }
  // The same with the per-triangle vertices (face normals); needs withFlat.
  bool hasFlat() const { return flatVao_ != 0; }
  template <class F>
  void drawFlat(F&& perRange) const {
    drawUnindexed(flatVao_, perRange);
  }
  // Per-corner normals (3 per triangle, colour::shadingNormals): a third, unindexed vertex array
  // with the flat one's vertices and these normals, replaced by each call; drawCorners draws it.
  void setCornerNormals(const std::vector<glm::vec3>& corner);
  bool hasCorners() const { return cornerVao_ != 0; }
  template <class F>
  void drawCorners(F&& perRange) const {
    drawUnindexed(cornerVao_, perRange);
  }
  GLuint texture(int i) const { return textures_[static_cast<std::size_t>(i)]; }
  std::size_t componentCount() const { return components_; }

 private:
  // An unindexed array (vertex k is index k's vertex) drawn range by range.
  template <class F>
  void drawUnindexed(GLuint vao, F& perRange) const {
    glBindVertexArray(vao);
    for (const auto& r : ranges_) {
      perRange(r.texture);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(r.firstIndex), r.count);
    }
  }

  const scene::Scene* scene_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0, flatVao_ = 0, flatVbo_ = 0, cornerVao_ = 0, cornerVbo_ = 0;
  std::vector<GLuint> textures_;
  std::vector<DrawRange> ranges_;
  std::size_t components_ = 0;
};

}  // namespace sf::gl
