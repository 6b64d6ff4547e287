// N >= 1 independent servo axes in joint space: one motor, a turntable, a stacked XY gantry (each
// axis its own motor on its own carriage). Nothing couples them, so there is no end point to
// measure, no internal torque and no coupled truth: each axis is the servo loop of the paper's
// leg, alone. Its motion is given per axis: a JointMotion (start and end of every axis) or a
// record with one column per axis.
#pragma once

#include <memory>
#include <string_view>

#include "fsmc/core/mechanism.hpp"

namespace fsmc {

template <>
struct MechanismSpecOf<MechanismKind::axes> {
  static constexpr std::string_view name = "axes";
  std::size_t count = 1;  //!< how many axes, >= 1

  [[nodiscard]] std::size_t axes() const noexcept { return count; }
  //! InputError naming mechanism.count unless it is >= 1 (and at most max_axes).
  [[nodiscard]] std::shared_ptr<const Mechanism> make() const;
  //! The most axes a scenario may have: far above any machine, low enough to bound the buffers.
  static constexpr std::size_t max_axes = 64;
};
using AxesSpec = MechanismSpecOf<MechanismKind::axes>;

class IndependentAxes final : public Mechanism {
public:
  explicit IndependentAxes(std::size_t count) : count_(count) {}

  [[nodiscard]] MechanismKind kind() const noexcept override { return MechanismKind::axes; }
  [[nodiscard]] std::size_t axes() const noexcept override { return count_; }
  [[nodiscard]] std::string_view axis_name() const noexcept override { return "axis"; }
  [[nodiscard]] bool has_end_point() const noexcept override { return false; }
  [[nodiscard]] bool has_coupled_truth() const noexcept override { return false; }
  //! A JointMotion with one start and one end per axis, or a record of one column per axis
  //! (InputError naming motion otherwise).
  void validate_motion(const Motion& motion) const override;
  [[nodiscard]] ReferenceTable references(const Motion& motion, double sample_time_s) const override;
  void recover_end_points(Trace& /*trace*/) const override {}
  //! std::logic_error: there is no end point.
  [[nodiscard]] Vec2 end_point_of(std::span<const double> positions) const override;
  [[nodiscard]] std::vector<Vec2> end_point_velocity(const Trace& /*trace*/) const override { return {}; }
  //! Always InputError: independent axes move no common body.
  [[nodiscard]] std::unique_ptr<Truth> coupled_truth(const Scenario& scenario) const override;

private:
  std::size_t count_;
};

}  // namespace fsmc
