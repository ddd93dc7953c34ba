// Chen et al., §V.B: spatially varying styles — colour desaturation in CIE Lab, enhancement by
// unsharp masking, Gaussian smoothing, edge-preserving (bilateral) smoothing, lines by
// difference of Gaussians (with Winnemoller et al.'s XDoG soft threshold as an option), and,
// beyond the paper, colour quantization (Winnemoller et al. 2006's soft lightness bands).
// Each kernel is given a scale in [0, 1]; the composition sets it from the style's weight.
#include "style_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sf/base/srgb.h"

namespace sf::compose::detail {

namespace {

cv::Rect padded(const cv::Rect& r, int pad, const cv::Size& size) {
  cv::Rect p(r.x - pad, r.y - pad, r.width + 2 * pad, r.height + 2 * pad);
  return p & cv::Rect(0, 0, size.width, size.height);
}
cv::Rect inner(const cv::Rect& r, const cv::Rect& pad) {
  return cv::Rect(r.x - pad.x, r.y - pad.y, r.width, r.height);
}

// Full desaturation (a* = b* = 0) keeps L*, which depends on the luminance Y alone: the grey
// of equal Y, from sRGB decode / encode tables (D65, the same primaries as cv::cvtColor's Lab).
cv::Mat greyOfEqualLuminance(const cv::Mat& bgr) {
  static const auto tables = [] {
    struct T {
      float lin[256];
      uchar enc[4097];
    } t{};
    for (int i = 0; i < 256; ++i) t.lin[i] = srgbToLinear(static_cast<std::uint8_t>(i));
    for (int i = 0; i <= 4096; ++i) t.enc[i] = linearToSrgb(static_cast<float>(i) / 4096.f);
    return t;
  }();
  cv::Mat out(bgr.size(), CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* p = bgr.ptr<cv::Vec3b>(y);
    auto* q = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const float Y = 0.072169f * tables.lin[p[x][0]] + 0.715160f * tables.lin[p[x][1]] +
                      0.212671f * tables.lin[p[x][2]];
      const uchar g = tables.enc[static_cast<int>(Y * 4096.f + 0.5f)];
      q[x] = cv::Vec3b(g, g, g);
    }
  }
  return out;
}

cv::Mat desaturate(const cv::Mat& bgr, const DesaturateOptions& o) {
  if (o.amount >= 1.f) return greyOfEqualLuminance(bgr);
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);  // 8-bit: L*255/100, a* + 128, b* + 128
  const float keep = 1.f - o.amount;
  for (int y = 0; y < lab.rows; ++y) {
    auto* p = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < lab.cols; ++x) {
      p[x][1] = cv::saturate_cast<uchar>(128.f + (static_cast<float>(p[x][1]) - 128.f) * keep);
      p[x][2] = cv::saturate_cast<uchar>(128.f + (static_cast<float>(p[x][2]) - 128.f) * keep);
    }
  }
  cv::Mat out;
  cv::cvtColor(lab, out, cv::COLOR_Lab2BGR);
  return out;
}

