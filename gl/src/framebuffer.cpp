#include "sf/gl/framebuffer.h"

#include "sf/base/check.h"

namespace sf::gl {

Texture2D::Texture2D(int w, int h, GLenum format, int samples, GLenum filter) : w_(w), h_(h) {
  if (samples > 1) {
    glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &id_);
    glTextureStorage2DMultisample(id_, samples, format, w, h, GL_TRUE);
  } else {
    glCreateTextures(GL_TEXTURE_2D, 1, &id_);
    glTextureStorage2D(id_, 1, format, w, h);
    glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
    glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
    glTextureParameteri(id_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
}

Texture2D& Texture2D::operator=(Texture2D&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteTextures(1, &id_);
    id_ = o.id_;
    w_ = o.w_;
    h_ = o.h_;
    o.id_ = 0;
  }
  return *this;
}

Texture2D::~Texture2D() {
  if (id_) glDeleteTextures(1, &id_);
}

Framebuffer::Framebuffer(int w, int h, const std::vector<GLenum>& formats, bool depth, int samples)
    : w_(w), h_(h), samples_(samples) {
  glCreateFramebuffers(1, &fbo_);
  for (std::size_t i = 0; i < formats.size(); ++i) {
    GLenum f = formats[i];
    bool integer = f == GL_R32UI || f == GL_R32I;
    colours_.emplace_back(w, h, f, samples, integer ? GL_NEAREST : GL_LINEAR);
    glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), colours_.back().id(), 0);
  }
  if (depth) {
    glCreateRenderbuffers(1, &depth_);
    if (samples > 1) glNamedRenderbufferStorageMultisample(depth_, samples, GL_DEPTH_COMPONENT32F, w, h);
    else glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT32F, w, h);
    glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  }
  std::vector<int> all;
  for (std::size_t i = 0; i < formats.size(); ++i) all.push_back(static_cast<int>(i));
  drawBuffers(all);
  GLenum st = glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER);
  SF_CHECK_EQ(st, static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
}

Framebuffer::~Framebuffer() {
  colours_.clear();
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  glDeleteFramebuffers(1, &fbo_);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

void Framebuffer::drawBuffers(const std::vector<int>& attachments) const {
  std::vector<GLenum> bufs(colours_.size(), GL_NONE);
  for (int a : attachments) bufs[static_cast<std::size_t>(a)] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(a);
  glNamedFramebufferDrawBuffers(fbo_, static_cast<GLsizei>(bufs.size()), bufs.data());
}

void blitColour(const Framebuffer& src, int i, const Framebuffer& dst, int j, GLenum filter) {
  glNamedFramebufferReadBuffer(src.id(), GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
  GLenum db = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(j);
  glNamedFramebufferDrawBuffers(dst.id(), 1, &db);
  glBlitNamedFramebuffer(src.id(), dst.id(), 0, 0, src.width(), src.height(), 0, 0, dst.width(),
                         dst.height(), GL_COLOR_BUFFER_BIT, filter);
}

}  // namespace sf::gl
