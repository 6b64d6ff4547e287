#include "fsmc/identification/excitation.hpp"

#include <cmath>
#include <numbers>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "fsmc/core/uniform_draws.hpp"

namespace fsmc::identification {

namespace {

//! SplitMix64: spreads a small seed (1, 2, 3...) over the whole register.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::vector<double> prbs(const InputSignal& s, std::size_t n, double h) {
  // A 31-bit Fibonacci shift register with the primitive polynomial x^31 + x^28 + 1: its sequence
  // has period 2^31 - 1 and is balanced, so every seed gives a white, zero-mean binary input.
  std::uint32_t state = static_cast<std::uint32_t>(mix(s.seed) & 0x7fffffffU);
  if (state == 0) state = 1;  // the all-zero state would stay zero
  const auto hold = static_cast<std::size_t>(std::max(1L, std::lround(s.clock_period_s / h)));
  std::vector<double> u(n);
  double level = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k % hold == 0) {
      const std::uint32_t bit = ((state >> 30) ^ (state >> 27)) & 1U;
      state = ((state << 1) | bit) & 0x7fffffffU;
      level = bit ? s.amplitude : -s.amplitude;
    }
    u[k] = level;
  }
  return u;
}

std::vector<double> chirp(const InputSignal& s, std::size_t n, double h) {
  // Exponential sweep f(t) = f0 r^(t/T), r = f1/f0: equal time per octave, so the slow and the
  // fast dynamics both get their share. phase = 2 pi f0 T (r^(t/T) - 1) / ln r.
  const double duration = static_cast<double>(n) * h;
  const double ratio = s.chirp_end_hz / s.chirp_start_hz;
  const double log_ratio = std::log(ratio);
  std::vector<double> u(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const double phase = log_ratio == 0.0
                             ? 2.0 * std::numbers::pi * s.chirp_start_hz * t
                             : 2.0 * std::numbers::pi * s.chirp_start_hz * duration *
                                   std::expm1(log_ratio * t / duration) / log_ratio;
    u[k] = s.amplitude * std::sin(phase);
  }
  return u;
}

}  // namespace

void validate(const InputSignal& s, const std::string& field) {
  if (!std::isfinite(s.amplitude) || s.amplitude == 0.0)
    fsmc::reject(field + ".amplitude", "finite and non-zero", s.amplitude);
  if (!std::isfinite(s.clock_period_s) || s.clock_period_s <= 0.0)
    fsmc::reject(field + ".clock_period_s", "finite and > 0", s.clock_period_s);
  if (!std::isfinite(s.chirp_start_hz) || s.chirp_start_hz <= 0.0)
    fsmc::reject(field + ".chirp_start_hz", "finite and > 0", s.chirp_start_hz);
  if (!std::isfinite(s.chirp_end_hz) || s.chirp_end_hz < s.chirp_start_hz)
    fsmc::reject(field + ".chirp_end_hz", "finite and >= chirp_start_hz", s.chirp_end_hz);
}

std::vector<double> make_input(const InputSignal& signal, std::size_t n, double sample_time_s) {
  validate(signal);
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0)
    fsmc::reject("sample_time_s", "finite and > 0", sample_time_s);
  switch (signal.kind) {
    case InputKind::step: return std::vector<double>(n, signal.amplitude);
    case InputKind::prbs: return prbs(signal, n, sample_time_s);
    case InputKind::chirp: return chirp(signal, n, sample_time_s);
  }
  return {};
}

double GaussianNoise::operator()(double sigma) {
  if (has_spare_) {
    has_spare_ = false;
    return sigma * spare_;
  }
  // Box-Muller on two uniforms in (0, 1]: 53 random bits each, never 0, so the log is finite.
  auto uniform = [this] { return uniform_01_never_zero(engine_); };
  const double radius = std::sqrt(-2.0 * std::log(uniform()));
  const double angle = 2.0 * std::numbers::pi * uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return sigma * radius * std::cos(angle);
}

void add_noise(std::vector<double>& y, double sigma, std::uint64_t seed) {
  if (!std::isfinite(sigma) || sigma < 0.0) fsmc::reject("noise sigma", "finite and >= 0", sigma);
  GaussianNoise noise(seed);
  for (double& value : y) value += noise(sigma);
}

double rms(const std::vector<double>& y) {
  if (y.empty()) return 0.0;
  double sum = 0.0;
  for (const double value : y) sum += value * value;
  return std::sqrt(sum / static_cast<double>(y.size()));
}

}  // namespace fsmc::identification
