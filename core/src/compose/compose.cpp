// Chen et al., §III eq. 1: C(x) = sum_i W_i S_i / sum_i W_i, with W_i from eq. 8 (slip fixed,
// levels.cpp) and each S_i spatially varying (§V.B, style_eval.cpp): the kernel of style i at x
// scales with W_i(x). Evaluated lazily per tile: only styles (and kernel sizes) whose weight is
// non-zero in a tile are computed there.
#include "sf/compose/compose.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "style_eval.h"

namespace sf::compose {

namespace {

Result<cv::Mat> toBgr8(const cv::Mat& image, const char* what) {
  if (image.empty() || image.rows == 0 || image.cols == 0)
    return Error{std::string(what) + " is empty (zero-sized image)"};
  if (image.depth() != CV_8U)
    return Error{std::string(what) + " must be 8-bit (convert 16-bit or float images first)"};
  if (image.channels() == 3) return image;
  cv::Mat out;
  if (image.channels() == 1) cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4) cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
  else return Error{std::string(what) + " has " + std::to_string(image.channels()) + " channels"};
  return out;
}

Status checkMap(const cv::Mat& m, const cv::Size& size, const char* what) {
  if (m.empty()) return Error{std::string(what) + " is empty"};
  if (m.type() != CV_32F) return Error{std::string(what) + " must be a 1-channel float map"};
  cv::Point bad;
  if (!cv::checkRange(m, true, &bad)) {
    std::ostringstream s;
    s << what << " holds a value that is not a finite number (NaN or infinity) at pixel (" << bad.x << ", "
      << bad.y << ")";
    return Error{s.str()};
  }
  if (m.size() != size) {
    std::ostringstream s;
    s << what << " is " << m.cols << "x" << m.rows << " but the image is " << size.width << "x"
      << size.height << " (sizes must match)";
    return Error{s.str()};
  }
  return okStatus();
}

// Per-pixel kernel-level selection for a weight w in (0, 1]: levels k0 and k0 + 1, fraction f.
inline void levelOf(float w, int K, int& k0, float& f) {
  const float t = w * static_cast<float>(K);
  k0 = static_cast<int>(t);
  if (k0 >= K) {
    k0 = K;
    f = 0.f;
  } else {
    f = t - static_cast<float>(k0);
  }
}

// One style on one tile: the kernel sizes its weights need (level k = kernel scale k / K), or a
// single image for per-pixel styles.
struct StyleLevels {
  bool kernel = false;
  std::vector<cv::Mat> L;  // K + 1 entries, empty where not needed
  int evals = 0;
};

// `weightOf(y, x)` gives the style's weight at a tile pixel.
template <class WeightFn>
StyleLevels prepareLevels(StyleKind kind, const StyleInput& in, const detail::Guides& g,
                          const StyleSettings& s, const cv::Rect& rect, int K, WeightFn weightOf) {
  StyleLevels sl;
  sl.kernel = detail::hasKernel(kind);
  if (!sl.kernel) {
    sl.L.push_back(kind == StyleKind::Original ? in.image(rect)
                                               : detail::evalStyle(kind, in, g, s, rect, 1.f));
    sl.evals = 1;
    return sl;
  }
  if (kind == StyleKind::Bilateral && s.bilateral.passes == 1) {
    // One pass: each pixel filters at its own two levels only (bilateral.cpp); the result is
    // the style's layer S itself, blended like a per-pixel style.
    thread_local cv::Mat w;
    w.create(rect.size(), CV_32F);
    for (int y = 0; y < rect.height; ++y) {
      float* wp = w.ptr<float>(y);
      for (int x = 0; x < rect.width; ++x) wp[x] = weightOf(y, x);
    }
    sl.kernel = false;
    sl.L.emplace_back();
    detail::bilateralVarying(in.image, rect, s.bilateral, K, w, 0, sl.L.back());
    sl.evals = 1;
    return sl;
  }
  std::vector<char> need(static_cast<std::size_t>(K + 1), 0);
  for (int y = 0; y < rect.height; ++y)
    for (int x = 0; x < rect.width; ++x) {
      const float w = weightOf(y, x);
      if (w <= 0.f) continue;
      int k0;
      float f;
      levelOf(w, K, k0, f);
      need[static_cast<std::size_t>(k0)] = 1;
      if (f > 0.f) need[static_cast<std::size_t>(k0 + 1)] = 1;
    }
  sl.L.resize(static_cast<std::size_t>(K + 1));
  for (int k = 0; k <= K; ++k) {
    if (!need[static_cast<std::size_t>(k)]) continue;
    sl.L[static_cast<std::size_t>(k)] =
        detail::evalStyle(kind, in, g, s, rect, static_cast<float>(k) / static_cast<float>(K));
    ++sl.evals;
  }
  return sl;
}

// Row pointers of a style's levels, for the blend loop.
struct LevelRows {
  bool kernel = false;
  const cv::Vec3b* r[17] = {};
};
inline void rowsAt(const StyleLevels& sl, int y, LevelRows& lr) {
  lr.kernel = sl.kernel;
  for (std::size_t k = 0; k < sl.L.size() && k < 17; ++k)
    lr.r[k] = sl.L[k].empty() ? nullptr : sl.L[k].ptr<cv::Vec3b>(y);
}
// acc += w * S(x), S blended between the two kernel levels that bracket w (§V.B).
inline void addSample(const LevelRows& lr, int x, float w, int K, float* acc) {
  if (!lr.kernel) {
    const cv::Vec3b& a = lr.r[0][x];
    acc[0] += w * a[0];
    acc[1] += w * a[1];
    acc[2] += w * a[2];
    return;
  }
  int k0;
  float f;
  levelOf(w, K, k0, f);
  const cv::Vec3b& a = lr.r[k0][x];
  if (f > 0.f) {
    const cv::Vec3b& b = lr.r[k0 + 1][x];
    const float wa = w * (1.f - f), wb = w * f;
    acc[0] += wa * a[0] + wb * b[0];
    acc[1] += wa * a[1] + wb * b[1];
    acc[2] += wa * a[2] + wb * b[2];
  } else {
    acc[0] += w * a[0];
    acc[1] += w * a[1];
    acc[2] += w * a[2];
  }
}

// out = a + f (b - a) per channel, with a = rows[sel[x]][x] and b = rows[sel[x] + 1][x] (a where
// that row is absent, so f must then be 0). Pixels in runs of equal sel share their rows, and
// the loop over a run's bytes vectorises. f = 0 gives a exactly.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void lerpRow(const cv::Vec3b* const* rows, std::size_t nrows, const uchar* sel, const float* frac,
             int w, cv::Vec3b* out) {
  thread_local std::vector<float> f3;
  f3.resize(static_cast<std::size_t>(3 * w));
  for (int x = 0; x < w; ++x)
    f3[static_cast<std::size_t>(3 * x)] = f3[static_cast<std::size_t>(3 * x + 1)] =
        f3[static_cast<std::size_t>(3 * x + 2)] = frac[x];
  uchar* o = reinterpret_cast<uchar*>(out);
  const float* fr = f3.data();
  for (int x0 = 0; x0 < w;) {
    const std::size_t s = sel[x0];
    int x1 = x0 + 1;
    while (x1 < w && sel[x1] == s) ++x1;
    const uchar* a = reinterpret_cast<const uchar*>(rows[s]);
    const uchar* b = s + 1 < nrows && rows[s + 1] ? reinterpret_cast<const uchar*>(rows[s + 1]) : a;
    for (int c = 3 * x0; c < 3 * x1; ++c) {
      const float va = a[c];
      o[c] = static_cast<uchar>(std::min(va + fr[c] * (static_cast<float>(b[c]) - va) + 0.5f, 255.f));
    }
    x0 = x1;
  }
}

