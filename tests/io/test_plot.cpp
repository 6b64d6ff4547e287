#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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

TEST(RenderPng, AnEmptyPanelStillRenders) {
  const test::ScratchFolder dir("plot-empty");
  Figure figure{.title = "nothing yet", .panels = {PlotPanel{.title = "empty", .x_label = "x", .y_label = "y"}}};
  render_png(figure, dir / "empty.png");
  EXPECT_TRUE(fs::exists(dir / "empty.png"));
}

}  // namespace
}  // namespace fsmc::io
