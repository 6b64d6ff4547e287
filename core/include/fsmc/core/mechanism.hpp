// What a mechanism is to the toolkit (DESIGN.md, "the unit everything is built on is one servo
// axis"): how many servo axes it has, how a motion becomes each axis's references, whether an end
// point follows from the joints (and where it is along a run), and what its coupled truth is. The
// simulation, the scenario and the commands see only this interface; a kind is its own header
// mechanisms/<name>.hpp and source plus its word in core/CMakeLists.txt's FSMC_MECHANISMS, and
// mechanism_registry.hpp puts the kinds together.
//
// Each kind's header specialises MechanismSpecOf<MechanismKind::<name>>: the kind's parameters as
// a scenario gives them, with
//   static constexpr std::string_view name;   // its word: "axes"
//   std::size_t axes() const;                 // how many servo axes the parameters give
//   std::shared_ptr<const Mechanism> make() const;   // validates them (InputError naming the key)
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/mechanism_list.hpp"
#include "fsmc/core/motion.hpp"

namespace fsmc {

struct Scenario;
struct Trace;
class Truth;

enum class MechanismKind {
#define FSMC_MECHANISM_VALUE(name) name,
  FSMC_MECHANISMS(FSMC_MECHANISM_VALUE)
#undef FSMC_MECHANISM_VALUE
};

template <MechanismKind K>
struct MechanismSpecOf;

class Mechanism {
public:
  virtual ~Mechanism() = default;
  [[nodiscard]] virtual MechanismKind kind() const noexcept = 0;
  //! The servo axes (legs, joints), fixed at construction: the size of every per-axis list.
  [[nodiscard]] virtual std::size_t axes() const noexcept = 0;
  //! What its messages and reports call one servo axis: "leg" for a parallel robot, "axis".
  [[nodiscard]] virtual std::string_view axis_name() const noexcept = 0;
  //! Whether an end point in the plane follows from the joints: then a motion may be given for
  //! it, and the end point's error (mm) and how well the legs meet are measured.
  [[nodiscard]] virtual bool has_end_point() const noexcept = 0;
  //! Whether the axes move one rigid body together (the `mechanism` truth exists): then the
  //! internal torque of redundant actuators is measured.
  [[nodiscard]] virtual bool has_coupled_truth() const noexcept = 0;

  //! Checks, before any run, that the mechanism can follow `motion` (one value per axis, reach,
  //! singularities): InputError naming the axis or leg and the time.
  virtual void validate_motion(const Motion& motion) const = 0;
  //! Every axis's references of `motion` at t_k = k h (and the end point's, when it has one).
  [[nodiscard]] virtual ReferenceTable references(const Motion& motion, double sample_time_s) const = 0;
  //! The end point along a run from its joint angles (Trace::task_actual_m, leg_mismatch_m), or
  //! nothing without an end point. Throws SimulationDiverged where the joints meet at no end point.
  virtual void recover_end_points(Trace& trace) const = 0;
  //! The end point of the joint positions (one per axis), as recover_end_points finds it, for a
  //! kind with an end point (std::logic_error otherwise: the caller asked has_end_point() first).
  //! Allocation-free: the tuner's task-space error at every sample.
  [[nodiscard]] virtual Vec2 end_point_of(std::span<const double> positions) const = 0;
  //! C' at every sample of a run (figures), empty without an end point.
  [[nodiscard]] virtual std::vector<Vec2> end_point_velocity(const Trace& trace) const = 0;
  //! The `mechanism` truth of `scenario` on this mechanism; InputError (truth.kind) for a kind
  //! whose axes are independent.
  [[nodiscard]] virtual std::unique_ptr<Truth> coupled_truth(const Scenario& scenario) const = 0;
};

}  // namespace fsmc
