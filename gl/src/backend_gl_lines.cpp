// The GL backend's line passes (Cole et al. 2006, §3.3) on OpenGL 4.5: the polygons' depth the
// line samples are tested against (the colour pass's, copied, or drawn again), the priority buffer (R32UI, capsules as instanced quads, no depth
// test) and the strokes (R8, anti-aliased textured triangle strips blended with MAX). What is
// drawn, and in what order, is core's (core/src/frame/line_passes.cpp); this file holds GL only.
#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "backend_gl_impl.h"
#include "sf/style/line_textures.h"

namespace sf::gl {

namespace {
constexpr std::uint32_t kRestart = 0xffffffffu;
constexpr int kTextureLength = 256, kTextureAcross = 32;

// Priority-buffer capsules are drawn from lines::IdCapsule as instance data (a.xy b.xy, ra rb, id).
static_assert(sizeof(lines::IdCapsule) == 28 && offsetof(lines::IdCapsule, ra) == 16 && offsetof(lines::IdCapsule, id) == 24);
struct StrokeVertex {
  glm::vec2 px;
  glm::vec4 shape;  // across, half width, cap, arc
  glm::vec2 look;   // alpha, texture mix
};

frame::IdBuffer readIds(const Framebuffer& fb) {
  frame::IdBuffer out;
  out.ids.create(fb.height(), fb.width(), CV_32SC1);
  out.bottomUp = true;
  glNamedFramebufferReadBuffer(fb.id(), GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, fb.width(), fb.height(), GL_RED_INTEGER, GL_UNSIGNED_INT, out.ids.data);
  return out;
}
}  // namespace

Status BackendGL::initLines() {
  SF_ASSIGN(Program fill, Program::build("scene.vert", "item_fill.frag"));
  SF_ASSIGN(Program pri, Program::build("priority_segment.vert", "priority_segment.frag"));
  SF_ASSIGN(Program stroke, Program::build("line_stroke.vert", "line_stroke.frag"));
  itemFill_ = std::make_unique<Program>(std::move(fill));
  priority_ = std::make_unique<Program>(std::move(pri));
  stroke_ = std::make_unique<Program>(std::move(stroke));
  unsigned* bufs[] = {&priVbo_, &strokeVbo_, &strokeIbo_};
  for (unsigned* b : bufs) glCreateBuffers(1, b);

  // Priority segments: one instance each.
  glCreateVertexArrays(1, &priVao_);
  glVertexArrayVertexBuffer(priVao_, 0, priVbo_, 0, sizeof(lines::IdCapsule));
  glVertexArrayBindingDivisor(priVao_, 0, 1);
  glEnableVertexArrayAttrib(priVao_, 0);
  glVertexArrayAttribFormat(priVao_, 0, 4, GL_FLOAT, GL_FALSE, offsetof(lines::IdCapsule, a));
  glEnableVertexArrayAttrib(priVao_, 1);
  glVertexArrayAttribFormat(priVao_, 1, 2, GL_FLOAT, GL_FALSE, offsetof(lines::IdCapsule, ra));
  glEnableVertexArrayAttrib(priVao_, 2);
  glVertexArrayAttribIFormat(priVao_, 2, 1, GL_UNSIGNED_INT, offsetof(lines::IdCapsule, id));
  for (GLuint a = 0; a < 3; ++a) glVertexArrayAttribBinding(priVao_, a, 0);

  // Strokes.
  glCreateVertexArrays(1, &strokeVao_);
  glVertexArrayVertexBuffer(strokeVao_, 0, strokeVbo_, 0, sizeof(StrokeVertex));
  glVertexArrayElementBuffer(strokeVao_, strokeIbo_);
  glEnableVertexArrayAttrib(strokeVao_, 0);
  glVertexArrayAttribFormat(strokeVao_, 0, 2, GL_FLOAT, GL_FALSE, offsetof(StrokeVertex, px));
  glEnableVertexArrayAttrib(strokeVao_, 1);
  glVertexArrayAttribFormat(strokeVao_, 1, 4, GL_FLOAT, GL_FALSE, offsetof(StrokeVertex, shape));
  glEnableVertexArrayAttrib(strokeVao_, 2);
  glVertexArrayAttribFormat(strokeVao_, 2, 2, GL_FLOAT, GL_FALSE, offsetof(StrokeVertex, look));
  for (GLuint a = 0; a < 3; ++a) glVertexArrayAttribBinding(strokeVao_, a, 0);
  return okStatus();
}

unsigned BackendGL::textureArray() {
  if (texArray_) return texArray_;
  const auto& names = style::lineTextureNames();
  const int layers = static_cast<int>(names.size());
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texArray_);
  int levels = 1;
  for (int d = kTextureLength; d > 1; d /= 2) ++levels;
  glTextureStorage3D(texArray_, levels, GL_R8, kTextureLength, kTextureAcross, layers);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int l = 0; l < layers; ++l) {
    cv::Mat t = style::makeLineTexture(static_cast<style::LineTexture>(l), kTextureLength, kTextureAcross);
    glTextureSubImage3D(texArray_, 0, 0, 0, l, kTextureLength, kTextureAcross, 1, GL_RED, GL_UNSIGNED_BYTE, t.data);
  }
  glGenerateTextureMipmap(texArray_);
  glTextureParameteri(texArray_, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(texArray_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texArray_, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(texArray_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texArray_;
}

void BackendGL::ensureLineTargets(int W, int H) {
  if (depthFbo_ && depthFbo_->width() == W && depthFbo_->height() == H) return;
  depthFbo_ = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_R32UI}, true, 1);
  priorityFbo_ = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_R32UI}, false, 1);
  strokeFbo_ = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_R8}, false, 1);
}

