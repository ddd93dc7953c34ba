// --focus specs: every number finite and in range, and the message says what was wrong.
#include <gtest/gtest.h>

#include "sf/focus/focus.h"

using namespace sf;

namespace {
std::string errorOf(const std::string& spec) {
  auto f = focus::parseFocus(spec);
  return f.ok() ? std::string("(accepted)") : f.error().message;
}
}  // namespace

TEST(ParseFocus, AcceptsGoodSpecs) {
  EXPECT_TRUE(focus::parseFocus("3d:1,2,3").ok());
  EXPECT_TRUE(focus::parseFocus("plane:0,-1.5,2e3").ok());
  EXPECT_TRUE(focus::parseFocus("2d:0.5,0.25").ok());
  EXPECT_TRUE(focus::parseFocus("segment:door*=1,*=0.2").ok());
}

TEST(ParseFocus, RefusesNonFiniteCoordinates) {
  for (const char* spec : {"3d:nan,0,0", "3d:0,inf,0", "3d:0,0,1e999", "plane:nan,0,0", "plane:-inf,1,2",
                           "3d:1e30,0,0"}) {
    const std::string e = errorOf(spec);
    EXPECT_NE(e.find("finite"), std::string::npos) << spec << ": " << e;
    EXPECT_NE(e.find(spec), std::string::npos) << spec << ": " << e;  // names the option as typed
  }
}

TEST(ParseFocus, Refuses2dNaNAndOutOfRange) {
  EXPECT_NE(errorOf("2d:nan,0.5").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("2d:0.5,inf").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("2d:1.5,0.5").find("[0, 1]"), std::string::npos);
}

TEST(ParseFocus, RefusesSegmentNaN) {
  EXPECT_NE(errorOf("segment:door=nan").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("segment:door=inf").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("segment:door=1,*=nan").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("segment:door=2").find("[0, 1]"), std::string::npos);
}

TEST(Focus, EmphasisIsE0AtTheFocusAndE1Beyond) {
  // The paper's printed formula swaps e0 and e1; we implement the intent.
  focus::EmphasisParams e{0.1f, 0.5f, 0.9f, 0.2f};
  EXPECT_FLOAT_EQ(focus::emphasis(0.f, e), 0.9f);
  EXPECT_FLOAT_EQ(focus::emphasis(0.1f, e), 0.9f);
  EXPECT_FLOAT_EQ(focus::emphasis(0.3f, e), 0.55f);
  EXPECT_FLOAT_EQ(focus::emphasis(0.9f, e), 0.2f);
}

TEST(Focus, ParsesEveryModelAndRejectsJunk) {
  EXPECT_EQ(focus::parseFocus("3d:1,2,3")->model, focus::FocusModel::Point3D);
  EXPECT_EQ(focus::parseFocus("plane:1,2,3")->model, focus::FocusModel::FocalPlane);
  EXPECT_EQ(focus::parseFocus("2d:0.2,0.8")->point2d, glm::vec2(0.2f, 0.8f));
  auto seg = focus::parseFocus("segment:IfcDoor*=1,*=0.2");
  ASSERT_TRUE(seg.ok());
  EXPECT_FLOAT_EQ(seg->segmentDefault, 0.2f);
  EXPECT_FALSE(focus::parseFocus("2d:1.5,0.5").ok());
  EXPECT_FALSE(focus::parseFocus("3d:1,2").ok());
  EXPECT_FALSE(focus::parseFocus("sphere:1,2,3").ok());
}
