// video::FrameReader: frame i by index is the i-th frame of a sequential decode, whatever order
// the frames are asked in (steps, jumps back, far seeks), on intra-only, P-frame and B-frame
// streams; errors name the file and the frame.
#include "sf/video/frame_reader.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sf/video/video_compose.h"
#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {

// Frames that differ from each other everywhere: a moving square and a frame number in grey.
cv::Mat clipFrame(int i) {
  cv::Mat f(96, 128, CV_8UC3, cv::Scalar(40 + (i * 7) % 150, 90, 160 - (i * 5) % 120));
  cv::rectangle(f, cv::Rect(4 + (i * 3) % 100, 20 + (i % 7) * 6, 20, 20), cv::Scalar(230, 200, 30), cv::FILLED);
  cv::putText(f, std::to_string(i), {10, 90}, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(250, 250, 250), 2);
  return f;
}

fs::path writeClip(const fs::path& p, int fourcc, int frames) {
  cv::VideoWriter w(p.string(), cv::CAP_FFMPEG, fourcc, 12, {128, 96});
  EXPECT_TRUE(w.isOpened()) << p;
  for (int i = 0; i < frames; ++i) w.write(clipFrame(i));
  return p;
}

// Every frame of a sequential decode, and its time as OpenCV states it (ms from the start).
std::vector<cv::Mat> decodeAll(const fs::path& p, std::vector<double>* ms = nullptr) {
  cv::VideoCapture cap(p.string(), cv::CAP_FFMPEG);
  std::vector<cv::Mat> all;
  cv::Mat f;
  while (cap.read(f) && !f.empty()) {
    all.push_back(f.clone());
    if (ms) ms->push_back(cap.get(cv::CAP_PROP_POS_MSEC));
  }
  return all;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// Every frame of `p` read in an order with steps, repeats, jumps back and far seeks.
void expectIndexedReadsMatchSequential(const fs::path& p) {
  const std::vector<cv::Mat> seq = decodeAll(p);
  ASSERT_GT(seq.size(), 10u);
  auto r = video::FrameReader::open(p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  video::FrameReader& fr = **r;
  EXPECT_EQ(fr.frameCount(), static_cast<long>(seq.size()));
  EXPECT_EQ(fr.size(), seq[0].size());
  const long n = fr.frameCount(), last = n - 1;
  std::vector<long> order{0, 1, 2, 2, 3, n / 2, n / 2 + 1, 5, last, last - 1, n / 3, 0, last, 1, n / 2 + 60, n / 4};
  for (long i = 4; i < n; i += 9) order.push_back(i);    // forward steps
  for (long i = last; i >= 0; i -= 13) order.push_back(i);  // backward jumps
  for (long i : order) {
    if (i < 0 || i > last) continue;
    SCOPED_TRACE("frame " + std::to_string(i));
    auto f = fr.read(i);
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_TRUE(sameBytes(*f, seq[static_cast<std::size_t>(i)]));
  }
}

// A variable-rate clip: `seconds` of a 10 fps source, frames kept at irregular intervals (about
// 4.7 a second), MPEG-4 part 2 with a keyframe every 9. False where ffmpeg fails.
bool writeVariableRateClip(const fs::path& p, int seconds) {
  const std::string cmd = "ffmpeg -y -v error -f lavfi -i testsrc=size=96x64:rate=10 -t " + std::to_string(seconds) +
                          " -vf \"select='lt(mod(n\\,7)\\,3)+eq(mod(n\\,11)\\,5)'\" -vsync vfr -c:v mpeg4 -g 9 '" +
                          p.string() + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

TEST(FrameReader, IntraOnlyFramesByIndexAreTheSequentialDecodesFrames) {
  expectIndexedReadsMatchSequential(writeClip(test::outputDir() / "mjpg.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 70));
}

TEST(FrameReader, PFramesByIndexAreTheSequentialDecodesFrames) {
  // MPEG-4 part 2: a keyframe every 12 frames, P-frames between.
  expectIndexedReadsMatchSequential(writeClip(test::outputDir() / "mp4v.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 90));
}

TEST(FrameReader, BFramesByIndexAreTheSequentialDecodesFrames) {
  // composeVideo's own H.264 (libx264's medium preset: B-frames, reordered), as a user's export.
  const fs::path dir = test::outputDir();
  const fs::path in = writeClip(dir / "src.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 80), out = dir / "h264.mp4";
  video::VideoComposeOptions o;
  o.compose.styles = {compose::StyleKind::Original, compose::StyleKind::Desaturate};
  o.importance = [](const cv::Mat& f, int i) -> Result<cv::Mat> {
    return cv::Mat(f.size(), CV_32F, cv::Scalar(0.3f + 0.005f * static_cast<float>(i)));
  };
  auto rep = video::composeVideo(in, out, o);
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  expectIndexedReadsMatchSequential(out);
}

TEST(FrameReader, IrregularTimesAreTheFramesOwnAndReadsStillMatch) {
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path p = test::outputDir() / "vfr.mkv";
  ASSERT_TRUE(writeVariableRateClip(p, 8)) << p;
  std::vector<double> ms;
  const std::vector<cv::Mat> seq = decodeAll(p, &ms);
  auto r = video::FrameReader::open(p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const video::FrameReader& fr = **r;
  EXPECT_FALSE(fr.regularTimes());
  ASSERT_EQ(fr.frameCount(), static_cast<long>(seq.size()));
  for (long i = 0; i < fr.frameCount(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    // The time OpenCV gives the frame it decodes (what composeVideo keeps as its pts).
    EXPECT_NEAR(fr.timeOf(i) * 1000, ms[static_cast<std::size_t>(i)] - ms[0], 1.0);
    EXPECT_EQ(fr.frameAt(fr.timeOf(i)), i);
    if (i + 1 < fr.frameCount()) {
      EXPECT_LT(fr.timeOf(i), fr.timeOf(i + 1));
      EXPECT_EQ(fr.frameAt(0.5 * (fr.timeOf(i) + fr.timeOf(i + 1))), i) << "between two frames, the earlier shows";
    }
  }
  expectIndexedReadsMatchSequential(p);
}

TEST(FrameReader, ALongJumpInAVariableRateVideoSeeksByTimeNotFromTheStart) {
  // A phone's variable-rate video, long enough that a jump back is worth a seek (about 280 frames).
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path p = test::outputDir() / "vfr_long.mkv";
  ASSERT_TRUE(writeVariableRateClip(p, 60)) << p;
  auto r = video::FrameReader::open(p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  video::FrameReader& fr = **r;
  ASSERT_FALSE(fr.regularTimes());
  const long last = fr.frameCount() - 1;
  ASSERT_GT(last, 200);
  const std::vector<cv::Mat> seq = decodeAll(p);
  ASSERT_EQ(static_cast<long>(seq.size()), fr.frameCount());
  ASSERT_TRUE(fr.read(last).ok());
  // Jumps back: each the right frame, and each decoding a few keyframe intervals, not the video
  // up to it.
  for (long i : {last - 60, last - 130, 120L, 60L}) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const long before = fr.framesDecoded();
    auto f = fr.read(i);
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_TRUE(sameBytes(*f, seq[static_cast<std::size_t>(i)]));
    EXPECT_LT(fr.framesDecoded() - before, 40) << "decoded from the start";
    ASSERT_TRUE(fr.read(last).ok());
  }
  expectIndexedReadsMatchSequential(p);
}

TEST(FrameReader, ASharedVideoByIndexIsItsSequentialDecode) {
  // opencv_tree.avi's header counts 444 frames at 15 fps; it holds 68, at irregular times.
  SF_REQUIRE_SHARED_ASSET(tree, "video/opencv_tree.avi");
  expectIndexedReadsMatchSequential(tree);
  SF_REQUIRE_SHARED_ASSET(vtest, "video/opencv_vtest.avi");
  expectIndexedReadsMatchSequential(vtest);
}

TEST(FrameReader, TimesMapToTheFrameShownAndClampToTheVideo) {
  auto r = video::FrameReader::open(writeClip(test::outputDir() / "times.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 24));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const video::FrameReader& fr = **r;
  EXPECT_DOUBLE_EQ(fr.fps(), 12);
  EXPECT_TRUE(fr.regularTimes());
  EXPECT_DOUBLE_EQ(fr.duration(), 2.0);
  EXPECT_EQ(fr.frameAt(0), 0);
  EXPECT_EQ(fr.frameAt(-3), 0);
  EXPECT_EQ(fr.frameAt(1.0 / 12 - 1e-3), 0);
  EXPECT_EQ(fr.frameAt(1.0 / 12), 1);  // a frame's own start time shows it
  EXPECT_EQ(fr.frameAt(1.5), 18);
  EXPECT_EQ(fr.frameAt(1e12), 23);
  for (long i = 0; i < 24; ++i) EXPECT_EQ(fr.frameAt(fr.timeOf(i)), i);
}

TEST(FrameReader, ErrorsNameTheFileAndTheFrame) {
  const fs::path dir = test::outputDir();
  auto missing = video::FrameReader::open(dir / "no-such.mp4");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no-such.mp4"), std::string::npos) << missing.error().message;
  const fs::path text = test::writeFile("frame_reader", "not-a-video.mp4", "hello\n");
  auto bad = video::FrameReader::open(text);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("not-a-video.mp4"), std::string::npos) << bad.error().message;
  auto r = video::FrameReader::open(writeClip(dir / "short.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 5));
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (long i : {-1L, 5L, 1000L}) {
    auto f = (*r)->read(i);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.error().message.find("short.avi"), std::string::npos) << f.error().message;
    EXPECT_NE(f.error().message.find("frame " + std::to_string(i)), std::string::npos) << f.error().message;
  }
  EXPECT_TRUE((*r)->read(4).ok()) << "an error leaves the reader usable";
}