cv::Mat BackendGL::depth() {
  // The polygons' depth: the colour pass's single-sample depth copied, or the polygons drawn
  // with the same offset; read back for the line samples' depth test (in core).
  const int W = view_.width, H = view_.height;
  ensureLineTargets(W, H);
  const GLuint zeroU[4] = {0, 0, 0, 0};
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_MULTISAMPLE);
  depthFbo_->bind();
  glClearNamedFramebufferuiv(depthFbo_->id(), GL_COLOR, 0, zeroU);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  if (const unsigned geometry = singleSampleGeometry()) {
    glBlitNamedFramebuffer(geometry, depthFbo_->id(), 0, 0, W, H, 0, 0, W, H, GL_DEPTH_BUFFER_BIT,
                           GL_NEAREST);
  } else {
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.f, 1.f);
    itemFill_->set("uViewProj", view_.viewProjection());
    itemFill_->use();
    if (!gpu_) gpu_ = std::make_unique<GpuScene>(*scene_, /*withFlat=*/true);
    gpu_->draw([](int) {});
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  cv::Mat d(H, W, CV_32F);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, depthFbo_->id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, d.data);
  cv::flip(d, d, 0);
  glDisable(GL_DEPTH_TEST);
  return d;
}

frame::IdBuffer BackendGL::drawPriorityBuffer(std::span<const lines::IdCapsule> segs) {
  const int W = view_.width, H = view_.height;
  ensureLineTargets(W, H);
  const GLuint zeroU[4] = {0, 0, 0, 0};
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  priorityFbo_->bind();
  glClearNamedFramebufferuiv(priorityFbo_->id(), GL_COLOR, 0, zeroU);
  if (!segs.empty()) {
    upload(priVbo_, segs.data(), segs.size() * sizeof(lines::IdCapsule));
    priority_->set("uSize", glm::vec2(static_cast<float>(W), static_cast<float>(H)));
    priority_->use();
    glBindVertexArray(priVao_);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(segs.size()));
  }
  return readIds(*priorityFbo_);
}

