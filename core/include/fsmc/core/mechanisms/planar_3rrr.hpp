// The paper's robot as a mechanism kind: three RRR legs in the plane meeting at the end point
// C(X, Y) (kinematics.hpp), any geometry. Its motion is the end point's: a point-to-point move or
// a recorded path; its
// references are every leg's inverse kinematics (trajectory.hpp), its end point along a run comes
// from the three angles in closed form, and its coupled truth is the rigid mechanism of three
// motors on two degrees of freedom (mechanism_truth.hpp).
#pragma once

#include <memory>
#include <string_view>

#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/mechanism.hpp"

namespace fsmc {

template <>
struct MechanismSpecOf<MechanismKind::planar_3rrr> {
  static constexpr std::string_view name = "planar_3rrr";
  RobotGeometry geometry = RobotGeometry::paper();

  [[nodiscard]] std::size_t axes() const noexcept { return geometry.legs.size(); }
  [[nodiscard]] std::shared_ptr<const Mechanism> make() const;
};
using Planar3rrrSpec = MechanismSpecOf<MechanismKind::planar_3rrr>;

class Planar3rrr final : public Mechanism {
public:
  explicit Planar3rrr(const RobotGeometry& geometry) : robot_(geometry) {}

  [[nodiscard]] MechanismKind kind() const noexcept override { return MechanismKind::planar_3rrr; }
  [[nodiscard]] std::size_t axes() const noexcept override { return 3; }
  [[nodiscard]] std::string_view axis_name() const noexcept override { return "leg"; }
  [[nodiscard]] bool has_end_point() const noexcept override { return true; }
  [[nodiscard]] bool has_coupled_truth() const noexcept override { return true; }
  //! A point-to-point move of the end point, reachable and away from singularities along the
  //! whole path (validate_path), or a record of C's x and y, checked at its samples (the message
  //! starts "motion: "). Not a motion per leg: three legs on two coordinates must agree.
  void validate_motion(const Motion& motion) const override;
  [[nodiscard]] ReferenceTable references(const Motion& motion, double sample_time_s) const override;
  void recover_end_points(Trace& trace) const override;
  [[nodiscard]] Vec2 end_point_of(std::span<const double> positions) const override;
  [[nodiscard]] std::vector<Vec2> end_point_velocity(const Trace& trace) const override;
  [[nodiscard]] std::unique_ptr<Truth> coupled_truth(const Scenario& scenario) const override;

  [[nodiscard]] const ParallelRobot& robot() const noexcept { return robot_; }

private:
  ParallelRobot robot_;
};

}  // namespace fsmc