// Enhance: the unsharp mask on CIE L* alone, L' = L + amount (L - G_sigma * L), so edges gain
// lightness contrast without colour fringes (sharpening R, G and B apart turns a gold edge
// cyan). The new L* is reached by scaling the pixel's linear RGB, which scales X, Y and Z alike:
// a* and b* scale together and the hue is kept exactly (the saturation C*/L* nearly so). Below
// Y = 0.01 (L* ~ 9) the change fades to adding grey, which can lighten black. A pixel is never
// pushed out of gamut: the change stops where the first channel reaches 0 or 1, so the hue
// stays and only the overshoot is cut.
struct LightnessTables {
  static constexpr int kEnc = 16384;  // linear -> sRGB steps
  static constexpr int kL = 4096;     // Y -> L* steps (interpolated)
  float lin[256];
  uchar enc[kEnc + 1];
  float lstar[kL + 2];
};
const LightnessTables& lightnessTables() {
  static const LightnessTables tables = [] {
    LightnessTables t{};
    LightnessTables* p = &t;
    for (int i = 0; i < 256; ++i) p->lin[i] = srgbToLinear(static_cast<std::uint8_t>(i));
    for (int i = 0; i <= LightnessTables::kEnc; ++i)
      p->enc[i] = linearToSrgb(static_cast<float>(i) / static_cast<float>(LightnessTables::kEnc));
    for (int i = 0; i <= LightnessTables::kL + 1; ++i) {
      const double Y = std::min(1.0, static_cast<double>(i) / LightnessTables::kL);
      const double f = Y > 216.0 / 24389.0 ? std::cbrt(Y) : (24389.0 / 27.0 * Y + 16.0) / 116.0;
      p->lstar[i] = static_cast<float>(116.0 * f - 16.0);
    }
    return t;
  }();
  return tables;
}
inline float lstarOfY(const LightnessTables& t, float Y) {
  const float u = std::clamp(Y, 0.f, 1.f) * static_cast<float>(LightnessTables::kL);
  const int i = static_cast<int>(u);
  const float f = u - static_cast<float>(i);
  return t.lstar[i] + f * (t.lstar[i + 1] - t.lstar[i]);
}
inline float yOfLstar(float L) {
  const float fy = (L + 16.f) / 116.f;
  return fy > 6.f / 29.f ? fy * fy * fy : 3.f * (6.f / 29.f) * (6.f / 29.f) * (fy - 4.f / 29.f);
}
inline float luminanceOf(const LightnessTables& t, const cv::Vec3b& p) {
  return 0.072169f * t.lin[p[0]] + 0.715160f * t.lin[p[1]] + 0.212671f * t.lin[p[2]];
}

cv::Mat enhanceLightness(const cv::Mat& bgrPadded, const cv::Rect& ir, float sigma, float amount) {
  const LightnessTables& t = lightnessTables();
  cv::Mat L(bgrPadded.size(), CV_32F), blur;
  for (int y = 0; y < bgrPadded.rows; ++y) {
    const auto* p = bgrPadded.ptr<cv::Vec3b>(y);
    float* l = L.ptr<float>(y);
    for (int x = 0; x < bgrPadded.cols; ++x) l[x] = lstarOfY(t, luminanceOf(t, p[x]));
  }
  cv::GaussianBlur(L, blur, cv::Size(), sigma, sigma, cv::BORDER_REFLECT_101);
  constexpr float kFade = 0.01f;  // below this Y the change fades to adding grey
  cv::Mat out(ir.size(), CV_8UC3);
  for (int y = 0; y < ir.height; ++y) {
    const auto* p = bgrPadded.ptr<cv::Vec3b>(ir.y + y) + ir.x;
    const float* l = L.ptr<float>(ir.y + y) + ir.x;
    const float* b = blur.ptr<float>(ir.y + y) + ir.x;
    auto* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < ir.width; ++x) {
      const float Lt = std::clamp(l[x] + amount * (l[x] - b[x]), 0.f, 100.f);
      const float lin[3] = {t.lin[p[x][0]], t.lin[p[x][1]], t.lin[p[x][2]]};
      const float Y = 0.072169f * lin[0] + 0.715160f * lin[1] + 0.212671f * lin[2];
      float dY = yOfLstar(Lt) - Y;
      if (dY == 0.f) {
        o[x] = p[x];
        continue;
      }
      // lin_c += dY w_c: w_c = lin_c / Y scales the colour (hue kept), w_c = 1 adds grey.
      const float alpha = Y >= kFade ? 1.f : Y / kFade;
      const float invY = Y > 0.f ? alpha / Y : 0.f;
      float w[3];
      for (int c = 0; c < 3; ++c) {
        w[c] = lin[c] * invY + (1.f - alpha);
        if (w[c] <= 0.f) continue;
        dY = dY > 0.f ? std::min(dY, (1.f - lin[c]) / w[c]) : std::max(dY, -lin[c] / w[c]);
      }
      for (int c = 0; c < 3; ++c) {
        const float v = std::clamp(lin[c] + dY * w[c], 0.f, 1.f);
        o[x][c] = t.enc[static_cast<int>(v * static_cast<float>(LightnessTables::kEnc) + 0.5f)];
      }
    }
  }
  return out;
}

