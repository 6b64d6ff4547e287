// One number per metric for a whole run (the three legs together), as the report's tables show it:
// joint iae and energy are the legs' mean, rms the root of the legs' mean square, max |e| and
// peak |u| the worst leg, chattering the legs' mean. Task-space measures are in mm.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "fsmc/core/metrics.hpp"
#include "fsmc/study/controller_run.hpp"

namespace fsmc::study {

struct RunSummary {
  double joint_iae = 0.0;        //!< rad s
  double joint_rms = 0.0;        //!< rad
  double joint_max = 0.0;        //!< rad
  double task_iae = 0.0;         //!< mm s
  double task_rms = 0.0;         //!< mm
  double task_max = 0.0;         //!< mm
  double chattering = 0.0;       //!< V/s
  double energy = 0.0;           //!< V^2 s
  double peak_u = 0.0;           //!< V
  double saturated_fraction = 0.0;
  double leg_mismatch = 0.0;     //!< mm: how far apart the three legs' end points are, at worst
  double internal_torque = 0.0;  //!< N m, rms: three actuators pushing against each other
  double internal_joule = 0.0;   //!< J: the copper loss of that internal torque
};

[[nodiscard]] RunSummary summarise(const Metrics& metrics);

//! The summary of a run that completed; empty for one that diverged.
[[nodiscard]] std::optional<RunSummary> summarise(const ControllerRun& run);

//! One field of RunSummary with its names: the report's tables and results.json both list the
//! fields from this table, so that neither can forget one.
struct SummaryField {
  std::string_view key;      //!< results.json key, unit suffixed: "joint_iae_rad_s"
  std::string_view heading;  //!< report column: "iae (rad s)"
  double RunSummary::*value;
};

//! Every field of RunSummary, in the report's column order.
[[nodiscard]] std::span<const SummaryField> summary_fields() noexcept;

}  // namespace fsmc::study
