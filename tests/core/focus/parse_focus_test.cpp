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
