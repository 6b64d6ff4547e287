#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fsmc/io/plot.hpp"
#include "fsmc/io/text_file.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc::io {
namespace {

namespace fs = std::filesystem;

Figure two_panels() {
  PlotSeries sine{.title = "sin(t)"};
  PlotSeries cosine{.title = "cos(t) with 'quotes', \"double\" ones, e'' and a \\ backslash", .dashed = true};
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.05 * i;
    sine.x.push_back(t);
    sine.y.push_back(std::sin(t));
    cosine.x.push_back(t);
    cosine.y.push_back(i == 100 ? NAN : std::cos(t));  // a gap
  }
  PlotPanel top{.title = "waves", .x_label = "t (s)", .y_label = "y (rad)", .series = {sine, cosine}};
  PlotPanel bottom{.title = "log", .x_label = "t (s)", .y_label = "|y|", .series = {sine}, .log_x = true};
  return Figure{.title = "test figure", .panels = {top, bottom}, .columns = 1, .width_px = 600, .height_px = 500};
}

TEST(RenderPng, WritesAPngImage) {
  ASSERT_TRUE(gnuplot_available()) << "scripts/setup.sh installs gnuplot-nox";
  const test::ScratchFolder dir("plot-ok");
  render_png(two_panels(), dir / "figure.png");
  const std::string bytes = read_text_file((dir / "figure.png").string());
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u) << "a partial file was left behind";
}

TEST(RenderPng, MismatchedSeriesFailWithoutWritingAFile) {
  const test::ScratchFolder dir("plot-bad");
  Figure figure = two_panels();
  figure.panels[0].series[0].y.pop_back();
  EXPECT_THAT([&] { render_png(figure, dir / "figure.png"); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("sin(t)")));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RenderPng, AGnuplotErrorIsReportedAndLeavesNoFile) {
  const test::ScratchFolder dir("plot-gnuplot-error");
  Figure figure = two_panels();
  figure.panels[0].legend_position = "nowhere at all";  // not a gnuplot key position
  EXPECT_THAT([&] { render_png(figure, dir / "figure.png"); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("gnuplot failed")));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RenderPngBytes, ManyFiguresDrawnTogetherAreEachDrawnAlone) {
  ASSERT_TRUE(gnuplot_available()) << "scripts/setup.sh installs gnuplot-nox";
  std::vector<Figure> figures(5, two_panels());
  for (std::size_t i = 0; i < figures.size(); ++i) figures[i].title = "figure " + std::to_string(i);
  const std::vector<std::string> together = render_png_bytes(figures, 3);
  ASSERT_EQ(together.size(), figures.size());
  for (std::size_t i = 0; i < figures.size(); ++i) EXPECT_EQ(together[i], render_png_bytes(figures[i])) << i;
  EXPECT_TRUE(render_png_bytes(std::span<const Figure>{}).empty());
}

TEST(RenderPngBytes, TheFirstFailingFigureIsThrownOnceAllHaveEnded) {
  std::vector<Figure> figures(4, two_panels());
  figures[1].panels[0].legend_position = "nowhere at all";  // gnuplot fails
  figures[2].panels.clear();                                 // refused before gnuplot
  EXPECT_THAT([&] { (void)render_png_bytes(figures, 2); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("gnuplot failed")));
}

TEST(RenderPng, AnEmptyPanelStillRenders) {
  const test::ScratchFolder dir("plot-empty");
  Figure figure{.title = "nothing yet", .panels = {PlotPanel{.title = "empty", .x_label = "x", .y_label = "y"}}};
  render_png(figure, dir / "empty.png");
  EXPECT_TRUE(fs::exists(dir / "empty.png"));
}

// Issue 11, finding 5: gnuplot runs `command` inside a double-quoted string; a title (a
// scenario's name) or a path must never run one.
TEST(RenderPng, ABackquoteInATitleOrALabelRunsNothing) {
  const test::ScratchFolder dir("plot-backquote");
  const fs::path witness = dir / "PWNED";
  Figure figure = two_panels();
  figure.title = "`touch " + witness.string() + "`";
  figure.panels[0].x_label = "t `touch " + witness.string() + "` (s)";
  figure.panels[0].series[0].title = "\\`touch " + witness.string() + "`";
  render_png(figure, dir / "figure.png");
  EXPECT_TRUE(fs::exists(dir / "figure.png"));
  EXPECT_FALSE(fs::exists(witness));
}

// Issue 11, finding 4: `identify --plot` on 10^6 rows spent 7 minutes in gnuplot.
TEST(Decimated, AMillionPointsBecomeTheirEnvelopeWithinTheBudget) {
  PlotSeries wave{.title = "wave"};
  const std::size_t n = 1'000'000;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 1e-5 * static_cast<double>(i);
    wave.x.push_back(t);
    wave.y.push_back(std::sin(40.0 * t) + (i == 777'777 ? 5.0 : 0.0) + (i == 123'456 ? NAN : 0.0));
  }
  const PlotSeries few = decimated(wave, 20'000);
  ASSERT_LE(few.x.size(), 20'000u);
  ASSERT_EQ(few.x.size(), few.y.size());
  double top = -1e9, bottom = 1e9;
  std::size_t gaps = 0;
  for (std::size_t i = 0; i < few.x.size(); ++i) {
    if (std::isnan(few.y[i])) {
      ++gaps;
      continue;
    }
    top = std::max(top, few.y[i]);
    bottom = std::min(bottom, few.y[i]);
    if (i > 0 && !std::isnan(few.x[i - 1])) {
      EXPECT_LT(few.x[i - 1], few.x[i]) << "in time order";
    }
  }
  EXPECT_EQ(top, wave.y[777'777]) << "a one-sample spike survives";
  double lowest = 1e9;
  for (const double y : wave.y)
    if (!std::isnan(y)) lowest = std::min(lowest, y);
  EXPECT_EQ(bottom, lowest) << "the lowest sample survives";
  EXPECT_EQ(gaps, 1u) << "the NaN is a gap";
  const PlotSeries small = decimated(few, 20'000);
  EXPECT_EQ(small.x.size(), few.x.size()) << "within the budget, as it is";
}

TEST(GnuplotAvailable, LooksForAnExecutableOnThePathItself) {
  const test::ScratchFolder dir("plot-path");
  fs::create_directories(dir / "bin");
  fs::create_directories(dir / "empty" / "gnuplot");  // a folder of that name is not the program
  std::ofstream(dir / "bin" / "gnuplot") << "#!/bin/sh\n";
  fs::permissions(dir / "bin" / "gnuplot", fs::perms::owner_all);
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", (dir / "empty").c_str(), 1);
  const bool without = gnuplot_available();
  ::setenv("PATH", ((dir / "empty").string() + ":" + (dir / "bin").string()).c_str(), 1);
  const bool with = gnuplot_available();
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(without);
  EXPECT_TRUE(with);
}

TEST(RequireGnuplot, WithoutItOneLineNamesGnuplotTheFiguresAndHowToGoWithout) {
  const test::ScratchFolder dir("plot-require");
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", dir.path().c_str(), 1);
  std::string message;
  try {
    require_gnuplot("the figures", "add --no-figures");
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(message,
            "gnuplot is not on the PATH, and it draws the figures; install gnuplot (Debian: gnuplot-nox) or add "
            "--no-figures; nothing was written");
  ASSERT_TRUE(gnuplot_available()) << "scripts/setup.sh installs gnuplot-nox";
  EXPECT_NO_THROW(require_gnuplot("the figures", "add --no-figures"));
}

}  // namespace
}  // namespace fsmc::io
