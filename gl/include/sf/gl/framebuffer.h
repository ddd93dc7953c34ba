// Framebuffers with named colour attachments (DSA), optionally multisampled.
#pragma once

#include <vector>

#include <epoxy/gl.h>

namespace sf::gl {

class Texture2D {
 public:
  Texture2D() = default;
  Texture2D(int w, int h, GLenum format, int samples = 1, GLenum filter = GL_LINEAR);
  Texture2D(Texture2D&& o) noexcept { *this = std::move(o); }
  Texture2D& operator=(Texture2D&& o) noexcept;
  ~Texture2D();
  GLuint id() const { return id_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  GLuint id_ = 0;
  int w_ = 0, h_ = 0;
};

class Framebuffer {
 public:
  // Colour attachment formats in order (location i -> GL_COLOR_ATTACHMENTi), optional depth.
  Framebuffer(int w, int h, const std::vector<GLenum>& colourFormats, bool depth, int samples = 1);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind() const;
  GLuint id() const { return fbo_; }
  const Texture2D& colour(std::size_t i) const { return colours_[i]; }
  int width() const { return w_; }
  int height() const { return h_; }
  int samples() const { return samples_; }
  // Enables only the listed attachments for drawing (others get GL_NONE).
  void drawBuffers(const std::vector<int>& attachments) const;

 private:
  GLuint fbo_ = 0;
  GLuint depth_ = 0;
  int w_, h_, samples_;
  std::vector<Texture2D> colours_;
};

// Resolves (or copies) attachment `i` of `src` into attachment `j` of `dst`.
void blitColour(const Framebuffer& src, int i, const Framebuffer& dst, int j, GLenum filter = GL_NEAREST);

}  // namespace sf::gl
