// Image mode's composition (issue 14): the job the studio makes from its document is the one
// `stylefocus compose` parses from composeArgsFor's arguments — the CLI's output and the studio's
// export are equal byte for byte — and runComposeJob is the composition the CLI ran before it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "sf/compose/compose_job.h"
#include "sf/importance/importance_spec.h"
#include "sf/io/image_io.h"
#include "sf/studio/image_job.h"
#include "test_support.h"

namespace sf::studio {
namespace {

// A small photo-like picture: a gradient sky, a bright disc and a dark bar.
cv::Mat testPhoto() {
  cv::Mat m(72, 96, CV_8UC3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<cv::Vec3b>(y, x) = cv::Vec3b(200 - y, 120 + x / 2, 60 + (x + y) / 3);
  cv::circle(m, {60, 30}, 14, cv::Scalar(40, 220, 250), cv::FILLED);
  cv::rectangle(m, {10, 45}, {40, 60}, cv::Scalar(30, 30, 90), cv::FILLED);
  return m;
}

ImageDoc testDoc(const std::string& input) {
  ImageDoc d;
  d.input = input;
  d.importance = {"saliency", "radial:0.6,0.4,0.9,0.9"};
  d.styles = {"original", "desaturate", "lines"};
  d.levels = {1.f, 0.6f, 0.15f};
  d.set = {{"lines.sigma_px", 1.3}, {"desaturate.amount", 0.8}};
  d.combine = "max";
  d.centrePrior = 0.2f;
  PaintStroke st;
  st.points = {{10.f, 10.f}, {40.f, 20.f}, {50.f, 50.f}};
  st.radiusPx = 6.f;
  st.style = 2;
  d.strokes = {st};
  return d;
}

std::string bytesOf(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

TEST(ImageJob, TheDocumentsJobTextAndArguments) {
  const auto dir = test::freshDir("studio_image_job_text");
  const ImageDoc d = testDoc((dir / "in.png").string());
  auto t = jobTextFor(d, dir / "strokes.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->styles, "original,desaturate,lines");
  EXPECT_EQ(t->levels, "1,0.600000024,0.150000006");
  ASSERT_EQ(t->importance.size(), 3u);
  EXPECT_EQ(t->importance[2], "strokes:" + (dir / "strokes.json").string());
  EXPECT_EQ(t->sets, (std::vector<std::string>{"desaturate.amount=0.8", "lines.sigma_px=1.3"}));
  EXPECT_EQ(t->combine, "max");
  // The strokes file reads back as circles along the line, of the stroke's style and radius.
  auto strokes = importance::loadStrokes((dir / "strokes.json").string(), {"original", "desaturate", "lines"}, {96, 72});
  ASSERT_TRUE(strokes.ok()) << strokes.error().message;
  ASSERT_EQ(strokes->size(), 1u);
  EXPECT_EQ((*strokes)[0].style, 2);
  EXPECT_GE((*strokes)[0].circles.size(), 3u + 2u * 30u / 3u);
  for (const auto& c : (*strokes)[0].circles) EXPECT_FLOAT_EQ(c.radius, 6.f);
  // Its arguments.
  const auto args = composeArgsFor(*t, d.input, "out.png");
  ASSERT_GE(args.size(), 4u);
  EXPECT_EQ(args[0], "compose");
  EXPECT_EQ(args[1], d.input);
  EXPECT_EQ(args[2], "-o");
  EXPECT_EQ(args[3], "out.png");
  // No strokes: no file, and no sources named is the command line's default.
  ImageDoc plain = d;
  plain.strokes.clear();
  plain.importance.clear();
  auto tp = jobTextFor(plain, dir / "none.json");
  ASSERT_TRUE(tp.ok());
  EXPECT_EQ(tp->importance, std::vector<std::string>{"saliency"});
  EXPECT_FALSE(std::filesystem::exists(dir / "none.json"));
  // Bad settings are the CLI's error texts.
  ImageDoc bad = plain;
  bad.set = {{"lines.sigma_pxx", 2}};
  auto tb = jobTextFor(bad, "");
  ASSERT_TRUE(tb.ok());
  auto jb = compose::parseComposeJob(*tb);
  ASSERT_FALSE(jb.ok());
  EXPECT_EQ(jb.error().message.rfind("--set lines.sigma_pxx=2: ", 0), 0u) << jb.error().message;
  bad = plain;
  bad.styles = {"original", "watercolour"};
  auto jw = compose::parseComposeJob(*jobTextFor(bad, ""));
  ASSERT_FALSE(jw.ok());
  EXPECT_EQ(jw.error().message.rfind("--styles", 0), 0u) << jw.error().message;
  bad = plain;
  bad.centrePrior = 2.f;
  auto jc = compose::parseComposeJob(*jobTextFor(bad, ""));
  ASSERT_FALSE(jc.ok());
  EXPECT_EQ(jc.error().message.rfind("--centre-prior", 0), 0u) << jc.error().message;
}

TEST(ImageJob, RunComposeJobIsTheCompositionTheCliRanBefore) {
  const cv::Mat photo = testPhoto();
  const auto dir = test::freshDir("studio_image_job_old_path");
  const ImageDoc d = testDoc("unused.png");
  auto text = jobTextFor(d, dir / "strokes.json");
  ASSERT_TRUE(text.ok());
  auto job = compose::parseComposeJob(*text);
  ASSERT_TRUE(job.ok()) << job.error().message;
  compose::StyleInput in;
  in.image = photo;
  auto out = compose::runComposeJob(*job, in);
  ASSERT_TRUE(out.ok()) << out.error().message;
  // The old path of cmd_compose.cpp, step by step.
  compose::ComposeOptions opt;
  opt.styles = *compose::parseStyleList(text->styles);
  opt.levels = *compose::parseLevels(text->levels, opt.styles.size());
  for (const auto& s : text->sets) ASSERT_TRUE(compose::setStyleParam(opt.settings, s).ok()) << s;
  importance::ImportanceContext ic;
  ic.styleNames = compose::styleNames(opt.styles);
  ic.levels = compose::levelsOf(opt);
  ic.centrePrior = text->centrePrior;
  ic.combine = *importance::parseCombineOp(text->combine);
  ic.refine = *importance::parseRefine(text->refine);
  auto specs = importance::parseImportanceSpecs(text->importance);
  ASSERT_TRUE(specs.ok());
  compose::preferGeometryLines(opt.settings, in);
  auto I = importance::frameImportance(*specs, in.image, ic);
  ASSERT_TRUE(I.ok());
  auto expected = compose::compose(in, *I, opt);
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(cv::norm(out->importance, *I, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(out->image, *expected, cv::NORM_INF), 0.0);
  EXPECT_EQ(out->report.tiles, 1);
}

TEST(ImageJob, TheStudiosExportIsTheClisOutputByteForByte) {
#ifndef SF_STYLEFOCUS_EXE
  GTEST_SKIP() << "built without the stylefocus command line";
#else
  const auto dir = test::freshDir("studio_image_job_cli");
  const auto input = dir / "photo.png";
  ASSERT_TRUE(io::writeImage(input, testPhoto()).ok());
  const ImageDoc d = testDoc(input.string());
  auto text = jobTextFor(d, dir / "strokes.json");
  ASSERT_TRUE(text.ok()) << text.error().message;
  // The studio's export.
  auto job = compose::parseComposeJob(*text);
  ASSERT_TRUE(job.ok()) << job.error().message;
  compose::StyleInput in;
  in.image = *io::readBgr8(input, "input");
  auto out = compose::runComposeJob(*job, in);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_TRUE(io::writeImage(dir / "studio.png", out->image).ok());
  // The command line's, from the equivalent arguments.
  std::string cmd = shellQuoted(SF_STYLEFOCUS_EXE);
  for (const auto& a : composeArgsFor(*text, input.string(), (dir / "cli.png").string())) cmd += " " + shellQuoted(a);
  cmd += " -q > " + shellQuoted((dir / "cli.log").string()) + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << bytesOf(dir / "cli.log");
  const std::string a = bytesOf(dir / "studio.png"), b = bytesOf(dir / "cli.png");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "studio.png and cli.png differ (" << cmd << ")";
#endif
}

}  // namespace
}  // namespace sf::studio