// Lines: D = G_s * g - tau G_ks * g (DoG); T = 1 where D >= epsilon, else 0 (hard) or
// 1 + tanh(phi (D - epsilon)) (XDoG). Returns T (CV_32F) over `inner` (a rect within the padded
// guide); with `centre`, also G_s * g of the first channel over `inner` (the tone's luminance).
cv::Mat dogTone(const cv::Mat& guide, const cv::Rect& inner, float sigma, const LinesOptions& o,
                cv::Mat* centre = nullptr) {
  auto ksize = [](float sg) {
    const int r = std::max(1, static_cast<int>(std::ceil(3.f * sg)));
    return cv::Size(2 * r + 1, 2 * r + 1);
  };
  cv::Mat g1, g2;
  cv::GaussianBlur(guide, g1, ksize(sigma), sigma, sigma, cv::BORDER_REFLECT_101);
  cv::GaussianBlur(guide, g2, ksize(sigma * o.k), sigma * o.k, sigma * o.k, cv::BORDER_REFLECT_101);
  if (centre && guide.channels() == 1) *centre = g1(inner);
  cv::Mat T(inner.size(), CV_32F);
  const int ch = guide.channels();
  for (int y = 0; y < inner.height; ++y) {
    const float* a = g1.ptr<float>(inner.y + y) + inner.x * ch;
    const float* b = g2.ptr<float>(inner.y + y) + inner.x * ch;
    float* t = T.ptr<float>(y);
    for (int x = 0; x < inner.width; ++x) {
      float D = a[x * ch] - o.tau * b[x * ch];  // the most line-like channel wins
      for (int c = 1; c < ch; ++c) D = std::min(D, a[x * ch + c] - o.tau * b[x * ch + c]);
      float v = 1.f;
      if (D < o.epsilon) v = o.xdog ? 1.f + std::tanh(o.phi * (D - o.epsilon)) : 0.f;
      t[x] = v;
    }
  }
  return T;
}

// The smallest line fragment kept at centre sigma `sigma`, in px (0 = keep all).
float minFragmentPx(const LinesOptions& o, float sigma) { return o.minFragment * sigma * sigma; }
// A speck is a fragment of fewer than minFragmentPx() pixels that also spans fewer than this
// many pixels in x and in y (a longer thin fragment is a line, kept); the tile is widened by it,
// so a speck reaching into the tile is seen whole and the verdict is the whole image's.
int fragmentPadPx(const LinesOptions& o, float sigma) {
  const float a = minFragmentPx(o, sigma);
  return a > 1.f ? 2 * static_cast<int>(std::ceil(std::sqrt(a))) : 0;
}

