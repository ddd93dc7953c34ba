// The live renderer (sf/frame/renderer.h) redoes only what a change invalidates — counted, not
// timed — and its frame equals a fresh render with the same settings (Cole et al. 2006, §4: "when
// only parameters such as the degree of focus are adjusted, the application refreshes at video
// rates"). Every parameter takes effect on a live renderer. CPU backend: no GL needed.
#include <gtest/gtest.h>

#include "sf/base/paths.h"
#include "sf/focus/focus.h"
#include "sf/frame/renderer.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/style/style.h"
#include "test_support.h"

using namespace sf;

namespace {

constexpr int kW = 320, kH = 180;

using test::house;

frame::FrameSpec specFor(const style::Style& st, const focus::Focus& f) {
  frame::FrameSpec spec;
  spec.width = kW;
  spec.height = kH;
  spec.camera = scene::frameBounds(house().bounds, static_cast<float>(kW) / kH);
  spec.style = st;
  spec.focus = *focus::makeFocusFrame(f, house(), spec.camera, kW, kH);
  return spec;
}

focus::Focus pointFocus(float u) {
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  f.point2d = {u, 0.5f};
  return f;
}

style::Style inkWash() {
  auto st = style::resolveStyle("ink-wash");
  EXPECT_TRUE(st.ok());
  return st.ok() ? *st : style::Style{};
}

// A live renderer with its first frame drawn, the feature lines extracted once.
struct Live {
  frame::Renderer r{frame::makeCpuBackend()};
  Live(const frame::FrameSpec& spec) {
    r.setScene(house());
    EXPECT_TRUE(r.render(spec).ok());
  }
};

// A renderer that has drawn nothing: the same scene and feature lines, its first frame.
cv::Mat freshImage(const frame::Renderer& like, const frame::FrameSpec& spec) {
  frame::Renderer fresh(frame::makeCpuBackend());
  fresh.setScene(house());
  fresh.setFeatureLines(like.featureLines());
  auto f = fresh.render(spec);
  EXPECT_TRUE(f.ok());
  return f.ok() ? f->image : cv::Mat();
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// Another valid value of a parameter, within its range and choices.
nlohmann::json otherValue(const ParamInfo& p, const nlohmann::json& now) {
  switch (p.type) {
    case ParamType::Bool: return !now.get<bool>();
    case ParamType::Colour: return nlohmann::json::array({0.2, 0.5, 0.8}) == now ? nlohmann::json::array({0.9, 0.1, 0.3})
                                                                                 : nlohmann::json::array({0.2, 0.5, 0.8});
    case ParamType::String:
    case ParamType::Enum:
      for (const auto& c : p.choices)
        if (c != now.get<std::string>()) return c;
      return now;
    case ParamType::Int: {
      const int mid = static_cast<int>((p.lo + p.hi) / 2);
      return mid != now.get<int>() ? mid : mid + 1;
    }
    case ParamType::Float:
    default: {
      const double v = p.lo + 0.37 * (p.hi - p.lo);
      return std::abs(v - now.get<double>()) > 1e-6 ? v : p.lo + 0.61 * (p.hi - p.lo);
    }
  }
}

struct Counts {
  long samplings, lineVisibilityTests, extractions, visibility, colourShades, emphasisShades;
  static Counts of(frame::Renderer& r) {
    const auto& w = r.work();
    const auto& b = r.backend().counts();
    return {w.lineSamplings, w.lineVisibilityTests, w.featureLineExtractions, b.visibilityPasses, b.colourShades, b.emphasisShades};
  }
};

}  // namespace

TEST(LiveRenderer, AFocusMovedWithTheCameraFixedRedoesOnlyEmphasisAndWhatFollows) {
  const style::Style st = inkWash();
  Live live(specFor(st, pointFocus(0.3f)));
  for (float u : {0.7f, 0.5f, 0.2f}) {
    const frame::FrameSpec spec = specFor(st, pointFocus(u));
    const Counts before = Counts::of(live.r);
    auto f = live.r.render(spec);
    ASSERT_TRUE(f.ok());
    const Counts after = Counts::of(live.r);
    EXPECT_EQ(after.samplings, before.samplings) << "the line samples were taken again";
    EXPECT_EQ(after.lineVisibilityTests, before.lineVisibilityTests) << "the line visibility was tested again";
    EXPECT_EQ(after.extractions, before.extractions) << "the feature lines were extracted again";
    EXPECT_EQ(after.visibility, before.visibility) << "the visibility buffer was rasterised again";
    EXPECT_EQ(after.colourShades, before.colourShades) << "the lit colour was shaded again";
    EXPECT_EQ(after.emphasisShades, before.emphasisShades + 1) << "E was not shaded for the new focus";
    EXPECT_TRUE(f->lines.reusedView);
    EXPECT_TRUE(sameImage(f->image, freshImage(live.r, spec))) << "focus at u = " << u << " differs from a fresh render";
  }
}

// Every parameter of the table, changed on a live renderer, redoes what its entry says it
// invalidates and nothing before it — "emphasis only" ones no new samples, item buffer,
// visibility pass or colour shading — and gives the frame a fresh render would.
TEST(LiveRenderer, EveryParameterRedoesWhatItsTableEntrySaysAndNoMore) {
  const style::Style base = inkWash();
  const auto& table = style::styleParams();
  Live live(specFor(base, pointFocus(0.3f)));
  int tried[5] = {};
  for (const auto& e : table.entries()) {
    style::Style st = base;
    const nlohmann::json v = otherValue(e.info, table.get(st, e));
    ASSERT_TRUE(table.set(st, e, v).ok()) << e.info.key << " = " << v.dump();
    const frame::FrameSpec spec = specFor(st, pointFocus(0.3f));
    // From the base frame to this parameter's change.
    ASSERT_TRUE(live.r.render(specFor(base, pointFocus(0.3f))).ok());
    const Counts before = Counts::of(live.r);
    const long recolours = live.r.work().colourRecomputes;
    auto f = live.r.render(spec);
    ASSERT_TRUE(f.ok()) << e.info.key;
    const Counts after = Counts::of(live.r);
    const std::string what = e.info.key + " = " + v.dump() + " (" + invalidatesName(e.info.invalidates) + ")";
    const bool lines = st.linesEnabled;  // lines.enabled = false draws none: nothing to count there
    switch (e.info.invalidates) {
      case Invalidates::Emphasis:
        EXPECT_EQ(after.samplings, before.samplings) << what << ": the line samples were taken again";
        EXPECT_EQ(after.lineVisibilityTests, before.lineVisibilityTests) << what << ": the line visibility was tested again";
        EXPECT_EQ(after.colourShades, before.colourShades) << what << ": the lit colour was shaded again";
        break;
      case Invalidates::Shading:
        EXPECT_EQ(after.samplings, before.samplings) << what << ": the line samples were taken again";
        EXPECT_EQ(after.colourShades, before.colourShades + 1) << what << ": the lit colour was not shaded again";
        break;
      case Invalidates::LineSelection:
        if (lines) {
          EXPECT_EQ(after.samplings, before.samplings + 1) << what << ": the lines were not sampled again";
        }
        EXPECT_EQ(after.colourShades, before.colourShades) << what << ": the lit colour was shaded again";
        break;
      case Invalidates::SceneColours:
        EXPECT_EQ(live.r.work().colourRecomputes, recolours + 1) << what << ": the colours were not derived again";
        EXPECT_EQ(after.samplings, before.samplings) << what << ": the line samples were taken again";
        break;
      case Invalidates::FeatureLines:
        EXPECT_EQ(after.extractions, before.extractions + 1) << what << ": the feature lines were not extracted again";
        // The crease angle also picks the shading normals (shading.normals = auto).
        EXPECT_EQ(after.colourShades, before.colourShades + (st.shading == style::Shading::Auto ? 1 : 0))
            << what << ": the lit colour was shaded again, or not";
        break;
    }
    EXPECT_EQ(after.visibility, before.visibility) << what << ": the visibility buffer was rasterised again";
    if (e.info.invalidates != Invalidates::FeatureLines) {
      EXPECT_EQ(after.extractions, before.extractions) << what << ": the feature lines were extracted again";
    }
    // The frame a fresh renderer draws (its own feature lines where this parameter changes them).
    cv::Mat expect;
    if (e.info.invalidates == Invalidates::FeatureLines) {
      frame::Renderer fresh(frame::makeCpuBackend());
      fresh.setScene(house());
      auto ff = fresh.render(spec);
      ASSERT_TRUE(ff.ok());
      expect = ff->image;
    } else {
      expect = freshImage(live.r, spec);
    }
    EXPECT_TRUE(sameImage(f->image, expect)) << what << ": the live frame differs from a fresh render";
    ++tried[static_cast<int>(e.info.invalidates)];
  }
  EXPECT_GE(tried[static_cast<int>(Invalidates::Emphasis)], 30) << "the table marks too few parameters as emphasis only";
  for (int k = 0; k < 5; ++k) EXPECT_GT(tried[k], 0) << "no parameter of class " << invalidatesName(static_cast<Invalidates>(k));
}

TEST(LiveRenderer, ACameraChangeRedoesTheView) {
  const style::Style st = inkWash();
  frame::FrameSpec spec = specFor(st, pointFocus(0.3f));
  Live live(spec);
  const Counts before = Counts::of(live.r);
  spec.camera.eye += glm::vec3(0.5f, 0.2f, 0.f);
  ASSERT_TRUE(live.r.render(spec).ok());
  const Counts after = Counts::of(live.r);
  EXPECT_EQ(after.samplings, before.samplings + 1);
  EXPECT_EQ(after.lineVisibilityTests, before.lineVisibilityTests + 1);
  EXPECT_GT(after.visibility, before.visibility);
  EXPECT_EQ(after.colourShades, before.colourShades + 1);
  EXPECT_EQ(after.extractions, before.extractions) << "a new view needs no new feature lines";
}

// The parameters that once did nothing on a live renderer now take effect, and redo what they
// must: the crease angle the feature lines, the palette the component colours, the shading
// normals the lit colour (not the visibility buffer).
TEST(LiveRenderer, CreaseAnglePaletteAndShadingNormalsTakeEffect) {
  const style::Style base = inkWash();
  const frame::FrameSpec baseSpec = specFor(base, pointFocus(0.3f));
  struct Case {
    const char* key;
    nlohmann::json value;
  };
  for (const Case& c : {Case{"lines.crease_angle_deg", 70.0}, Case{"colour.palette", "earth"},
                        Case{"shading.normals", "smooth"}}) {
    SCOPED_TRACE(c.key);
    Live live(baseSpec);
    auto first = live.r.render(baseSpec);
    ASSERT_TRUE(first.ok());
    style::Style st = base;
    ASSERT_TRUE(style::styleParams().setFromString(st, c.key, c.value.is_string() ? c.value.get<std::string>() : c.value.dump()).ok());
    const frame::FrameSpec spec = specFor(st, pointFocus(0.3f));
    const Counts before = Counts::of(live.r);
    const long recolours = live.r.work().colourRecomputes;
    auto f = live.r.render(spec);
    ASSERT_TRUE(f.ok());
    const Counts after = Counts::of(live.r);
    EXPECT_FALSE(sameImage(f->image, first->image)) << "changing it on a live renderer changed nothing";
    // The frame a renderer that starts with this style draws (its own feature lines).
    frame::Renderer fresh(frame::makeCpuBackend());
    fresh.setScene(house());
    auto expect = fresh.render(spec);
    ASSERT_TRUE(expect.ok());
    EXPECT_TRUE(sameImage(f->image, expect->image)) << "the live frame differs from a fresh render";
    const std::string key = c.key;
    if (key == "lines.crease_angle_deg") {
      EXPECT_EQ(after.extractions, before.extractions + 1);
      EXPECT_EQ(after.samplings, before.samplings + 1);
      EXPECT_EQ(after.visibility, before.visibility) << "new lines need no new visibility buffer";
    } else if (key == "colour.palette") {
      EXPECT_EQ(live.r.work().colourRecomputes, recolours + 1);
      EXPECT_EQ(after.colourShades, before.colourShades + 1);
      EXPECT_EQ(after.samplings, before.samplings);
      EXPECT_EQ(after.visibility, before.visibility);
    } else {
      EXPECT_EQ(after.colourShades, before.colourShades + 1);
      EXPECT_EQ(after.visibility, before.visibility) << "other normals need no new visibility buffer";
      EXPECT_EQ(after.samplings, before.samplings);
    }
  }
}

// A frame depends on its inputs and the LineHistory passed in, nothing else: two renderers given
// equal histories draw the same frame, whatever each drew before.
TEST(LiveRenderer, AFrameIsAFunctionOfItsInputsAndTheCallersHistory) {
  style::Style st = inkWash();
  st.lineHysteresis = true;
  frame::Renderer a(frame::makeCpuBackend()), b(frame::makeCpuBackend());
  a.setScene(house());
  b.setScene(house());
  frame::LineHistory ha, hb;
  // a draws a sequence (its history evolves); b draws other frames, without history.
  for (float u : {0.1f, 0.3f, 0.5f}) ASSERT_TRUE(a.render(specFor(st, pointFocus(u)), &ha).ok());
  for (float u : {0.9f, 0.8f}) ASSERT_TRUE(b.render(specFor(st, pointFocus(u))).ok());
  ASSERT_FALSE(ha.hysteresis.state.empty());
  hb = ha;
  const frame::FrameSpec next = specFor(st, pointFocus(0.7f));
  auto fa = a.render(next, &ha);
  auto fb = b.render(next, &hb);
  ASSERT_TRUE(fa.ok() && fb.ok());
  EXPECT_TRUE(sameImage(fa->image, fb->image));
  EXPECT_EQ(ha.hysteresis.state, hb.hysteresis.state);
}
