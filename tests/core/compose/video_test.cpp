// Video composition: temporal smoothing of the importance map, audio kept, clear errors.
#include "sf/compose/compose_job.h"
#include "sf/video/video_compose.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>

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
bool haveFfmpeg() { return std::system("ffmpeg -version > /dev/null 2>&1 && ffprobe -version > /dev/null 2>&1") == 0; }
// ffprobe's view of the first video stream: codec_name, pix_fmt, width, height, avg_frame_rate,
// r_frame_rate, nb_read_frames (decoded frames, counted), duration (N/A in Matroska).
std::map<std::string, std::string> probeVideo(const fs::path& p) {
  std::map<std::string, std::string> kv;
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,pix_fmt,width,height,avg_frame_rate,r_frame_rate,nb_read_frames,duration "
                          "-of default=nw=1 '" + p.string() + "'";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return kv;
  char line[512];
  while (std::fgets(line, sizeof line, f)) {
    std::string l(line);
    while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.pop_back();
    const auto eq = l.find('=');
    if (eq != std::string::npos) kv[l.substr(0, eq)] = l.substr(eq + 1);
  }
  pclose(f);
  return kv;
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

// Cancelled midway (the studio's export): the error says so, and nothing is written; a job's
// video options (videoOptionsFor) compose what the job composes on an image, frame by frame.
TEST(Video, ACancelledComposeWritesNothingAndAJobsOptionsComposeAsItsImage) {
  const fs::path dir = test::outputDir();
  const fs::path in = silentClip(dir, 8), out = dir / "cancelled.mp4";
  fs::remove(out);
  compose::ComposeJobText text;
  text.importance = {"radial:0.5,0.5,0.9,0.5"};
  auto job = compose::parseComposeJob(text);
  ASSERT_TRUE(job.ok()) << job.error().message;
  video::VideoComposeOptions o = video::videoOptionsFor(*job);
  int asked = 0;
  o.cancelled = [&] { return ++asked > 3; };
  auto rep = video::composeVideo(in, out, o);
  ASSERT_FALSE(rep.ok());
  EXPECT_EQ(rep.error().message, "cancelled");
  EXPECT_EQ(asked, 4);
  EXPECT_FALSE(fs::exists(out)) << "no partial output";
  // Each frame's importance is the job's on that frame.
  cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(20, 120, 200));
  auto fromOptions = o.importance(frame, 0);
  compose::StyleInput si;
  si.image = frame;
  auto fromJob = compose::runComposeJob(*job, si);
  ASSERT_TRUE(fromOptions.ok() && fromJob.ok());
  EXPECT_EQ(cv::norm(*fromOptions, fromJob->importance, cv::NORM_INF), 0);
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

// Issue 12 (6): H.264 in yuv420p that browsers play, with the input's frame rate and frame count
// (an odd size gets one replicated column and row).
TEST(Video, WritesH264Yuv420pWithTheInputsRateAndFrameCount) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
  const fs::path dir = test::outputDir();
  const fs::path in = dir / "odd_12fps.mp4";
  const std::string cmd = "ffmpeg -y -v error -f lavfi -i testsrc=size=65x49:rate=12 -f lavfi -i "
                          "sine=frequency=440:sample_rate=22050 -t 2 -c:v mpeg4 -c:a aac -shortest '" +
                          in.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto src = probeVideo(in);
  ASSERT_EQ(src.at("nb_read_frames"), "24");
  for (const char* ext : {".mp4", ".mkv", ".avi"}) {
    SCOPED_TRACE(ext);
    const fs::path out = dir / (std::string("h264") + ext);
    fs::remove(out);
    auto rep = video::composeVideo(in, out, options(0.5f));
    ASSERT_TRUE(rep.ok()) << rep.error().message;
    EXPECT_EQ(rep->frames, 24);
    EXPECT_EQ(rep->codec, "libx264");
    EXPECT_TRUE(rep->audioKept);
    const auto v = probeVideo(out);
    EXPECT_EQ(v.count("codec_name") ? v.at("codec_name") : "", "h264");
    EXPECT_EQ(v.count("pix_fmt") ? v.at("pix_fmt") : "", "yuv420p");
    EXPECT_EQ(v.count("width") ? v.at("width") : "", "66") << "odd width padded by one column";
    EXPECT_EQ(v.count("height") ? v.at("height") : "", "50") << "odd height padded by one row";
    EXPECT_EQ(v.count("nb_read_frames") ? v.at("nb_read_frames") : "", src.at("nb_read_frames"));
    EXPECT_EQ(v.count("avg_frame_rate") ? v.at("avg_frame_rate") : "", "12/1");
    EXPECT_EQ(v.count("r_frame_rate") ? v.at("r_frame_rate") : "", "12/1");
    auto info = video::probeStreams(out);
    ASSERT_TRUE(info.ok()) << info.error().message;
    EXPECT_EQ(info->audioStreams, 1);
    // The video stream's own duration where the container states one (AVI's file duration is
    // its demuxer's estimate of the copied AAC's, 2.23 s here, as with `ffmpeg -c copy`).
    const std::string d = v.count("duration") ? v.at("duration") : "N/A";
    EXPECT_NEAR(d != "N/A" ? std::stod(d) : info->durationSec, 2.0, 0.05);
  }
}

// A container that cannot hold video, or no container at all: an error before any frame is
// read, naming the output, and no file.
TEST(Video, AnOutputThatCannotHoldVideoFailsBeforeAnyFrame) {
  const fs::path dir = test::outputDir();
  const fs::path in = silentClip(dir, 6);
  for (const char* name : {"frames.png", "a.xyz", "a.gif"}) {
    SCOPED_TRACE(name);
    const fs::path out = dir / name;
    fs::remove(out);
    int framesAsked = 0;
    auto o = options(1.f);
    o.importance = [&](const cv::Mat& f, int) -> Result<cv::Mat> {
      ++framesAsked;
      return cv::Mat(f.size(), CV_32F, cv::Scalar(0.5f));
    };
    const auto t0 = std::chrono::steady_clock::now();
    auto rep = video::composeVideo(in, out, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_FALSE(rep.ok());
    EXPECT_NE(rep.error().message.find(name), std::string::npos) << rep.error().message;
    EXPECT_EQ(framesAsked, 0);
    EXPECT_LT(sec, 1.0);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(video::checkVideoOutput(out).ok());
  }
  EXPECT_TRUE(video::checkVideoOutput(dir / "a.mp4").ok());
  EXPECT_TRUE(video::checkVideoOutput(dir / "a.mkv").ok());
}

// Containers that cannot hold H.264 get their own codec rather than an error at the header.
TEST(Video, WebmGetsVp9AndOggTheora) {
  const fs::path dir = test::outputDir();
  const fs::path in = silentClip(dir, 6);
  for (auto [name, codec] : {std::pair{"a.webm", "libvpx-vp9"}, std::pair{"a.ogv", "libtheora"}}) {
    SCOPED_TRACE(name);
    auto rep = video::composeVideo(in, dir / name, options(1.f));
    ASSERT_TRUE(rep.ok()) << rep.error().message;
    EXPECT_EQ(rep->codec, codec);
    EXPECT_EQ(rep->frames, 6);
    if (haveFfmpeg()) {
      EXPECT_EQ(probeVideo(dir / name)["nb_read_frames"], "6");
      EXPECT_EQ(probeVideo(dir / name)["pix_fmt"], "yuv420p");
    }
  }
}
