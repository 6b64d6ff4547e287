// The study's figures, built from runs as plain io::Figure values (render them with
// io::render_png). Each function draws one figure of the report; the paper's own figures are
// reproduced where it has them (Fig. 6: task-space velocities; Figs. 7-9: desired vs actual angle
// of each limb), the rest are what a reviewer needs to see the claims: errors, commands with a zoom
// on chattering, the sliding variable, the path in the workspace, the fuzzy map.
// Units on every axis: s, rad, mm, mm/s, V, rad/s^2.
#pragma once

#include <string>
#include <vector>

#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/fuzzy_rule_base.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/io/plot.hpp"
#include "fsmc/study/controller_run.hpp"

namespace fsmc::study {

//! Paper Fig. 6: X and Y velocity of the end point, desired and actual per controller (mm/s).
[[nodiscard]] io::Figure task_velocity_figure(const std::vector<ControllerRun>& runs);

//! Paper Figs. 7-9: desired vs actual angle of limb `leg` (0..2), one column per run given
//! (classic and fuzzy side by side), with the tracking error below each.
[[nodiscard]] io::Figure limb_tracking_figure(const std::vector<ControllerRun>& runs, int leg);

//! Tracking error of every leg, every controller.
[[nodiscard]] io::Figure tracking_error_figure(const std::vector<ControllerRun>& runs);

//! u(t) of leg 1 for every controller, and a zoom of `zoom_s` seconds starting at `zoom_from_s`
//! that shows chattering sample by sample.
[[nodiscard]] io::Figure control_figure(const std::vector<ControllerRun>& runs, double zoom_from_s, double zoom_s);

//! The sliding variable S(t) of leg 1, whole run and the same zoom.
[[nodiscard]] io::Figure surface_figure(const std::vector<ControllerRun>& runs, double zoom_from_s, double zoom_s);

//! The end point's path in the plane with each leg's reach (circle of radius proximal + distal
//! about its base) and the bases, and the path error along the motion.
[[nodiscard]] io::Figure path_figure(const std::vector<ControllerRun>& runs, const RobotGeometry& geometry);

//! The diagonal controller: input and output membership functions, and the fuzzy term
//! output_scale * flc(input_scale S) (V) against S beside the classic law's switching term.
[[nodiscard]] io::Figure fuzzy_map_figure(const FuzzySmcGains& fuzzy, const ClassicSmcGains& classic, double b0);

//! A Pareto front: tracking error against chattering, one series per controller.
struct ParetoFront {
  std::string controller;
  std::vector<double> error;       //!< the tuning measure (e.g. iae, rad s)
  std::vector<double> chattering;  //!< V/s
};
[[nodiscard]] io::Figure pareto_figure(const std::vector<ParetoFront>& fronts, const std::string& error_label);

}  // namespace fsmc::study