// A kernel style's levels blended per pixel into its layer S (§V.B): the two levels that
// bracket the pixel's weight. Pixels of zero weight get any prepared level (they are unused).
template <class WeightFn>
void flattenLevels(StyleLevels& sl, const cv::Size& size, int K, WeightFn weightOf) {
  if (!sl.kernel) return;
  std::size_t any = 0;
  while (any < sl.L.size() && sl.L[any].empty()) ++any;
  if (any == sl.L.size()) return;
  cv::Mat S(size, CV_8UC3);
  thread_local std::vector<uchar> sel;
  thread_local std::vector<float> frac;
  sel.resize(static_cast<std::size_t>(size.width));
  frac.resize(static_cast<std::size_t>(size.width));
  std::vector<const cv::Vec3b*> rows(sl.L.size());
  for (int y = 0; y < size.height; ++y) {
    for (std::size_t k = 0; k < sl.L.size(); ++k)
      rows[k] = sl.L[k].empty() ? nullptr : sl.L[k].ptr<cv::Vec3b>(y);
    for (int x = 0; x < size.width; ++x) {
      const float w = weightOf(y, x);
      int k0 = static_cast<int>(any);
      float f = 0.f;
      if (w > 0.f) levelOf(w, K, k0, f);
      sel[static_cast<std::size_t>(x)] = static_cast<uchar>(k0);
      frac[static_cast<std::size_t>(x)] = f;
    }
    lerpRow(rows.data(), rows.size(), sel.data(), frac.data(), size.width, S.ptr<cv::Vec3b>(y));
  }
  sl.L.assign(1, S);
  sl.kernel = false;
}

