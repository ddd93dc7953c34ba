// Issue 13, points 1 and 2: a frame of a pull does not depend on how the range was split — a
// frame from the middle of a sequential run equals the same frame rendered alone, two shards
// with chunks equal one sequential run, and a resumed run skips what is written and completes it
// — byte for byte (the house, small, on the CPU backend). And the shard and chunk arithmetic.
#include "sf/anim/pull.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <iterator>
#include <string>
#include <vector>

#include "sf/base/paths.h"
#include "sf/io/image_io.h"
#include "sf/scene/load_model.h"
#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {

using test::house;

constexpr int kFrames = 14;

const anim::Timeline& timeline() {
  static const anim::Timeline tl = [] {
    io::SceneFile sf;
    sf.model = "house";
    sf.width = 160;
    sf.height = 90;
    // A sharp emphasis moving fast and a slow temporal rate (look-back 6 frames): history
    // changes the frames, and frame 9 starts its replay after frame 0.
    sf.styleOverrides = {{"focus.d0", 0.0}, {"focus.d1", 0.12}, {"lines.temporal_rate", 0.15}};
    auto setup = frame::resolveSetup(sf, house(), {});
    EXPECT_TRUE(setup.ok());
    focus::Focus a, b;
    a.point = house().bounds.lo;
    b.point = house().bounds.hi;
    return anim::Timeline(anim::quickPull(a, b, kFrames / 7.0, 7.0), *setup, house());
  }();
  return tl;
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// One job, as one process would run it: its own renderer.
anim::PullReport run(const fs::path& dir, anim::FrameRange range, anim::Shard shard = {}, int chunk = 0, bool resume = false) {
  anim::PullJob job;
  job.range = range;
  job.runs = anim::framesOf(range, shard, chunk);
  job.png = *anim::FramePattern::parse((dir / "f_%05d.png").string(), "-o");
  job.msaa = 1;
  job.resume = resume;
  frame::Renderer r(frame::makeCpuBackend());
  r.setScene(house());
  auto rep = anim::renderPull(r, timeline(), job);
  EXPECT_TRUE(rep.ok()) << (rep.ok() ? "" : rep.error().message);
  return rep.ok() ? *rep : anim::PullReport{};
}

const fs::path& sequential() {
  static const fs::path dir = [] {
    fs::path d = test::freshDir("pull_sequential");
    const auto rep = run(d, {0, kFrames - 1});
    EXPECT_EQ(rep.written, kFrames);
    EXPECT_EQ(rep.replayed, 0);
    return d;
  }();
  return dir;
}

}  // namespace

TEST(PullSplit, FramesOfShardsAndChunksCoverTheRangeOnce) {
  for (int n : {1, 2, 3, 7}) {
    for (int chunk : {0, 1, 4, 50}) {
      std::vector<int> seen(30, 0);
      for (int i = 0; i < n; ++i)
        for (const auto& r : anim::framesOf({5, 34}, {i, n}, chunk)) {
          if (chunk > 0) {
            EXPECT_LE(r.count(), chunk);
          }
          for (int f = r.first; f <= r.last; ++f) ++seen[static_cast<std::size_t>(f - 5)];
        }
      for (int s : seen) EXPECT_EQ(s, 1) << n << " shards, chunk " << chunk;
    }
  }
  EXPECT_EQ(anim::framesOf({0, 9}, {1, 2}, 0), (std::vector<anim::FrameRange>{{5, 9}}));
  EXPECT_EQ(anim::framesOf({0, 9}, {1, 2}, 3), (std::vector<anim::FrameRange>{{3, 5}, {9, 9}}));
}

TEST(PullSplit, FlagsAndSlurmVariablesAreParsedWithClearErrors) {
  EXPECT_EQ(*anim::parseFrameRange("3-7", 10), (anim::FrameRange{3, 7}));
  EXPECT_EQ(*anim::parseFrameRange("4", 10), (anim::FrameRange{4, 4}));
  for (const char* bad : {"7-3", "3-10", "-1", "a-b", "", "3-"}) EXPECT_FALSE(anim::parseFrameRange(bad, 10).ok()) << bad;
  EXPECT_EQ(anim::parseShard("1/4")->index, 1);
  for (const char* bad : {"4/4", "1/0", "x/2", "1", "-1/2"}) EXPECT_FALSE(anim::parseShard(bad).ok()) << bad;
  auto env = [](std::map<std::string, std::string> m) {
    return [m](const char* k) -> const char* {
      auto it = m.find(k);
      return it == m.end() ? nullptr : it->second.c_str();
    };
  };
  EXPECT_FALSE(*anim::shardFromSlurm(env({})));
  auto s = anim::shardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(s.ok() && *s);
  EXPECT_EQ((*s)->index, 3);
  s = anim::shardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}}));
  ASSERT_TRUE(s.ok() && *s);
  EXPECT_EQ((*s)->index, 3);
  EXPECT_FALSE(anim::shardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})).ok());
  auto p = anim::FramePattern::parse("out/f_%05d.png", "-o");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->at(42), fs::path("out/f_00042.png"));
  for (const char* bad : {"f.png", "f_%05d_%d.png", "f_%s.png", "f%05d/x.png"}) EXPECT_FALSE(anim::FramePattern::parse(bad, "-o").ok()) << bad;
}