// Drops the specks (8-connected pixels of T < 0.5, fewer than `minArea` pixels and spanning
// fewer than `maxSpan` in x and y): they become paper (T = 1). A fragment touching an edge of T
// that is not an edge of the image (`imageEdge`: left, top, right, bottom) spans at least the
// tile's widening (fragmentPadPx) and is kept, as the whole image would keep it.
// The components are those of cv::connectedComponentsWithStats (8-connected), found over runs
// of line pixels with a union-find: lines are sparse, so this costs the runs, not the pixels,
// and needs no label image (the labelling was most of the lines style's time).
void dropSmallFragments(cv::Mat& T, float minArea, int maxSpan, const bool imageEdge[4]) {
  if (minArea <= 1.f) return;
  struct Run {
    int y, x0, x1;  // pixels [x0, x1) of row y
  };
  struct Box {
    int area, x0, y0, x1, y1;  // x1, y1: one past the last
  };
  // Reused between calls on this thread.
  thread_local std::vector<Run> runs;
  thread_local std::vector<int> parent;
  thread_local std::vector<Box> box;
  runs.clear();
  parent.clear();
  auto find = [](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      const int g = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      parent[static_cast<std::size_t>(i)] = g;
      i = g;
    }
    return i;
  };
  std::size_t prevBegin = 0, prevEnd = 0;  // the previous row's runs
  thread_local cv::Mat mask;
  cv::compare(T, 0.5, mask, cv::CMP_LT);  // vectorised; the scan below skips 8 paper pixels a step
  for (int y = 0; y < T.rows; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    const std::size_t begin = runs.size();
    std::size_t p = prevBegin;
    for (int x = 0;;) {
      for (std::uint64_t word = 0; x + 8 <= T.cols; x += 8) {
        std::memcpy(&word, m + x, 8);
        if (word) break;
      }
      while (x < T.cols && !m[x]) ++x;
      if (x >= T.cols) break;
      const int x0 = x;
      while (x < T.cols && m[x]) ++x;
      const int id = static_cast<int>(runs.size());
      runs.push_back({y, x0, x});
      parent.push_back(id);
      // 8-connected to the runs above that reach [x0 - 1, x]: p.x0 <= x and p.x1 >= x0.
      while (p < prevEnd && runs[p].x1 < x0) ++p;
      for (std::size_t q = p; q < prevEnd && runs[q].x0 <= x; ++q) {
        const int a = find(static_cast<int>(q)), b = find(id);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
    prevBegin = begin;
    prevEnd = runs.size();
  }
  if (runs.empty()) return;
  box.assign(runs.size(), Box{0, T.cols, T.rows, 0, 0});
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    Box& b = box[static_cast<std::size_t>(find(static_cast<int>(i)))];
    b.area += r.x1 - r.x0;
    b.x0 = std::min(b.x0, r.x0);
    b.x1 = std::max(b.x1, r.x1);
    b.y0 = std::min(b.y0, r.y);
    b.y1 = std::max(b.y1, r.y + 1);
  }
  auto drop = [&](const Box& b) {
    if (static_cast<float>(b.area) >= minArea) return false;
    if (b.x1 - b.x0 >= maxSpan || b.y1 - b.y0 >= maxSpan) return false;
    return !((b.x0 == 0 && !imageEdge[0]) || (b.y0 == 0 && !imageEdge[1]) || (b.x1 == T.cols && !imageEdge[2]) ||
             (b.y1 == T.rows && !imageEdge[3]));
  };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    if (!drop(box[static_cast<std::size_t>(find(static_cast<int>(i)))])) continue;
    float* t = T.ptr<float>(r.y);
    std::fill(t + r.x0, t + r.x1, 1.f);
  }
}