// Eq. 8 per pixel of a row (weightPair() inlined): style f = first[x] has weight 1 - t, style
// f + 1 weight t; t = 0 exactly at I = E_f, for I >= E_0 (f = 0) and for I <= E_n-1 (f = n - 1).
// Sets bit i of `full` / `mixed` where style i appears at full / partial weight.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void classifyRow(const float* I, int w, const float* E, const float* invGap, int n, uchar* first,
                 float* tmix, std::uint32_t& full, std::uint32_t& mixed) {
  constexpr int kB = 64;  // pixels per block: the loops over a block's pixels vectorise
  const float e0 = E[0], ig0 = invGap[0], last = E[n - 1];
  std::uint32_t fb = 0, mb = 0;
  for (int x0 = 0; x0 < w; x0 += kB) {
    const int m = std::min(kB, w - x0);
    const float* v = I + x0;
    std::int32_t f[kB];
    float ef[kB], igf[kB];
    for (int x = 0; x < m; ++x) {
      f[x] = 0;
      ef[x] = e0;
      igf[x] = ig0;
    }
    for (int j = 1; j + 1 < n; ++j) {  // the levels E_1 ... E_n-2 at or above I
      const float ej = E[j], igj = invGap[j];
      for (int x = 0; x < m; ++x) {
        const bool above = ej >= v[x];
        f[x] += above ? 1 : 0;
        ef[x] = above ? ej : ef[x];
        igf[x] = above ? igj : igf[x];
      }
    }
    for (int x = 0; x < m; ++x) {
      float t = std::max(0.f, (ef[x] - v[x]) * igf[x]);  // 0 for I >= E_0 and at I = E_f
      std::int32_t fx = f[x];
      // t rounds to 1 just above a level (I = 1e-23 over E = 0): that is style f + 1 alone, and
      // style f, of weight 0 everywhere, must not be marked as needed (its layer stays empty).
      const bool whole = t >= 1.f;
      fx += whole ? 1 : 0;
      t = whole ? 0.f : t;
      if (n > 1 && v[x] < e0 && !(v[x] > last)) {
        fx = n - 1;
        t = 0.f;
      }
      first[x0 + x] = static_cast<uchar>(fx);
      tmix[x0 + x] = t;
      const std::uint32_t bit = 1u << fx;
      fb |= t == 0.f ? bit : 0u;
      mb |= t == 0.f ? 0u : bit | (bit << 1);
    }
  }
  full |= fb;
  mixed |= mb;
}

// compose.monotonic: the chroma factor each style's layer gets on top of its own, so that the
// chroma kept never rises again along the order (most important first): a style after a
// desaturating one inherits the least chroma kept so far (1 = the layer as it is). Lines on
// plain paper take no colour from the image and are left alone.
std::vector<float> inheritedChroma(const std::vector<StyleKind>& styles, const StyleSettings& s) {
  std::vector<float> extra(styles.size(), 1.f);
  if (!s.compose.monotonic) return extra;
  float least = 1.f;
  for (std::size_t i = 0; i < styles.size(); ++i) {
    if (!detail::takesImageColour(styles[i], s)) continue;
    const float own = detail::chromaKept(styles[i], s);
    if (own > least) extra[i] = least / own;
    least = std::min(least, own);
  }
  return extra;
}

// The composite's buffer: the previous call's on this thread when its result has been
// released (only this cache still refers to it), else a fresh one. A 1080p frame's fresh pages
// cost several ms on a VM; a result the caller keeps is never overwritten.
cv::Mat reusableOutput(const cv::Size& size) {
  thread_local cv::Mat cache;
  if (cache.empty() || cache.size() != size || !cache.u || cache.u->refcount != 1)
    cache = cv::Mat(size, CV_8UC3);
  return cache;
}

std::vector<cv::Rect> tilesOf(const cv::Size& size, int tile) {
  std::vector<cv::Rect> r;
  for (int y = 0; y < size.height; y += tile)
    for (int x = 0; x < size.width; x += tile)
      r.emplace_back(x, y, std::min(tile, size.width - x), std::min(tile, size.height - y));
  return r;
}

}  // namespace