TEST(PullDeterminism, AFrameRenderedAloneEqualsItInASequentialRun) {
  const fs::path one = test::freshDir("pull_one");
  const auto rep = run(one, {9, 9});
  EXPECT_EQ(rep.written, 1);
  EXPECT_EQ(rep.replayed, rep.lookBack);
  EXPECT_EQ(rep.lookBack, 6);  // the window of ceil(1 / 0.15) = 7 frames, less the frame itself
  const std::string a = bytesOf(sequential() / "f_00009.png"), b = bytesOf(one / "f_00009.png");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "frame 9 alone differs from frame 9 of the sequential run";
  // The look-back matters: the frame without the history before it is another picture.
  frame::Renderer r(frame::makeCpuBackend());
  r.setScene(house());
  auto spec = frame::frameSpecFor(*timeline().setupAt(9));
  spec.msaa = 1;
  auto cold = r.render(spec);
  ASSERT_TRUE(cold.ok());
  auto seq9 = io::readBgr8(sequential() / "f_00009.png", "frame 9");
  ASSERT_TRUE(seq9.ok());
  EXPECT_GT(cv::norm(*seq9, cold->image, cv::NORM_L1), 0.0)
      << "history does not change frame 9: this test would not show that the look-back is replayed";
}

TEST(PullDeterminism, TwoShardsWithChunksEqualOneSequentialRun) {
  const fs::path split = test::freshDir("pull_split");
  int written = 0;
  for (int i = 0; i < 2; ++i) written += run(split, {0, kFrames - 1}, {i, 2}, 3).written;
  EXPECT_EQ(written, kFrames);
  for (int f = 0; f < kFrames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%05d.png", f);
    EXPECT_TRUE(bytesOf(sequential() / name) == bytesOf(split / name)) << name;
  }
}

TEST(PullDeterminism, AResumedRunSkipsWrittenFramesAndCompletesTheRest) {
  const fs::path dir = test::freshDir("pull_resume");
  for (int f : {0, 1, 2, 3, 8, 9}) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%05d.png", f);
    fs::copy_file(sequential() / name, dir / name);
  }
  const auto rep = run(dir, {0, kFrames - 1}, {}, 0, true);
  EXPECT_EQ(rep.skipped, 6);
  EXPECT_EQ(rep.written, kFrames - 6);
  for (int f = 0; f < kFrames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%05d.png", f);
    EXPECT_TRUE(bytesOf(sequential() / name) == bytesOf(dir / name)) << name;
  }
}

TEST(PullJob, CancelledMidRunStopsWithoutWritingAVideoAndKeepsWholeFrames) {
  const fs::path dir = test::freshDir("pull_cancel");
  int asked = 0;
  for (const bool video : {false, true}) {
    anim::PullJob job;
    job.range = {0, kFrames - 1};
    job.runs = {job.range};
    job.msaa = 1;
    if (video)
      job.video = dir / "pull.mp4";
    else
      job.png = *anim::FramePattern::parse((dir / "f_%05d.png").string(), "-o");
    asked = 0;
    job.cancelled = [&] { return ++asked > 3; };  // three frames, then cancel
    frame::Renderer r(frame::makeCpuBackend());
    r.setScene(house());
    auto rep = anim::renderPull(r, timeline(), job);
    ASSERT_FALSE(rep.ok());
    EXPECT_EQ(rep.error().message, "cancelled");
    EXPECT_EQ(asked, 4);
  }
  EXPECT_FALSE(fs::exists(dir / "pull.mp4"));
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"f_00000.png", "f_00001.png", "f_00002.png"}));
  for (const auto& f : files) EXPECT_TRUE(bytesOf(sequential() / f) == bytesOf(dir / f)) << f;
}

// The encoder's settings are checked before any work (the CLI's --crf and --preset), and every
// preset named in x264Presets() is one libx264 knows and takes: each encodes the same frames, and
// the fastest and the slowest give different files (the preset reaches the encoder).
TEST(Encode, EveryListedPresetEncodesAndBadSettingsAreNamed) {
  video::EncoderSettings e;
  EXPECT_TRUE(video::checkEncoderSettings(e).ok());
  e.crf = 52;
  EXPECT_NE(video::checkEncoderSettings(e).error().message.find("--crf 52"), std::string::npos);
  e.crf = -1;
  EXPECT_FALSE(video::checkEncoderSettings(e).ok());
  e.crf = 21;
  e.preset = "quick";
  EXPECT_NE(video::checkEncoderSettings(e).error().message.find("--preset \"quick\""), std::string::npos);

  const fs::path dir = test::freshDir("encode_presets");
  for (int f = 0; f < 6; ++f) {
    cv::Mat img(72, 96, CV_8UC3, cv::Scalar(40, 90, 160));
    cv::circle(img, {16 + 12 * f, 36}, 10, cv::Scalar(240, 240, 240), -1);
    ASSERT_TRUE(io::writeImage(dir / ("f_" + std::to_string(10000 + f).substr(1) + ".png"), img).ok());
  }
  const auto in = *anim::FramePattern::parse((dir / "f_%04d.png").string(), "encode");
  std::map<std::string, std::uintmax_t> sizes;
  for (const auto& p : video::x264Presets()) {
    video::EncoderSettings s;
    s.preset = p;
    ASSERT_TRUE(video::checkEncoderSettings(s).ok()) << p;
    const fs::path out = dir / (p + ".mp4");
    auto rep = anim::encodeSequence(in, out, 6, s);
    ASSERT_TRUE(rep.ok()) << p << ": " << rep.error().message;
    EXPECT_EQ(rep->frames, 6) << p;
    sizes[p] = fs::file_size(out);
  }
  EXPECT_NE(sizes["veryslow"], sizes["ultrafast"]);
}
