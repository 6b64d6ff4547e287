// The equivalent disturbance d(t) of eq. (2), in rad/s^3, the units of y''': it lumps load torque,
// friction and model error into one signal added to b0 u. The paper only assumes it bounded,
// |d(t)| < D, and the sliding-mode laws of eq. (4) and (6) need that D: bound() returns it.
//
// A Disturbance is a sum of components (constant, step, sinusoid, band-limited random). At
// construction every component is turned into plain terms (an offset, steps, sinusoids), so that
// evaluating d(t) in the simulation loop is a short allocation-free sum.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace fsmc {

//! \f$ d(t) = value \f$.
struct ConstantDisturbance {
  double value = 0.0;
};

//! \f$ d(t) = amplitude \f$ for \f$ t \ge time\_s \f$, 0 before: a load applied at time_s.
struct StepDisturbance {
  double amplitude = 0.0;
  double time_s = 0.0;
};

//! \f$ d(t) = amplitude \sin(2\pi f t + phase) \f$; amplitude >= 0, f >= 0 in Hz.
struct SinusoidDisturbance {
  double amplitude = 0.0;
  double frequency_hz = 0.0;
  double phase_rad = 0.0;
};

//! Sum of `components` sinusoids, random frequencies in (0, max_frequency_hz], random phases,
//! weights that sum to amplitude: so |d| <= amplitude exactly, smooth, band-limited, reproducible
//! from the seed (on every platform: no std distribution is used), evaluable at any t.
struct BandLimitedRandomDisturbance {
  double amplitude = 0.0;         //!< >= 0, rad/s^3
  double max_frequency_hz = 1.0;  //!< > 0
  std::uint64_t seed = 0;
  int components = 32;  //!< 1..4096
};

using DisturbanceComponent =
    std::variant<ConstantDisturbance, StepDisturbance, SinusoidDisturbance, BandLimitedRandomDisturbance>;

//! Validates one component; messages name `field` (e.g. "disturbance.components[2]") and the member.
void validate(const DisturbanceComponent& component, const std::string& field);

//! The bound of one component alone: |value|, |amplitude| or amplitude.
[[nodiscard]] double bound(const DisturbanceComponent& component) noexcept;

class Disturbance {
public:
  Disturbance() = default;  //!< d = 0
  //! Validates every component: InputError naming "`field`.components[<index>].<member>".
  explicit Disturbance(std::vector<DisturbanceComponent> components,
                       const std::string& field = "disturbance");

  //! A load step of the signal: `amplitude` added from `time_s` on.
  struct Step {
    double amplitude;
    double time_s;
  };

  //! d(t) in rad/s^3 (steps counted from their time on). Allocation-free.
  [[nodiscard]] double operator()(double t) const noexcept;
  //! The continuous part of d(t): everything but the steps, smooth in t. Allocation-free.
  [[nodiscard]] double continuous(double t) const noexcept;
  //! values[j] = continuous(j step_s), j = 0..values.size()-1, without a sine per term per value
  //! (a complex multiplication instead; bench_simulation's BM_DisturbanceOfARun measures the
  //! ratio): each term's phasor is rotated by exp(i omega step_s) from one sample to the next (sample_lanes interleaved phasors, so that the rotations do not wait on
  //! each other) and re-anchored on sin and cos of continuous()'s own argument every
  //! sample_anchor_period samples, which bounds the rounding drift. At an anchor (j a multiple of
  //! the period) the value is continuous()'s to the bit; elsewhere, with n sinusoids of angular
  //! frequencies <= w and phases |phase| <= p, K the period, L the lanes, u = 2^-53, D = bound():
  //!   |values[j] - continuous(t_j)| <= u D (7 w |t_j| + 2 p + 3 w K |step_s| + 4 K / L + 8 + 2.1 n),
  //! dominated by the rounding continuous() itself makes in its argument omega t + phase (proof
  //! in disturbance.cpp; checked over a 600 s run in the tests). Throws InputError unless step_s
  //! is finite. Allocation-free.
  void sample_continuous(double step_s, std::span<double> values) const;
  static constexpr std::size_t sample_anchor_period = 1024;
  static constexpr std::size_t sample_lanes = 8;
  //! The steps, in the order of the components; d(t) = continuous(t) + the steps with time_s <= t.
  [[nodiscard]] const std::vector<Step>& steps() const noexcept { return steps_; }
  //! \f$ D = \sum_k \bar d_k \f$, the sum of the components' bounds, so \f$ |d(t)| \le D \f$ for all t.
  [[nodiscard]] double bound() const noexcept { return bound_; }
  [[nodiscard]] const std::vector<DisturbanceComponent>& components() const { return components_; }

  //! The default of the paper scenario (the paper only says a disturbance acts on every leg):
  //! a 1 Hz sinusoid of 1000, a load step of 600 at 1 s and a random part of 400 up to 10 Hz,
  //! D = 2000 rad/s^3 (about 0.67 V of u on the paper's servo). Reasoning in disturbance.cpp.
  [[nodiscard]] static Disturbance paper_default();

private:
  struct Sinusoid {
    double amplitude;
    double angular_frequency;  // rad/s
    double phase;              // rad
  };
  std::vector<DisturbanceComponent> components_;
  double offset_ = 0.0;
  std::vector<Step> steps_;
  std::vector<Sinusoid> sinusoids_;
  double bound_ = 0.0;
};

}  // namespace fsmc
