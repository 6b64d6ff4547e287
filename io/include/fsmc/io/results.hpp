// What `simulate` writes: the trace as CSV and the metrics as JSON.
//
// trace.csv has one row per sample and leg, in time order, columns
//   t_s, leg, theta_d_rad, theta_rad, e_rad, s, u_v, x_d_mm, y_d_mm, x_mm, y_mm
// (s is the sliding variable S in rad/s^2; the task-space columns repeat on the three rows of a
// sample). Numbers are written in the shortest form that reads back to the same double.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "fsmc/core/format_number.hpp"
#include "fsmc/core/metrics.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/core/simulation.hpp"

namespace fsmc::io {

//! Every `every`-th sample (1: all of them; the last sample is always written).
[[nodiscard]] std::string trace_to_csv(const Trace& trace, std::size_t every = 1);

//! {"a0": ..., "a1": ..., "a2": ..., "b0": ...}: the one JSON shape of a plant (identify --json,
//! the study's results.json).
[[nodiscard]] nlohmann::json to_json(const ThirdOrderPlant& plant);
//! {"iae": ..., "ise": ..., "itae": ..., "rms": ..., "max_abs_error": ...}
[[nodiscard]] nlohmann::json to_json(const ErrorMetrics& metrics);
//! The error metrics plus chattering, energy, peak_u, saturated_fraction.
[[nodiscard]] nlohmann::json to_json(const LegMetrics& metrics);
//! {"legs": [{"leg": 1, ...}, ...], "task_space_mm": {...}}
[[nodiscard]] nlohmann::json to_json(const Metrics& metrics);

}  // namespace fsmc::io
