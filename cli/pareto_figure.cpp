#include "pareto_figure.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "fsmc/io/plot.hpp"

namespace fsmc::cli {

using namespace fsmc::tuning;

//! The figure as PNG bytes, so that only the output folder's publish writes into DIR.
std::string pareto_png(const ParetoResult& r, const std::string& title) {
  io::PlotSeries all{.title = "every evaluation", .style = io::SeriesStyle::points, .line_width = 1.0, .color = "#b0b0b0"};
  for (const auto& p : r.all_points) {
    all.x.push_back(p[0]);
    all.y.push_back(p[1]);
  }
  io::PlotSeries front{.title = "non-dominated evaluations", .style = io::SeriesStyle::lines_points, .color = "#1f77b4"};
  for (const FrontPoint& f : r.front) {
    front.x.push_back(f.error_ratio);
    front.y.push_back(f.chatter_ratio);
  }
  io::PlotSeries sweep{.title = "optimum of each chatter weight", .style = io::SeriesStyle::points, .color = "#d62728"};
  for (const ParetoPoint& p : r.points) {
    sweep.x.push_back(p.error_ratio);
    sweep.y.push_back(p.chatter_ratio);
  }
  io::PlotSeries start{.title = "starting gains", .x = {r.start_error_ratio}, .y = {r.start_chatter_ratio},
                       .style = io::SeriesStyle::points, .color = "black"};
  // Frame the front, the sweep and the start; far-off evaluations (limit cycles) fall outside.
  double x_lo = r.start_error_ratio, x_hi = x_lo, y_lo = r.start_chatter_ratio, y_hi = y_lo;
  for (const io::PlotSeries* series : {&front, &sweep})
    for (std::size_t i = 0; i < series->x.size(); ++i) {
      x_lo = std::min(x_lo, series->x[i]);
      x_hi = std::max(x_hi, series->x[i]);
      y_lo = std::min(y_lo, series->y[i]);
      y_hi = std::max(y_hi, series->y[i]);
    }
  const io::Figure figure{.title = title,
                          .panels = {{.title = "tracking error against chattering (both relative to the starting gains)",
                                      .x_label = "E / E_ref",
                                      .y_label = "C / C_ref (chattering, total variation of u per second)",
                                      .series = {all, front, sweep, start},
                                      .log_x = true,
                                      .log_y = true,
                                      .x_range = std::pair{x_lo / 2.0, x_hi * 2.0},
                                      .y_range = std::pair{y_lo / 2.0, y_hi * 2.0}}},
                          .width_px = 1000,
                          .height_px = 750};
  return io::render_png_bytes(figure);
}

}  // namespace fsmc::cli
