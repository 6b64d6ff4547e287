// The output of a servo model (servo_model.hpp) over a record as it comes, with its exact
// derivatives: the engine of the output-error fit.
//
// The time line. The record's sample instants t_k and the instants t_j + delay at which the
// delayed, held input switches cut [t_0, t_n-1] into segments; over each segment the input is
// constant, so the state moves exactly by the zero-order-hold transition of the segment's length
// (companion_transition, output_sensitivity.hpp). The transition is computed once per model for
// each *distinct* length and shared by every segment of that length: one exponential for a
// uniform record, two with a fractional delay, one per distinct interval of an event-driven log
// (lengths within 1e-9 of the mean step are one length). Before t_0 + delay the input is 0: the
// plant is at rest with no input before the record, unless x0 says otherwise.
//
// Coordinates as in output_sensitivity.hpp: time in units of the mean step h, z = (y, h y',
// h^2 y'') of the angle, alpha_i = a_i h^(n-i), beta = b0 h^n. The output is z_0 (angle) or
// z_1 / h (speed). Derivatives: a_i through the Van Loan blocks, b0, the offset and the dead zone
// as responses to the input's own derivatives (y is linear in b0 v), the initial state through
// the product of the transitions. Every derivative is reported in SI.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fsmc/identification/output_sensitivity.hpp"
#include "fsmc/identification/servo_model.hpp"

namespace fsmc::identification {

//! Columns of the generalised sensitivities: SensitivityColumn's seven, then these two.
enum ModelColumn : std::size_t { col_offset = sensitivity_columns, col_dead_zone };
inline constexpr std::size_t model_columns = sensitivity_columns + 2;

class RecordSimulator {
public:
  //! For the strictly increasing times t (at least two) and a delay >= 0 (InputError otherwise).
  RecordSimulator(std::span<const double> t, double delay_s, ModelOrder order, OutputKind output);

  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  [[nodiscard]] double time_unit_s() const noexcept { return h_; }
  [[nodiscard]] std::size_t distinct_lengths() const noexcept { return lengths_.size(); }
  [[nodiscard]] std::size_t segments() const noexcept { return segments_.size(); }
  [[nodiscard]] ModelOrder order() const noexcept { return order_; }
  [[nodiscard]] OutputKind output() const noexcept { return output_; }
  [[nodiscard]] double delay_s() const noexcept { return delay_s_; }

  //! Discretises `model` (its order must be the simulator's; its delay is ignored: the time line
  //! was built for delay_s()) for every distinct length, with the derivatives when asked; false
  //! when an exponential overflows. Allocation-free.
  [[nodiscard]] bool set_model(const ServoModel& model, bool with_derivatives) noexcept;

  //! y (samples() values) for the inputs u (samples() values) and the angle's initial state x0
  //! (SI), with the model of the last set_model. With a non-empty `jacobian` (set_model with
  //! derivatives), also dy_k/dtheta in SI for the ModelColumns asked (each at most once, and only
  //! those the model has: no a2 below third order, no y''(0) either), row-major, samples() rows
  //! of columns.size(). Allocation-free.
  void simulate(std::span<const double> u, const Eigen::Vector3d& x0, std::span<double> y,
                std::span<double> jacobian = {}, std::span<const std::size_t> columns = {});

private:
  struct Segment {
    std::uint32_t length;  //!< index into lengths_
    std::int32_t input;    //!< index of u held over the segment; -1: before the record (0)
    bool sample_after;     //!< the segment ends at the next sample instant
  };
  std::size_t samples_;
  double h_;
  double delay_s_;
  ModelOrder order_;
  OutputKind output_;
  std::vector<double> lengths_;  //!< distinct lengths, in units of h_
  std::vector<Segment> segments_;
  std::vector<CompanionTransition> transitions_;
  // The model of set_model, in the scaled coordinates.
  std::array<double, 3> alpha_{};
  double beta_ = 0.0;
  double offset_ = 0.0, dead_zone_ = 0.0;
  bool with_derivatives_ = false;
};

}  // namespace fsmc::identification