// The lines' background: paper, washed with the tone (paper * ((1 - tone) + tone * L), so
// the picture's tonal structure stays and a blend with a neighbouring style never inverts its
// luminance), then mixed towards the image by paper_mix; ink over it where T < 1. T and `lum`
// (CV_32F over rect) may be empty: no lines, plain paper.
cv::Mat inkOverTone(const StyleInput& in, const cv::Mat& T, const cv::Mat& lum, const LinesOptions& o,
                    const cv::Rect& rect) {
  const cv::Vec3f ink(o.ink.b * 255.f, o.ink.g * 255.f, o.ink.r * 255.f);
  const cv::Vec3f paper(o.paper.b * 255.f, o.paper.g * 255.f, o.paper.r * 255.f);
  cv::Mat out(rect.size(), CV_8UC3);
  if (o.paperMix <= 0.f) {  // ink over (washed) paper: tables over the tone and the luminance
    cv::Vec3b lut[257];
    for (int i = 0; i <= 256; ++i) {
      const float tone = static_cast<float>(i) / 256.f;
      for (int c = 0; c < 3; ++c) lut[i][c] = cv::saturate_cast<uchar>(ink[c] + tone * (paper[c] - ink[c]));
    }
    cv::Vec3f wash[257];
    cv::Vec3b wash8[257];  // the wash itself, where T = 1 (no line: most pixels)
    for (int i = 0; i <= 256; ++i) {
      wash[i] = paper * (1.f - o.tone + o.tone * static_cast<float>(i) / 256.f);
      for (int c = 0; c < 3; ++c) wash8[i][c] = cv::saturate_cast<uchar>(wash[i][c]);
    }
    for (int y = 0; y < rect.height; ++y) {
      const float* t = T.empty() ? nullptr : T.ptr<float>(y);
      const float* l = lum.empty() ? nullptr : lum.ptr<float>(y);
      auto* d = out.ptr<cv::Vec3b>(y);
      if (!l) {
        for (int x = 0; x < rect.width; ++x) d[x] = t ? lut[static_cast<int>(t[x] * 256.f + 0.5f)] : lut[256];
        continue;
      }
      for (int x = 0; x < rect.width; ++x) {
        const float tv = t ? t[x] : 1.f;
        const int li = std::clamp(static_cast<int>(l[x] * 256.f + 0.5f), 0, 256);
        if (tv >= 1.f) {
          d[x] = wash8[li];
          continue;
        }
        const cv::Vec3f& bg = wash[li];
        d[x] = cv::Vec3b(cv::saturate_cast<uchar>(ink[0] + tv * (bg[0] - ink[0])),
                         cv::saturate_cast<uchar>(ink[1] + tv * (bg[1] - ink[1])),
                         cv::saturate_cast<uchar>(ink[2] + tv * (bg[2] - ink[2])));
      }
    }
    return out;
  }
  for (int y = 0; y < rect.height; ++y) {
    const auto* src = in.image.ptr<cv::Vec3b>(rect.y + y) + rect.x;
    const float* t = T.empty() ? nullptr : T.ptr<float>(y);
    const float* l = lum.empty() ? nullptr : lum.ptr<float>(y);
    auto* d = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < rect.width; ++x) {
      const float tone = t ? t[x] : 1.f;
      cv::Vec3f bg = l ? paper * (1.f - o.tone + o.tone * l[x]) : paper;
      for (int c = 0; c < 3; ++c) bg[c] += o.paperMix * (static_cast<float>(src[x][c]) - bg[c]);
      d[x] = cv::Vec3b(cv::saturate_cast<uchar>(ink[0] + tone * (bg[0] - ink[0])),
                       cv::saturate_cast<uchar>(ink[1] + tone * (bg[1] - ink[1])),
                       cv::saturate_cast<uchar>(ink[2] + tone * (bg[2] - ink[2])));
    }
  }
  return out;
}

cv::Mat lines(const StyleInput& in, const Guides& g, const LinesOptions& o, const cv::Rect& rect,
              const cv::Rect& pr, float scale) {
  const float sigma = scale * o.sigmaPx;
  cv::Mat T, lum;  // the line tone and the luminance under it, over rect
  if (sigma >= 0.25f) {
    // The DoG is evaluated over rect widened by the fragment filter's reach.
    const cv::Rect fr = padded(rect, fragmentPadPx(o, sigma), in.image.size());
    const cv::Rect ir = inner(fr, pr);
    const cv::Rect inF(rect.x - fr.x, rect.y - fr.y, rect.width, rect.height);
    const bool useGeometry = o.source != "image" && !g.geometry.empty();
    const bool useImage = o.source != "geometry" || g.geometry.empty();
    cv::Mat centre;
    if (useImage) T = dogTone(g.grey(pr).clone(), ir, sigma, o, o.tone > 0.f ? &centre : nullptr);
    if (useGeometry) {
      cv::Mat Tg = dogTone(g.geometry(pr).clone(), ir, sigma, o);
      if (T.empty()) T = Tg;
      else cv::min(T, Tg, T);
    }
    const bool imageEdge[4] = {fr.x == 0, fr.y == 0, fr.x + fr.width == in.image.cols,
                               fr.y + fr.height == in.image.rows};
    dropSmallFragments(T, minFragmentPx(o, sigma), fragmentPadPx(o, sigma), imageEdge);
    T = T(inF);
    if (o.tone > 0.f) {
      if (centre.empty()) {
        cv::GaussianBlur(g.grey(pr), centre, cv::Size(), sigma, sigma, cv::BORDER_REFLECT_101);
        lum = centre(inner(rect, pr));
      } else {
        lum = centre(inF);
      }
    }
  } else if (o.tone > 0.f) {
    lum = g.grey(rect);
  }
  return inkOverTone(in, T, lum, o, rect);
}

