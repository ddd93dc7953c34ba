// --size, --camera and the emphasis overrides: non-finite and out-of-range values are refused.
#include <gtest/gtest.h>

#include "sf/frame/frame_setup.h"

using namespace sf;

TEST(ParseSize, EnforcesThePerSideMaximum) {
  EXPECT_TRUE(io::parseSize("16384x16384").ok());
  EXPECT_TRUE(io::parseSize("1x1").ok());
  for (const char* s : {"16385x10", "100000x10", "10x99999999999999999999", "0x0", "-1x5", "axb", "10"})
    EXPECT_FALSE(io::parseSize(s).ok()) << s;
  EXPECT_NE(io::parseSize("100000x10").error().message.find("16384"), std::string::npos);
}

TEST(ParseCamera, RefusesNonFiniteAndDegenerate) {
  EXPECT_TRUE(io::parseCamera("0,0,5,0,0,0").ok());
  for (const char* s : {"nan,0,5,0,0,0", "0,0,inf,0,0,0", "0,0,5,0,0,0,nan", "0,0,1e999,0,0,0"}) {
    auto c = io::parseCamera(s);
    ASSERT_FALSE(c.ok()) << s;
    EXPECT_NE(c.error().message.find("finite"), std::string::npos) << c.error().message;
  }
  EXPECT_FALSE(io::parseCamera("0,0,5,0,0,5").ok());      // eye = target
  EXPECT_FALSE(io::parseCamera("0,5,0,0,0,0").ok());      // looking along up (+Y)
  EXPECT_FALSE(io::parseCamera("0,0,5,0,0,0,175").ok());  // field of view
}

TEST(ResolveStyle, RefusesNonFiniteOverrides) {
  io::SceneFile sf;
  sf.style = "uniform";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int which = 0; which < 4; ++which)
    for (float bad : {nan, inf, -inf}) {
      frame::Overrides o;
      (which == 0 ? o.d0 : which == 1 ? o.d1 : which == 2 ? o.e0 : o.e1) = bad;
      auto st = frame::resolveStyle(sf, o);
      ASSERT_FALSE(st.ok()) << which;
      EXPECT_NE(st.error().message.find("finite"), std::string::npos) << st.error().message;
    }
}

TEST(ResolveStyle, SetValueThatIsNotUtf8IsRefusedClearly) {
  io::SceneFile sf;
  sf.style = "uniform";
  frame::Overrides o;
  o.set = {{"blur.at_lo", "\xff\xfe"}};
  auto st = frame::resolveStyle(sf, o);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, "--set blur.at_lo: the value is not valid UTF-8");
  o.set = {{"blur.at_lo", "1e999"}};
  st = frame::resolveStyle(sf, o);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("finite"), std::string::npos) << st.error().message;
  std::string deep(5000, '[');
  o.set = {{"blur.at_lo", deep}};
  st = frame::resolveStyle(sf, o);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("nested deeper"), std::string::npos) << st.error().message;
}
