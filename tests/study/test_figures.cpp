#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fsmc/core/scenario.hpp"
#include "fsmc/study/figures.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc::study {
namespace {

namespace fs = std::filesystem;

//! The paper case shortened to a 1 s motion: enough for every figure, fast.
std::vector<ControllerRun> short_runs() {
  Scenario s = Scenario::paper();
  s.task_motion().duration_s = 1.0;
  s.task_motion().rest_before_s = 0.1;
  s.task_motion().rest_after_s = 0.1;
  std::vector<ControllerRun> runs;
  for (ControllerKind kind : {ControllerKind::classic, ControllerKind::fuzzy}) {
    RunResult r = run(s, kind);
    runs.push_back({.controller = std::string(to_string(kind)), .trace = std::move(r.trace), .metrics = r.metrics});
  }
  return runs;
}

void expect_readable(const io::Figure& figure) {
  EXPECT_FALSE(figure.title.empty());
  ASSERT_FALSE(figure.panels.empty());
  for (const io::PlotPanel& panel : figure.panels) {
    EXPECT_FALSE(panel.x_label.empty()) << figure.title;
    EXPECT_FALSE(panel.y_label.empty()) << figure.title;
    // Units in parentheses on both axes, except a membership grade, which has none.
    EXPECT_THAT(panel.x_label, ::testing::HasSubstr("(")) << figure.title << ": " << panel.x_label;
    if (panel.y_label != "membership") {
      EXPECT_THAT(panel.y_label, ::testing::HasSubstr("(")) << figure.title << ": " << panel.y_label;
    }
    ASSERT_FALSE(panel.series.empty()) << figure.title;
    for (const io::PlotSeries& s : panel.series) EXPECT_EQ(s.x.size(), s.y.size());
  }
}

TEST(StudyFigures, EveryFigureHasLabelledAxesWithUnitsAndRenders) {
  const auto runs = short_runs();
  const Scenario paper = Scenario::paper();
  std::vector<io::Figure> figures = {
      task_velocity_figure(runs),
      limb_tracking_figure(runs, 0),
      limb_tracking_figure(runs, 2),
      tracking_error_figure(runs),
      control_figure(runs, 0.5, 0.05),
      surface_figure(runs, 0.5, 0.05),
      path_figure(runs, paper.geometry()),
      fuzzy_map_figure(paper.gains.fuzzy, paper.gains.classic, paper.plant.b0),
      pareto_figure({{.controller = "fuzzy", .error = {1e-3, 2e-3, 4e-3}, .chattering = {10, 3, 1}}}, "iae (rad s)")};
  const test::ScratchFolder dir("study-figures");
  int index = 0;
  for (const io::Figure& figure : figures) {
    expect_readable(figure);
    const fs::path png = dir / ("figure" + std::to_string(index++) + ".png");
    io::render_png(figure, png);
    EXPECT_GT(fs::file_size(png), 5000u) << figure.title;
  }
}

TEST(StudyFigures, LimbFigurePutsTheRunsSideBySideWithTheirErrorsBelow) {
  const auto runs = short_runs();
  const io::Figure f = limb_tracking_figure(runs, 1);
  EXPECT_EQ(f.columns, 2);
  ASSERT_EQ(f.panels.size(), 4u);
  EXPECT_THAT(f.title, ::testing::HasSubstr("A2B2C"));
  EXPECT_EQ(f.panels[0].series[1].y, runs[0].trace.legs[1].position);
  EXPECT_EQ(f.panels[1].series[1].y, runs[1].trace.legs[1].position);
  EXPECT_DOUBLE_EQ(f.panels[2].series[0].y[50], 1e3 * runs[0].trace.legs[1].error[50]);
  // The error panels share one scale, that of the larger error.
  ASSERT_TRUE(f.panels[2].y_range && f.panels[3].y_range);
  EXPECT_EQ(*f.panels[2].y_range, *f.panels[3].y_range);
  double largest = 0.0;
  for (const ControllerRun& r : runs)
    for (double e : r.trace.legs[1].error) largest = std::max(largest, 1e3 * std::abs(e));
  EXPECT_DOUBLE_EQ(f.panels[2].y_range->second, 1.05 * largest);
}

TEST(StudyFigures, ZoomKeepsOnlyTheWindowSampleBySample) {
  const auto runs = short_runs();
  const io::Figure f = control_figure(runs, 0.5, 0.05);
  const io::PlotSeries& zoom = f.panels[1].series[0];
  ASSERT_FALSE(zoom.x.empty());
  EXPECT_GE(zoom.x.front(), 0.5);
  EXPECT_LE(zoom.x.back(), 0.55 + 1e-12);
  EXPECT_EQ(zoom.style, io::SeriesStyle::steps);
  EXPECT_NEAR(static_cast<double>(zoom.x.size()), 51.0, 1.0);
  // The third panel is the same window without classic SMC, whose switching would flatten the rest.
  ASSERT_EQ(f.panels.size(), 3u);
  ASSERT_EQ(f.panels[2].series.size(), 1u);
  EXPECT_EQ(f.panels[2].series[0].title, "fuzzy");
  EXPECT_EQ(f.panels[2].series[0].y, f.panels[1].series[1].y);
}

}  // namespace
}  // namespace fsmc::study