cv::Mat BackendGL::drawStrokes(const frame::Strokes& s) {
  const int W = view_.width, H = view_.height;
  ensureLineTargets(W, H);
  // Each point a pair of vertices, a cap pair at each end, strokes joined by primitive restart.
  std::vector<StrokeVertex> verts;
  std::vector<std::uint32_t> idx;
  const std::size_t R = s.start.empty() ? 0 : s.start.size() - 1;
  verts.reserve(2 * s.points.size() + 4 * R);
  idx.reserve(2 * s.points.size() + 5 * R);
  for (std::size_t k = 0; k < R; ++k) {
    const lines::StrokePoint* pts = s.points.data() + s.start[k];
    const std::size_t n = s.start[k + 1] - s.start[k];
    auto push = [&](glm::vec2 at, float across, float hw, float cap, float arc, float alpha, float mix) {
      idx.push_back(static_cast<std::uint32_t>(verts.size()));
      verts.push_back({at, glm::vec4(across, hw, cap, arc), glm::vec2(alpha, mix)});
    };
    for (std::size_t i = 0; i < n; ++i) {
      const lines::StrokePoint& q = pts[i];
      const float hw = q.halfWidth;
      // Geometry covers the anti-aliased fringe: coverage reaches zero half a pixel past the edge.
      const float ext = std::max(hw, 0.5f) + 0.6f;
      const glm::vec2 dIn = i > 0 ? glm::normalize(q.p - pts[i - 1].p) : glm::normalize(pts[1].p - q.p);
      const glm::vec2 dOut = i + 1 < n ? glm::normalize(pts[i + 1].p - q.p) : dIn;
      glm::vec2 tng = dIn + dOut;
      tng = glm::dot(tng, tng) > 1e-8f ? glm::normalize(tng) : dOut;
      const glm::vec2 nrm(-tng.y, tng.x);
      // Miter: the offset vertex keeps distance `ext` from both neighbouring segments.
      const float cosHalf = std::max(0.5f, std::abs(glm::dot(nrm, glm::vec2(-dOut.y, dOut.x))));
      if (i == 0) {  // start cap
        const glm::vec2 c = q.p - dOut * ext, cn(-dOut.y, dOut.x);
        push(c - cn * ext, -ext, hw, ext, q.arcPx - ext, q.alpha, q.textureMix);
        push(c + cn * ext, ext, hw, ext, q.arcPx - ext, q.alpha, q.textureMix);
      }
      const glm::vec2 miterN = nrm / cosHalf;
      push(q.p - miterN * ext, -ext, hw, 0.f, q.arcPx, q.alpha, q.textureMix);
      push(q.p + miterN * ext, ext, hw, 0.f, q.arcPx, q.alpha, q.textureMix);
      if (i + 1 == n) {  // end cap
        const glm::vec2 c = q.p + dIn * ext, cn(-dIn.y, dIn.x);
        push(c - cn * ext, -ext, hw, ext, q.arcPx + ext, q.alpha, q.textureMix);
        push(c + cn * ext, ext, hw, ext, q.arcPx + ext, q.alpha, q.textureMix);
      }
    }
    idx.push_back(kRestart);
  }
  strokeFbo_->bind();
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(strokeFbo_->id(), GL_COLOR, 0, zero);
  if (!idx.empty()) {
    upload(strokeVbo_, verts.data(), verts.size() * sizeof(StrokeVertex));
    upload(strokeIbo_, idx.data(), idx.size() * 4);
    stroke_->set("uSize", glm::vec2(static_cast<float>(W), static_cast<float>(H)));
    stroke_->set("uLayerStrong", static_cast<float>(s.strongTexture));
    stroke_->set("uLayerWeak", static_cast<float>(s.weakTexture));
    stroke_->set("uPeriodPx", s.periodPx);
    stroke_->set("uTexels", glm::vec2(static_cast<float>(kTextureLength), static_cast<float>(kTextureAcross)));
    stroke_->set("uTextures", 0);
    glBindTextureUnit(0, textureArray());
    stroke_->use();
    glEnable(GL_BLEND);
    glBlendEquation(GL_MAX);
    glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glBindVertexArray(strokeVao_);
    glDrawElements(GL_TRIANGLE_STRIP, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
  }
  cv::Mat coverage(H, W, CV_8UC1);
  glNamedFramebufferReadBuffer(strokeFbo_->id(), GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, strokeFbo_->id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, W, H, GL_RED, GL_UNSIGNED_BYTE, coverage.data);
  cv::flip(coverage, coverage, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
  return coverage;
}

}  // namespace sf::gl