cv::Mat weightMap(const cv::Mat& importance, const std::vector<float>& levels, std::size_t i) {
  cv::Mat w(importance.size(), CV_32F);
  for (int y = 0; y < importance.rows; ++y) {
    const float* p = importance.ptr<float>(y);
    float* q = w.ptr<float>(y);
    for (int x = 0; x < importance.cols; ++x) q[x] = hatWeight(p[x], levels, i);
  }
  return w;
}

std::vector<float> levelsOf(const ComposeOptions& options) {
  return options.levels.empty() ? evenLevels(static_cast<int>(options.styles.size())) : options.levels;
}

Result<cv::Mat> compose(const StyleInput& input, const cv::Mat& importance,
                        const ComposeOptions& options, ComposeReport* report) {
  SF_ASSIGN(cv::Mat image, toBgr8(input.image, "the image"));
  SF_TRY(checkMap(importance, image.size(), "the importance map"));
  const std::size_t n = options.styles.size();
  if (n == 0) return Error{"no styles given"};
  std::vector<float> E = levelsOf(options);
  SF_TRY(checkLevels(E, n));
  if (options.tileSizePx < 8) return Error{"tile size must be at least 8 px"};
  if (options.kernelSteps < 1 || options.kernelSteps > 16)
    return Error{"kernel steps must lie in [1, 16]"};

  StyleInput in = input;
  in.image = image;
  bool needLines = std::find(options.styles.begin(), options.styles.end(), StyleKind::Lines) !=
                   options.styles.end();
  SF_ASSIGN(detail::Guides guides, detail::makeGuides(in, options.settings, needLines));

  const std::vector<cv::Rect> tiles = tilesOf(image.size(), options.tileSizePx);
  std::vector<std::atomic<int>> perStyle(n), evals(n);
  cv::Mat out = reusableOutput(image.size());
  const int K = options.kernelSteps;
  if (n > 31) return Error{"at most 31 styles"};
  std::vector<float> invGap(n, 0.f);
  for (std::size_t i = 0; i + 1 < n; ++i) invGap[i] = 1.f / (E[i] - E[i + 1]);
  const std::vector<float> chromaExtra = inheritedChroma(options.styles, options.settings);

  tbb::parallel_for(std::size_t(0), tiles.size(), [&](std::size_t ti) {
    const cv::Rect& r = tiles[ti];
    // Eq. 8 per pixel (weightPair() inlined): style `first` has weight 1 - t, style first + 1
    // has weight t.
    thread_local cv::Mat first, tmix;
    first.create(r.size(), CV_8U);
    tmix.create(r.size(), CV_32F);
    std::vector<char> active(n, 0);
    std::uint32_t onlyFull = 0, mixed = 0;  // bit i: style i at full weight / partial weight
    for (int y = 0; y < r.height; ++y)
      classifyRow(importance.ptr<float>(r.y + y) + r.x, r.width, E.data(), invGap.data(),
                  static_cast<int>(n), first.ptr<uchar>(y), tmix.ptr<float>(y), onlyFull, mixed);
    for (std::size_t i = 0; i < n; ++i) active[i] = ((onlyFull | mixed) >> i) & 1u;
    // A tile that is one style at full weight is that style's full-kernel image.
    if (mixed == 0 && (onlyFull & (onlyFull - 1)) == 0) {
      const auto i = static_cast<std::size_t>(std::countr_zero(onlyFull));
      detail::scaleChroma(detail::evalStyle(options.styles[i], in, guides, options.settings, r, 1.f),
                          chromaExtra[i])
          .copyTo(out(r));
      perStyle[i]++;
      evals[i]++;
      return;
    }
    std::vector<StyleLevels> levels(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!active[i]) continue;
      // The style's weight over the tile, for the kernel styles (per-pixel ones need none).
      thread_local cv::Mat wt;
      if (detail::hasKernel(options.styles[i])) {
        const int si = static_cast<int>(i);
        wt.create(r.size(), CV_32F);
        for (int y = 0; y < r.height; ++y) {
          const uchar* fp = first.ptr<uchar>(y);
          const float* tp = tmix.ptr<float>(y);
          float* wp = wt.ptr<float>(y);
          for (int x = 0; x < r.width; ++x) {
            const int f = fp[x];
            wp[x] = f == si ? 1.f - tp[x] : (f + 1 == si ? tp[x] : 0.f);
          }
        }
      }
      auto weightOf = [&](int y, int x) { return wt.ptr<float>(y)[x]; };
      levels[i] = prepareLevels(options.styles[i], in, guides, options.settings, r, K, weightOf);
      flattenLevels(levels[i], r.size(), K, weightOf);
      if (levels[i].L.empty() || levels[i].L[0].empty())  // no weight anywhere: any layer will do
        levels[i].L.assign(1, detail::evalStyle(options.styles[i], in, guides, options.settings, r, 0.f));
      if (chromaExtra[i] < 1.f) levels[i].L[0] = detail::scaleChroma(levels[i].L[0], chromaExtra[i]);
      perStyle[i]++;
      evals[i] += levels[i].evals;
    }
    // Eq. 1: the hat weights already sum to 1 (K = 1), so C = sum_i W_i S_i, two terms at most:
    // C = S_f + t (S_f+1 - S_f), with each kernel style's levels first blended into its S.
    std::vector<const cv::Vec3b*> rows(n, nullptr);
    for (int y = 0; y < r.height; ++y) {
      for (std::size_t i = 0; i < n; ++i)
        rows[i] = active[i] ? levels[i].L[0].ptr<cv::Vec3b>(y) : nullptr;
      lerpRow(rows.data(), n, first.ptr<uchar>(y), tmix.ptr<float>(y), r.width,
              out.ptr<cv::Vec3b>(r.y + y) + r.x);
    }
  });

  if (report) {
    report->tiles = static_cast<int>(tiles.size());
    report->tilesPerStyle.assign(n, 0);
    report->kernelEvals.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      report->tilesPerStyle[i] = perStyle[i].load();
      report->kernelEvals[i] = evals[i].load();
    }
  }
  return out;
}

