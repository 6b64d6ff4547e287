// Whether the actuator can follow a reference at all, before any run. The command that makes the
// plant follow y_d exactly is the plant's inverse, eq. (1) solved for u with d = 0:
//   u_ff = (y_d''' + a2 y_d'' + a1 y_d' + a0 y_d) / b0.
// Where |u_ff| exceeds the actuator limit, no controller tracks the reference, whatever its
// gains: the motion asks for more speed or acceleration than the servo has.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/trajectory.hpp"

namespace fsmc {

[[nodiscard]] constexpr double feedforward_v(const ThirdOrderPlant& plant, const JointReference& r) noexcept {
  return (r.jerk + plant.a2 * r.acceleration + plant.a1 * r.velocity + plant.a0 * r.position) / plant.b0;
}

//! The first sample (in time, then by axis) whose |u_ff| on `plant` exceeds u_max_v, said in one
//! line: "motion: axis 1 needs |u| = 12.5 V at t = 1.2 s to follow its reference (the plant's
//! inverse), above simulation.u_max_v = 10 V"; empty when the actuator can follow it all.
//! `axis_name` is the mechanism's word for an axis ("leg", "axis"). A run of such a reference
//! saturates there (which a study of saturation may want), so the commands warn with it; a
//! recorded reference that no actuator follows is refused with it.
[[nodiscard]] std::optional<std::string> beyond_the_actuator(const ReferenceTable& references,
                                                             const ThirdOrderPlant& plant, double u_max_v,
                                                             std::string_view axis_name);

}  // namespace fsmc
