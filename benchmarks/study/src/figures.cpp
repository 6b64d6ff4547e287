#include "fsmc/study/figures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "printed.hpp"

namespace fsmc::study {

namespace {

using io::Figure;
using io::PlotPanel;
using io::PlotSeries;

//! One colour per controller, the same in every figure.
std::string colour_of(const std::string& controller) {
  for (const ControllerKind kind : all_controller_kinds) {
    if (to_string(kind) == controller) return std::string(law_colour(kind));
    for (const StudyVariant& variant : study_variants(kind))
      if (variant.name == controller) return std::string(variant.colour);
  }
  return "#7f7f7f";
}

constexpr const char* desired_colour = "black";

PlotSeries series(std::string title, std::vector<double> x, std::vector<double> y, std::string colour,
                  bool dashed = false) {
  return PlotSeries{.title = std::move(title), .x = std::move(x), .y = std::move(y), .color = std::move(colour),
                    .dashed = dashed};
}

template <typename F>
std::vector<double> map_samples(std::size_t n, F&& f) {
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = f(k);
  return out;
}

//! The samples of `values` whose time lies in [from, from + length].
PlotSeries window(const PlotSeries& whole, double from, double length) {
  PlotSeries part = whole;
  part.x.clear();
  part.y.clear();
  for (std::size_t k = 0; k < whole.x.size(); ++k) {
    if (whole.x[k] < from || whole.x[k] > from + length) continue;
    part.x.push_back(whole.x[k]);
    part.y.push_back(whole.y[k]);
  }
  part.style = io::SeriesStyle::steps;  // the held command, sample by sample
  return part;
}

}  // namespace

Figure task_velocity_figure(const std::vector<ControllerRun>& runs) {
  PlotPanel x{.title = "X velocity of the end point C", .x_label = "t (s)", .y_label = "dX/dt (mm/s)"};
  PlotPanel y{.title = "Y velocity of the end point C", .x_label = "t (s)", .y_label = "dY/dt (mm/s)"};
  if (!runs.empty()) {
    const Trace& t = runs.front().trace;
    x.series.push_back(series("desired", t.time_s(),
                              map_samples(t.size(), [&](std::size_t k) { return 1e3 * t.task_desired_velocity_m_s()[k].x(); }),
                              desired_colour, true));
    y.series.push_back(series("desired", t.time_s(),
                              map_samples(t.size(), [&](std::size_t k) { return 1e3 * t.task_desired_velocity_m_s()[k].y(); }),
                              desired_colour, true));
  }
  for (const ControllerRun& run : runs) {
    const Trace& t = run.trace;
    const std::vector<Vec2> velocity = t.task_actual_velocity_m_s();
    x.series.push_back(series(run.controller, t.time_s(),
                              map_samples(velocity.size(), [&](std::size_t k) { return 1e3 * velocity[k].x(); }),
                              colour_of(run.controller)));
    y.series.push_back(series(run.controller, t.time_s(),
                              map_samples(velocity.size(), [&](std::size_t k) { return 1e3 * velocity[k].y(); }),
                              colour_of(run.controller)));
  }
  return Figure{.title = "Fig. 6: velocity of the end point in X and Y", .panels = {x, y}, .columns = 2,
                .width_px = 1400, .height_px = 550};
}

Figure limb_tracking_figure(const std::vector<ControllerRun>& runs, int leg) {
  const std::string limb = "A" + std::to_string(leg + 1) + "B" + std::to_string(leg + 1) + "C";
  Figure figure{.title = "Fig. " + std::to_string(7 + leg) + ": tracking of limb " + limb,
                .panels = {}, .columns = static_cast<int>(std::max<std::size_t>(1, runs.size())),
                .width_px = 700 * static_cast<int>(std::max<std::size_t>(1, runs.size())), .height_px = 800};
  std::vector<PlotPanel> angles, errors;
  for (const ControllerRun& run : runs) {
    const LegTrace& l = run.trace.legs[static_cast<std::size_t>(leg)];
    PlotPanel angle{.title = run.controller + " SMC: desired and actual angle", .x_label = "t (s)",
                    .y_label = "theta (rad)", .legend_position = "bottom right"};
    angle.series.push_back(series("desired theta_d", run.trace.time_s(), l.reference, desired_colour, true));
    angle.series.push_back(series("actual theta", run.trace.time_s(), l.position, colour_of(run.controller)));
    PlotPanel error{.title = run.controller + " SMC: error e = theta - theta_d", .x_label = "t (s)",
                    .y_label = "e (mrad)"};
    error.series.push_back(series("", run.trace.time_s(),  // the panel title names it
                                  map_samples(l.error.size(), [&](std::size_t k) { return 1e3 * l.error[k]; }),
                                  colour_of(run.controller)));
    angles.push_back(std::move(angle));
    errors.push_back(std::move(error));
  }
  // One error scale for every column, so that side by side the sizes compare at a glance.
  double largest = 0.0;
  for (const PlotPanel& p : errors)
    for (double e : p.series.front().y) largest = std::max(largest, std::abs(e));
  if (largest > 0.0)
    for (PlotPanel& p : errors) p.y_range = std::pair{-1.05 * largest, 1.05 * largest};
  for (auto& p : angles) figure.panels.push_back(std::move(p));
  for (auto& p : errors) figure.panels.push_back(std::move(p));
  return figure;
}

Figure tracking_error_figure(const std::vector<ControllerRun>& runs) {
  Figure figure{.title = "Tracking error of each limb", .panels = {}, .columns = 1, .width_px = 1200, .height_px = 1000};
  for (int leg = 0; leg < 3; ++leg) {
    PlotPanel panel{.title = "limb A" + std::to_string(leg + 1) + "B" + std::to_string(leg + 1) + "C",
                    .x_label = "t (s)", .y_label = "e (mrad)", .legend_position = "outside right top"};
    for (const ControllerRun& run : runs) {
      const LegTrace& l = run.trace.legs[static_cast<std::size_t>(leg)];
      panel.series.push_back(series(run.controller, run.trace.time_s(),
                                    map_samples(l.error.size(), [&](std::size_t k) { return 1e3 * l.error[k]; }),
                                    colour_of(run.controller)));
    }
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

namespace {
Figure whole_and_zoom(const std::vector<ControllerRun>& runs, const std::string& title, const std::string& y_label,
                      const std::vector<double> LegTrace::*member, double zoom_from_s, double zoom_s) {
  PlotPanel whole{.title = title + ", limb A1B1C", .x_label = "t (s)", .y_label = y_label};
  PlotPanel zoom{.title = "zoom: " + std::to_string(static_cast<int>(std::lround(1e3 * zoom_s))) + " ms from t = " +
                          std::to_string(zoom_from_s).substr(0, 5) + " s, sample by sample",
                 .x_label = "t (s)", .y_label = y_label};
  // The classic law's switching sets the zoom's scale and flattens the others; a third panel shows
  // the same window without it, on their own scale.
  PlotPanel smooth_zoom = zoom;
  smooth_zoom.title += ", without classic SMC";
  for (const ControllerRun& run : runs) {
    const PlotSeries s = series(run.controller, run.trace.time_s(), run.trace.legs[0].*member, colour_of(run.controller));
    whole.series.push_back(s);
    zoom.series.push_back(window(s, zoom_from_s, zoom_s));
    if (run.controller != "classic") smooth_zoom.series.push_back(zoom.series.back());
  }
  if (smooth_zoom.series.empty() || smooth_zoom.series.size() == zoom.series.size())
    return Figure{.title = title, .panels = {whole, zoom}, .columns = 1, .width_px = 1200, .height_px = 900};
  return Figure{.title = title, .panels = {whole, zoom, smooth_zoom}, .columns = 1, .width_px = 1200, .height_px = 1250};
}
}  // namespace

Figure control_figure(const std::vector<ControllerRun>& runs, double zoom_from_s, double zoom_s) {
  return whole_and_zoom(runs, "Control command u", "u (V)", &LegTrace::u, zoom_from_s, zoom_s);
}

Figure surface_figure(const std::vector<ControllerRun>& runs, double zoom_from_s, double zoom_s) {
  return whole_and_zoom(runs, "Sliding variable S = e'' + c1 e' + c0 e", "S (rad/s^2)", &LegTrace::surface,
                        zoom_from_s, zoom_s);
}

Figure path_figure(const std::vector<ControllerRun>& runs, const RobotGeometry& geometry) {
  PlotPanel plane{.title = "end point path in the workspace", .x_label = "X (mm)", .y_label = "Y (mm)",
                  .equal_axes = true, .legend_position = "outside right"};
  for (std::size_t i = 0; i < geometry.legs.size(); ++i) {
    const LegGeometry& leg = geometry.legs[i];
    const double reach = 1e3 * (leg.proximal_m + leg.distal_m);
    PlotSeries circle{.title = i == 0 ? "reach of each leg" : "", .color = "#aaaaaa", .dashed = true};
    for (int k = 0; k <= 360; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 360.0;
      circle.x.push_back(1e3 * leg.base_m.x() + reach * std::cos(a));
      circle.y.push_back(1e3 * leg.base_m.y() + reach * std::sin(a));
    }
    plane.series.push_back(std::move(circle));
  }
  PlotSeries bases{.title = "bases A1, A2, A3", .style = io::SeriesStyle::points, .line_width = 2.0, .color = "black"};
  for (const LegGeometry& leg : geometry.legs) {
    bases.x.push_back(1e3 * leg.base_m.x());
    bases.y.push_back(1e3 * leg.base_m.y());
  }
  plane.series.push_back(std::move(bases));
  PlotPanel deviation{.title = "distance of C from its desired position", .x_label = "t (s)", .y_label = "|C - C_d| (mm)"};
  if (!runs.empty()) {
    const Trace& t = runs.front().trace;
    plane.series.push_back(series("desired path", map_samples(t.size(), [&](std::size_t k) { return 1e3 * t.task_desired_m()[k].x(); }),
                                  map_samples(t.size(), [&](std::size_t k) { return 1e3 * t.task_desired_m()[k].y(); }),
                                  desired_colour));
  }
  for (const ControllerRun& run : runs) {
    const Trace& t = run.trace;
    deviation.series.push_back(series(run.controller, t.time_s(),
                                      map_samples(t.size(), [&](std::size_t k) {
                                        return 1e3 * (t.task_actual_m[k] - t.task_desired_m()[k]).norm();
                                      }),
                                      colour_of(run.controller)));
  }
  plane.x_range = std::pair{-100.0, 650.0};
  plane.y_range = std::pair{-150.0, 650.0};
  return Figure{.title = "The end point C in the plane", .panels = {plane, deviation}, .columns = 2,
                .width_px = 1500, .height_px = 650};
}

Figure fuzzy_map_figure(const FuzzySmcGains& fuzzy, const ClassicSmcGains& classic, double b0) {
  const FuzzySmc law(ThirdOrderPlant{.b0 = b0}, fuzzy);
  const fuzzy::MamdaniRuleBase flc = fuzzy::diagonal_rule_base(fuzzy.spread_alpha);
  auto membership_panel = [](const fuzzy::LinguisticVariable& variable, const std::string& title,
                             const std::string& x_label) {
    PlotPanel panel{.title = title, .x_label = x_label, .y_label = "membership", .y_range = std::pair{0.0, 1.1},
                    .legend_position = "outside right"};
    for (std::size_t term = 0; term < variable.terms.size(); ++term) {
      PlotSeries s{.title = variable.term_names[term]};
      for (int k = 0; k <= 600; ++k) {
        const double x = variable.universe.min + (variable.universe.max - variable.universe.min) * k / 600.0;
        s.x.push_back(x);
        s.y.push_back(variable.terms[term](x));
      }
      panel.series.push_back(std::move(s));
    }
    return panel;
  };
  PlotPanel map{.title = "reaching term against S", .x_label = "S (rad/s^2)", .y_label = "u (V)",
                .legend_position = "top right"};
  const double s_max = 1.5 * 3.0 / fuzzy.input_scale;
  PlotSeries fuzzy_term{.title = "fuzzy: output_scale flc(input_scale S)", .color = colour_of("fuzzy")};
  PlotSeries classic_term{.title = "classic: -(epsilon + D/b0) sgn(S)", .color = colour_of("classic"), .dashed = true};
  const double switching = classic.epsilon + classic.disturbance_bound / b0;
  for (int k = -600; k <= 600; ++k) {
    const double s = s_max * k / 600.0;
    fuzzy_term.x.push_back(s);
    fuzzy_term.y.push_back(law.fuzzy_term(s));
    classic_term.x.push_back(s);
    classic_term.y.push_back(-switching * (s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0)));
  }
  map.series = {fuzzy_term, classic_term};
  return Figure{.title = "The diagonal fuzzy controller (spread alpha = " + detail::printed(fuzzy.spread_alpha, "%.3g") + ")",
                .panels = {membership_panel(flc.input(), "input S: SMB ... SPB", "S (normalised: input_scale S)"),
                           membership_panel(flc.output(), "output U: UMB ... UPB", "U (normalised: u_fuzz / output_scale)"), map},
                .columns = 1, .width_px = 1100, .height_px = 1100};
}

Figure pareto_figure(const std::vector<ParetoFront>& fronts, const std::string& error_label) {
  PlotPanel panel{.title = "tracking error against chattering", .x_label = error_label,
                  .y_label = "chattering, mean over the robust set (V/s)", .log_x = true, .log_y = true};
  for (const ParetoFront& front : fronts)
    panel.series.push_back(PlotSeries{.title = front.controller, .x = front.error, .y = front.chattering,
                                      .style = io::SeriesStyle::lines_points, .color = colour_of(front.controller)});
  return Figure{.title = "Pareto fronts of the tuned controllers", .panels = {panel}, .columns = 1,
                .width_px = 1000, .height_px = 750};
}

}  // namespace fsmc::study