cv::Mat quantize(const cv::Mat& bgrPadded, const cv::Rect& ir, const QuantizeOptions& o,
                 float scale) {
  cv::Mat lab;
  cv::cvtColor(bgrPadded, lab, cv::COLOR_BGR2Lab);
  cv::Mat L;
  cv::extractChannel(lab, L, 0);
  L.convertTo(L, CV_32F, 100.0 / 255.0);
  const float sigma = scale * o.sigmaPx;
  if (sigma >= 0.25f) cv::GaussianBlur(L, L, cv::Size(), sigma, sigma, cv::BORDER_REFLECT_101);
  cv::Mat labIn = lab(ir).clone();
  cv::Mat Li = L(ir);
  const float dq = 100.f / static_cast<float>(o.levels - 1);
  for (int y = 0; y < labIn.rows; ++y) {
    auto* p = labIn.ptr<cv::Vec3b>(y);
    const float* l = Li.ptr<float>(y);
    for (int x = 0; x < labIn.cols; ++x) {
      const float qn = dq * std::floor(l[x] / dq + 0.5f);
      const float q = qn + 0.5f * dq * std::tanh(o.sharpness * (l[x] - qn) / dq);
      p[x][0] = cv::saturate_cast<uchar>(q * 2.55f);
    }
  }
  cv::Mat out;
  cv::cvtColor(labIn, out, cv::COLOR_Lab2BGR);
  return out;
}

}  // namespace

Result<Guides> makeGuides(const StyleInput& in, const StyleSettings& s, bool needLines) {
  Guides g;
  if (!needLines) return g;
  // Reused between calls on this thread (fresh pages of a 1080p frame cost more than the
  // conversion); a buffer still shared with an earlier result's guides is not reused.
  thread_local cv::Mat grey8, greyF;
  if (greyF.u && greyF.u->refcount > 1) greyF = cv::Mat();
  cv::cvtColor(in.image, grey8, cv::COLOR_BGR2GRAY);
  grey8.convertTo(greyF, CV_32F, 1.0 / 255.0);
  g.grey = greyF;
  if (s.lines.source == "image" || (in.normals.empty() && in.depth.empty())) return g;
  const cv::Size size = in.image.size();
  std::vector<cv::Mat> ch;
  if (!in.normals.empty()) {
    if (in.normals.size() != size || in.normals.channels() != 3)
      return Error{"the normal layer must be a 3-channel image of the colour image's size"};
    cv::Mat n;
    if (in.normals.depth() == CV_8U) in.normals.convertTo(n, CV_32F, 1.0 / 255.0);
    else in.normals.convertTo(n, CV_32F, 0.5, 0.5);  // [-1, 1] -> [0, 1]
    cv::split(n, ch);
  }
  if (!in.depth.empty()) {
    if (in.depth.size() != size || in.depth.channels() != 1)
      return Error{"the depth layer must be a 1-channel image of the colour image's size"};
    cv::Mat d;
    in.depth.convertTo(d, CV_32F);
    cv::Mat finite = (d == d);  // not NaN
    double lo = 0, hi = 1;
    cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, finite);
    d = (d - lo) / std::max(hi - lo, 1e-12);
    cv::patchNaNs(d, 1.0);
    ch.push_back(d);
  }
  while (ch.size() < 4) ch.push_back(ch.back());
  cv::merge(ch, g.geometry);
  return g;
}

