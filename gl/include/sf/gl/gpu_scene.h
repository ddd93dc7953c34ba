// A Scene uploaded to the GPU: one vertex array (position, normal, uv, component) and one index
// buffer, plus the textures; draw ranges group consecutive components that share a texture.
#pragma once

#include <vector>

#include <epoxy/gl.h>

#include "sf/scene/scene.h"

namespace sf::gl {

class GpuScene {
 public:
  explicit GpuScene(const scene::Scene& s);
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
  GLuint texture(int i) const { return textures_[static_cast<std::size_t>(i)]; }
  std::size_t componentCount() const { return components_; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  std::vector<GLuint> textures_;
  std::vector<DrawRange> ranges_;
  std::size_t components_ = 0;
};

}  // namespace sf::gl