Result<cv::Mat> compose(const cv::Mat& image, const cv::Mat& importance,
                        const ComposeOptions& options, ComposeReport* report) {
  StyleInput in;
  in.image = image;
  return compose(in, importance, options, report);
}

Result<cv::Mat> renderStyle(StyleKind kind, const StyleInput& input, const cv::Mat& weight,
                            const StyleSettings& settings, int kernelSteps) {
  SF_ASSIGN(cv::Mat image, toBgr8(input.image, "the image"));
  SF_TRY(checkMap(weight, image.size(), "the weight map"));
  if (kernelSteps < 1 || kernelSteps > 16) return Error{"kernel steps must lie in [1, 16]"};
  StyleInput in = input;
  in.image = image;
  SF_ASSIGN(detail::Guides guides, detail::makeGuides(in, settings, kind == StyleKind::Lines));
  const cv::Rect all(0, 0, image.cols, image.rows);
  // Where the weight is zero the layer shows its zero-kernel self (level 0).
  auto w = [&](int y, int x) { return weight.at<float>(y, x); };
  StyleLevels sl = prepareLevels(kind, in, guides, settings, all, kernelSteps, w);
  if (sl.kernel && sl.L[0].empty())
    sl.L[0] = detail::evalStyle(kind, in, guides, settings, all, 0.f);
  cv::Mat out(image.size(), CV_8UC3);
  LevelRows lr;
  for (int y = 0; y < out.rows; ++y) {
    rowsAt(sl, y, lr);
    auto* op = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      const float wx = w(y, x);
      if (wx <= 0.f) {
        op[x] = lr.r[0][x];
        continue;
      }
      float acc[3] = {0.f, 0.f, 0.f};
      addSample(lr, x, wx, kernelSteps, acc);  // w * S
      op[x] = cv::Vec3b(cv::saturate_cast<uchar>(acc[0] / wx), cv::saturate_cast<uchar>(acc[1] / wx),
                        cv::saturate_cast<uchar>(acc[2] / wx));
    }
  }
  return out;
}

cv::Mat visualizeLevels(const cv::Mat& importance, const std::vector<float>& levels) {
  const std::size_t n = levels.size();
  cv::Mat out(importance.size(), CV_8UC3);
  auto colourOf = [n](std::size_t i) {
    // red (first) through green to blue (last), as in the paper's figures (BGR order)
    const float t = n <= 1 ? 0.f : static_cast<float>(i) / static_cast<float>(n - 1);
    const float r = std::max(0.f, 1.f - 2.f * t), b = std::max(0.f, 2.f * t - 1.f);
    const float g = 1.f - r - b;
    return cv::Vec3f(255.f * b, 255.f * g, 255.f * r);
  };
  for (int y = 0; y < importance.rows; ++y) {
    const float* p = importance.ptr<float>(y);
    auto* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < importance.cols; ++x) {
      WeightPair wp = weightPair(p[x], levels);
      cv::Vec3f c = colourOf(static_cast<std::size_t>(wp.first)) * (1.f - wp.t) +
                    colourOf(static_cast<std::size_t>(wp.second)) * wp.t;
      o[x] = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                       cv::saturate_cast<uchar>(c[2]));
    }
  }
  return out;
}

}  // namespace sf::compose
