// Video composition: temporal smoothing of the importance map, audio kept, clear errors.
#include "sf/video/video_compose.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {
// A short silent clip written with OpenCV: a square moving right over a grey background.
fs::path silentClip(const fs::path& dir, int frames) {
  fs::path p = dir / "silent.avi";
  cv::VideoWriter w(p.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {64, 48});
  for (int i = 0; i < frames; ++i) {
    cv::Mat f(48, 64, CV_8UC3, cv::Scalar(120, 120, 120));
    cv::rectangle(f, cv::Rect(4 + 3 * i, 16, 14, 14), cv::Scalar(30, 40, 200), cv::FILLED);
    w.write(f);
  }
  return p;
}
video::VideoComposeOptions options(float alpha) {
  video::VideoComposeOptions o;
  o.compose.styles = {compose::StyleKind::Original, compose::StyleKind::Desaturate};
  o.temporalAlpha = alpha;
  // A flickering map: alternately high and low on the whole frame.
  o.importance = [](const cv::Mat& f, int i) -> Result<cv::Mat> {
    return cv::Mat(f.size(), CV_32F, cv::Scalar(i % 2 ? 0.8f : 0.2f));
  };
  return o;
}
}  // namespace

TEST(Video, TemporalSmoothingReducesImportanceFlicker) {
  video::TemporalSmoother none(1.f), ema(0.3f);
  double rawF = 0, smF = 0;
  cv::Mat prevR, prevS;
  for (int i = 0; i < 30; ++i) {
    cv::Mat I(8, 8, CV_32F, cv::Scalar(i % 2 ? 0.8f : 0.2f));
    cv::Mat r = none.push(I).clone(), s = ema.push(I).clone();
    if (i > 0) {
      rawF += video::meanAbsChange(r, prevR);
      smF += video::meanAbsChange(s, prevS);
    }
    prevR = r;
    prevS = s;
  }
  EXPECT_NEAR(rawF / 29, 0.6, 1e-6) << "alpha = 1 is no smoothing";
  EXPECT_LT(smF / 29, 0.5 * rawF / 29);
}

TEST(Video, ComposesEveryFrameAndReportsFlicker) {
  const fs::path dir = test::outputDir();
  const fs::path in = silentClip(dir, 12), out = dir / "out.mp4";
  auto rep = video::composeVideo(in, out, options(0.3f));
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  EXPECT_EQ(rep->frames, 12);
  EXPECT_NEAR(rep->flickerRaw, 0.6, 1e-6);
  EXPECT_LT(rep->flickerSmoothed, 0.5 * rep->flickerRaw);
  EXPECT_FALSE(rep->audioKept);
  cv::VideoCapture cap(out.string());
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  cv::Mat f;
  while (cap.read(f)) ++n;
  EXPECT_EQ(n, 12);
}

TEST(Video, AVideoWithoutFramesIsAnErrorAndLeavesNoOutput) {
  const fs::path dir = test::outputDir();
  const fs::path in = silentClip(dir, 0), out = dir / "none.mp4";
  fs::remove(out);
  auto rep = video::composeVideo(in, out, options(1.f));
  ASSERT_FALSE(rep.ok());
  EXPECT_FALSE(fs::exists(out)) << "no partial output";
  auto missing = video::composeVideo(dir / "missing.mp4", out, options(1.f));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("missing.mp4"), std::string::npos);
}

TEST(Video, OutputKeepsTheAudioStream) {
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = test::outputDir();
  const fs::path in = dir / "with_audio.mp4", out = dir / "composed.mp4";
  const std::string cmd = "ffmpeg -y -v error -f lavfi -i testsrc=size=64x48:rate=10 -f lavfi -i "
                          "sine=frequency=440:sample_rate=22050 -t 1 -c:v mpeg4 -c:a aac -shortest '" +
                          in.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto rep = video::composeVideo(in, out, options(0.5f));
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  EXPECT_TRUE(rep->audioKept);
  auto info = video::probeStreams(out);
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(info->videoStreams, 1);
  EXPECT_EQ(info->audioStreams, 1);
  EXPECT_GT(rep->frames, 5);
}
