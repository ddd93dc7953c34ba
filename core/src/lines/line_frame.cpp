// Cole et al. 2006, §3.3: one frame of item-buffer visibility, priority buffer (drawn on the
// CPU, lowest priority first) and degree of visibility, per sample.
#include "sf/lines/line_frame.h"

#include <tbb/parallel_for.h>

#include "sf/base/check.h"

namespace sf::lines {

std::vector<float> evaluateEmphasis(const ScreenSamples& s, const EmphasisFn& emphasis) {
  std::vector<float> e(s.size(), 1.f);
  if (!emphasis) return e;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) e[i] = emphasis(s.pixel[i], s.world[i]);
  });
  return e;
}

LineFrame evaluateLineFrame(const ScreenSamples& s, std::span<const float> priority,
                            const IdImageView& item, const EmphasisFn& emphasis,
                            const WidthFn& priorityWidth, const LineFrameOptions& opt,
                            cv::Mat* priorityBufferOut) {
  SF_CHECK_EQ(priority.size(), s.pathCount());
  LineFrame f;
  f.emphasis = evaluateEmphasis(s, emphasis);
  f.priorityWidthPx.resize(s.size(), 1.f);
  for (std::size_t i = 0; i < s.size(); ++i)
    f.priorityWidthPx[i] = priorityWidth ? priorityWidth(f.emphasis[i]) : 1.f;
  f.visible = testItemBuffer(s, item, opt.item);
  f.drawOrder = drawOrderLowToHigh(priority);
  cv::Mat pri(item.height, item.width, CV_32SC1, cv::Scalar(0));
  RasterOptions raster = opt.raster;
  raster.minWidthPx = opt.density.minWidthPx;
  drawPathsIntoIdImage(pri, s, f.priorityWidthPx, f.drawOrder, f.visible, nullptr, raster);
  f.v = degreeOfVisibility(s, f.visible, f.priorityWidthPx, viewOf(pri), opt.density);
  if (opt.filterRadiusSamples > 0) f.v = filterAlongRuns(s, f.v, f.visible, opt.filterRadiusSamples);
  if (priorityBufferOut) *priorityBufferOut = pri;
  return f;
}

}  // namespace sf::lines