float chromaKept(StyleKind k, const StyleSettings& s) {
  return k == StyleKind::Desaturate ? std::clamp(1.f - s.desaturate.amount, 0.f, 1.f) : 1.f;
}

bool takesImageColour(StyleKind k, const StyleSettings& s) {
  return k != StyleKind::Lines || s.lines.paperMix > 0.f;
}

cv::Mat scaleChroma(const cv::Mat& bgr, float keep) {
  if (keep >= 1.f) return bgr;
  DesaturateOptions o;
  o.amount = 1.f - std::max(keep, 0.f);
  return desaturate(bgr, o);
}

bool hasKernel(StyleKind k) { return k != StyleKind::Original && k != StyleKind::Desaturate; }

int paddingPx(StyleKind k, const StyleSettings& s) {
  switch (k) {
    case StyleKind::Original:
    case StyleKind::Desaturate: return 0;
    case StyleKind::Enhance: return static_cast<int>(std::ceil(4.f * s.enhance.sigmaPx)) + 1;
    case StyleKind::Smooth: return static_cast<int>(std::ceil(4.f * s.smooth.sigmaPx)) + 1;
    case StyleKind::Bilateral: return s.bilateral.passes * (s.bilateral.diameterPx / 2 + 1);
    case StyleKind::Lines:
      return static_cast<int>(std::ceil(3.f * s.lines.k * s.lines.sigmaPx)) + 1 +
             fragmentPadPx(s.lines, s.lines.sigmaPx);
    case StyleKind::Quantize: return static_cast<int>(std::ceil(4.f * s.quantize.sigmaPx)) + 1;
  }
  return 0;
}

cv::Mat evalStyle(StyleKind k, const StyleInput& in, const Guides& g, const StyleSettings& s,
                  const cv::Rect& rect, float scale) {
  const cv::Mat& img = in.image;
  const cv::Rect pr = padded(rect, paddingPx(k, s), img.size());
  const cv::Rect ir = inner(rect, pr);
  switch (k) {
    case StyleKind::Original: return img(rect).clone();
    case StyleKind::Desaturate:
      if (s.desaturate.amount == 0.f) return img(rect).clone();
      return desaturate(img(rect), s.desaturate);
    case StyleKind::Enhance: {
      const float sigma = scale * s.enhance.sigmaPx;
      if (sigma < 0.25f || s.enhance.amount == 0.f) return img(rect).clone();
      return enhanceLightness(img(pr), ir, sigma, s.enhance.amount);
    }
    case StyleKind::Smooth: {
      const float sigma = scale * s.smooth.sigmaPx;
      if (sigma < 0.25f) return img(rect).clone();
      cv::Mat blur;
      cv::GaussianBlur(img(pr).clone(), blur, cv::Size(), sigma, sigma, cv::BORDER_REFLECT_101);
      return blur(ir).clone();
    }
    case StyleKind::Bilateral: {
      const int d = static_cast<int>(std::lround(scale * static_cast<float>(s.bilateral.diameterPx)));
      if (d < 3) return img(rect).clone();
      if (s.bilateral.passes == 1) {
        cv::Mat out;
        bilateralVarying(img, rect, s.bilateral, 1, cv::Mat(), d, out);
        return out;
      }
      cv::Mat cur = img(pr).clone(), next;
      for (int p = 0; p < s.bilateral.passes; ++p) {
        cv::bilateralFilter(cur, next, d, s.bilateral.sigmaColor, d / 2.0, cv::BORDER_REFLECT_101);
        std::swap(cur, next);
      }
      return cur(ir).clone();
    }
    case StyleKind::Lines: return lines(in, g, s.lines, rect, pr, scale);
    case StyleKind::Quantize: return quantize(img(pr), ir, s.quantize, scale);
  }
  return img(rect).clone();
}

}  // namespace sf::compose::detail
