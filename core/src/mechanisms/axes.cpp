#include "fsmc/core/mechanisms/axes.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

std::shared_ptr<const Mechanism> AxesSpec::make() const {
  if (count < 1 || count > max_axes)
    throw InputError("mechanism.count: expected a whole number from 1 to " + std::to_string(max_axes) + ", got " +
                     std::to_string(count));
  return std::make_shared<const IndependentAxes>(count);
}

void IndependentAxes::validate_motion(const Motion& motion) const {
  const auto* recorded = std::get_if<RecordedMotion>(&motion);
  const auto* waypoints = std::get_if<WaypointMotion>(&motion);
  if (std::holds_alternative<PointToPointMotion>(motion) || (recorded && recorded->task_space) ||
      (waypoints && waypoints->task_space))
    throw InputError("motion: independent axes have no end point to move; give every axis its start and end "
                     "(motion: {start: [...], end: [...]}, one value per axis), or a record with one column per axis");
  validate(motion, count_);
}

ReferenceTable IndependentAxes::references(const Motion& motion, double sample_time_s) const {
  validate_motion(motion);
  return std::visit(
      [&](const auto& m) -> ReferenceTable {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, PointToPointMotion>) throw std::logic_error("validated above");
        else return sample_joint_motion(m, sample_time_s);
      },
      motion);
}

Vec2 IndependentAxes::end_point_of(std::span<const double> /*positions*/) const {
  throw std::logic_error("IndependentAxes::end_point_of: independent axes have no end point");
}

std::unique_ptr<Truth> IndependentAxes::coupled_truth(const Scenario& /*scenario*/) const {
  throw InputError("truth.kind: mechanism: independent axes move no common body, so there is no coupled truth; use "
                   "reduced or motor");
}

}  // namespace fsmc
