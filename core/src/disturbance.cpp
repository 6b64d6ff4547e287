#include "fsmc/core/disturbance.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>

#include "fsmc/core/validation.hpp"

namespace fsmc {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr int max_random_components = 4096;

//! Uniform in [0, 1) from the top 53 bits: std::uniform_real_distribution is not specified
//! bit for bit, mt19937_64 is, so this keeps a seed's signal the same on every platform.
double uniform01(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

void validate(const DisturbanceComponent& component, const std::string& field) {
  std::visit(Overloaded{
                 [&](const ConstantDisturbance& c) { detail::require_finite(c.value, field + ".value"); },
                 [&](const StepDisturbance& s) {
                   detail::require_finite(s.amplitude, field + ".amplitude");
                   detail::require_finite(s.time_s, field + ".time_s");
                 },
                 [&](const SinusoidDisturbance& s) {
                   detail::require_non_negative(s.amplitude, field + ".amplitude");
                   detail::require_non_negative(s.frequency_hz, field + ".frequency_hz");
                   detail::require_finite(s.phase_rad, field + ".phase_rad");
                 },
                 [&](const BandLimitedRandomDisturbance& r) {
                   detail::require_non_negative(r.amplitude, field + ".amplitude");
                   detail::require_positive(r.max_frequency_hz, field + ".max_frequency_hz");
                   if (r.components < 1 || r.components > max_random_components)
                     detail::fail(field + ".components", "an integer in [1, 4096]", r.components);
                 },
             },
             component);
}

double bound(const DisturbanceComponent& component) noexcept {
  return std::visit(Overloaded{
                        [](const ConstantDisturbance& c) { return std::abs(c.value); },
                        [](const StepDisturbance& s) { return std::abs(s.amplitude); },
                        [](const SinusoidDisturbance& s) { return s.amplitude; },
                        [](const BandLimitedRandomDisturbance& r) { return r.amplitude; },
                    },
                    component);
}

Disturbance::Disturbance(std::vector<DisturbanceComponent> components, const std::string& field)
    : components_(std::move(components)) {
  for (std::size_t k = 0; k < components_.size(); ++k)
    validate(components_[k], field + ".components[" + std::to_string(k) + "]");

  for (const DisturbanceComponent& component : components_) {
    bound_ += fsmc::bound(component);
    std::visit(Overloaded{
                   [&](const ConstantDisturbance& c) { offset_ += c.value; },
                   [&](const StepDisturbance& s) {
                     steps_.push_back({s.amplitude, s.time_s});
                   },
                   [&](const SinusoidDisturbance& s) {
                     sinusoids_.push_back({s.amplitude, two_pi * s.frequency_hz, s.phase_rad});
                   },
                   [&](const BandLimitedRandomDisturbance& r) {
                     // Draw every number of the component from its own generator, in a fixed order,
                     // so that the component's signal depends on its seed alone.
                     std::mt19937_64 generator(r.seed);
                     const auto n = static_cast<std::size_t>(r.components);
                     const std::size_t first = sinusoids_.size();
                     double weight_sum = 0.0;
                     for (std::size_t j = 0; j < n; ++j) {
                       // 1 - U is in (0, 1]: no zero frequency, so no term is a hidden offset.
                       const double frequency_hz = r.max_frequency_hz * (1.0 - uniform01(generator));
                       const double phase = two_pi * uniform01(generator);
                       // Weights in [0.5, 1.5): no term negligible, none dominant.
                       const double weight = 0.5 + uniform01(generator);
                       weight_sum += weight;
                       sinusoids_.push_back({weight, two_pi * frequency_hz, phase});
                     }
                     for (std::size_t j = first; j < sinusoids_.size(); ++j)
                       sinusoids_[j].amplitude *= r.amplitude / weight_sum;
                   },
               },
               component);
  }
}

double Disturbance::operator()(double t) const noexcept {
  double d = continuous(t);
  for (const Step& s : steps_)
    if (t >= s.time_s) d += s.amplitude;
  return d;
}

double Disturbance::continuous(double t) const noexcept {
  double d = offset_;
  for (const Sinusoid& s : sinusoids_) d += s.amplitude * std::sin(s.angular_frequency * t + s.phase);
  return d;
}

Disturbance Disturbance::paper_default() {
  // The paper says only that "some" disturbance acts on every leg. What makes one a real test:
  // d enters beside b0 u (eq. 2), so d / b0 is its size in volts of command; the paper's servo has
  // b0 ~ 3007 rad/s^3 per V. D = 2000 rad/s^3 is then ~0.67 V, comparable to the command that moves
  // a leg (a1 y' / b0 ~ 40 V per rad/s of joint speed), and it is what the classic law must pay as
  // D / b0 in its switching term.
  // - A 1 Hz sinusoid of 1000 rad/s^3: a periodic load (the other legs' coupling as the platform
  //   moves), slow enough to be inside the loop's bandwidth, so it tests rejection, not filtering.
  // - A step of 600 rad/s^3 at t = 1 s: a load picked up mid-motion; unrejected it would leave a
  //   speed error of d / a1 ~ 5e-3 rad/s on the shaft.
  // - A band-limited random part of 400 rad/s^3 up to 10 Hz: unmodelled friction and ripple,
  //   reproducible through its seed.
  return Disturbance({
      SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0, .phase_rad = 0.0},
      StepDisturbance{.amplitude = 600.0, .time_s = 1.0},
      BandLimitedRandomDisturbance{
          .amplitude = 400.0, .max_frequency_hz = 10.0, .seed = 2024, .components = 32},
  });
}

}  // namespace fsmc
