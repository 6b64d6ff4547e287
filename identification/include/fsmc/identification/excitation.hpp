// The inputs of an identification experiment and the noise of its measurements.
//
// An experiment drives the servo with u(t) (V), held over each sample (zero-order hold), and
// records y(t) (rad). What u is decides what the data can tell (see experiment_design.hpp): a step
// mostly shows the ramp y ~ (b0/a1)(t - a2/a1), a PRBS or a chirp also shows the fast transient
// that separates b0, a1 and a2. Every signal here is deterministic given its seed, on every
// platform: the PRBS is a maximal-length shift register and the noise a Box-Muller transform of
// std::mt19937_64, whose output the C++ standard fixes (std::normal_distribution's is not).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/enum_names.hpp"

namespace fsmc::identification {

enum class InputKind {
  step,   //!< u = amplitude from t = 0
  prbs,   //!< +/- amplitude, a new level from a shift register every clock period
  chirp,  //!< amplitude sin(phase(t)), the frequency sweeping exponentially from start to end
};

}  // namespace fsmc::identification

template <>
struct fsmc::EnumNames<fsmc::identification::InputKind> {
  using K = fsmc::identification::InputKind;
  static constexpr std::array<EnumWord<K>, 3> words{{{K::step, "step"}, {K::prbs, "prbs"}, {K::chirp, "chirp"}}};
};

namespace fsmc::identification {

struct InputSignal {
  InputKind kind = InputKind::step;
  //! V. The level of the step, the two levels +/- amplitude of the PRBS, the chirp's peak.
  double amplitude = 1.0;
  //! PRBS only, s: the time between two draws of the level; the level changes at about half of
  //! them. 5 ms excites the paper's servo (poles near 350 rad/s) well at 1 kHz.
  double clock_period_s = 5e-3;
  //! Chirp only, Hz: the sweep's first and last frequency; keep the last below half the sample rate.
  double chirp_start_hz = 1.0;
  double chirp_end_hz = 100.0;
  //! PRBS only: picks the register's starting state, so different seeds give different sequences.
  std::uint64_t seed = 1;
};

//! Throws InputError naming `field`.<member> unless amplitude is finite and non-zero, the clock
//! period > 0, and 0 < chirp_start_hz <= chirp_end_hz.
void validate(const InputSignal& signal, const std::string& field = "input");

//! u[k] = u(k h), k = 0..n-1, held over [k h, (k+1) h).
[[nodiscard]] std::vector<double> make_input(const InputSignal& signal, std::size_t n, double sample_time_s);

//! Zero-mean Gaussian samples of a given standard deviation, reproducible from the seed.
class GaussianNoise {
public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  //! One sample of N(0, sigma^2).
  [[nodiscard]] double operator()(double sigma);

private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;  // Box-Muller makes two samples at a time
  bool has_spare_ = false;
};

//! y[k] += N(0, sigma^2), independent samples; sigma >= 0 (InputError otherwise).
void add_noise(std::vector<double>& y, double sigma, std::uint64_t seed);

//! sqrt(mean(y^2)), the scale that a relative noise level refers to; 0 for an empty y.
[[nodiscard]] double rms(const std::vector<double>& y);

}  // namespace fsmc::identification
