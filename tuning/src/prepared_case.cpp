#include "fsmc/tuning/prepared_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "fsmc/core/errors.hpp"

namespace fsmc::tuning {

namespace {

Scenario validated(const TuningCase& c) {
  try {
    validate(c.scenario);
    validate(c.noise, "noise");
  } catch (const InputError& error) {
    throw InputError("tuning case '" + c.name + "': " + error.what());
  }
  return c.scenario;
}

//! Uniform in [0, 1) from the top 53 bits, and standard normals by Box-Muller: unlike the std
//! distributions, both are specified bit for bit, so a seed gives the same noise everywhere.
double uniform01(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

std::vector<Eigen::Vector3d> noise_samples(const MeasurementNoise& noise, int leg, std::size_t n) {
  std::mt19937_64 generator(noise.seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(leg + 1)));
  const Eigen::Vector3d sigma(noise.position_rad, noise.velocity_rad_s, noise.acceleration_rad_s2);
  std::vector<Eigen::Vector3d> samples(n);
  double spare = 0.0;
  bool has_spare = false;
  auto normal = [&] {
    if (has_spare) {
      has_spare = false;
      return spare;
    }
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform01(generator)));  // 1 - U in (0, 1]
    const double angle = 2.0 * std::numbers::pi * uniform01(generator);
    spare = radius * std::sin(angle);
    has_spare = true;
    return radius * std::cos(angle);
  };
  for (Eigen::Vector3d& s : samples)
    for (int i = 0; i < 3; ++i) s[i] = sigma[i] * normal();
  return samples;
}

//! The controller as it sees the world through noisy sensors: the state it is given plus the
//! leg's noise sample at that time. Everything else is the wrapped controller's.
class NoisyMeasurement final : public Controller {
public:
  NoisyMeasurement(Controller& inner, const std::vector<Eigen::Vector3d>& noise, double sample_time_s)
      : inner_(&inner), noise_(&noise), sample_time_s_(sample_time_s) {}

  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override {
    // Indexed by time, not by call count, so that the noise of a sample is the same however the
    // loop calls the controller.
    const auto k = static_cast<std::size_t>(std::max(0LL, std::llround(input.time_s / sample_time_s_)));
    ControlInput measured = input;
    measured.state += (*noise_)[std::min(k, noise_->size() - 1)];
    return inner_->compute(measured);
  }
  void reset() noexcept override { inner_->reset(); }
  [[nodiscard]] std::unique_ptr<Controller> clone() const override {
    auto inner = inner_->clone();
    auto copy = std::make_unique<NoisyMeasurement>(*inner, *noise_, sample_time_s_);
    copy->owned_ = std::move(inner);
    return copy;
  }
  [[nodiscard]] std::string_view name() const noexcept override { return inner_->name(); }

private:
  std::unique_ptr<Controller> owned_;  // only in clones
  Controller* inner_;
  const std::vector<Eigen::Vector3d>* noise_;
  double sample_time_s_;
};

}  // namespace

PreparedCase::PreparedCase(TuningCase tuning_case)
    : case_(std::move(tuning_case)),
      robot_(validated(case_).geometry),
      references_(sample_references(robot_, case_.scenario.motion, case_.scenario.simulation.sample_time_s)),
      plant_(DiscretePlant::discretise(case_.scenario.plant, case_.scenario.simulation.sample_time_s)),
      disturbance_(sample_disturbance(case_.scenario.disturbance, case_.scenario.simulation.sample_time_s, samples())) {
  if (case_.noise.active())
    for (int leg = 0; leg < 3; ++leg) noise_[static_cast<std::size_t>(leg)] = noise_samples(case_.noise, leg, samples());
}

const std::vector<Eigen::Vector3d>& PreparedCase::noise(int leg) const {
  if (leg < 0 || leg > 2) throw InputError("tuning: leg index " + std::to_string(leg) + " is outside 0..2");
  return noise_[static_cast<std::size_t>(leg)];
}

std::unique_ptr<Controller> PreparedCase::make_controller(ControllerKind kind, const ControllerGains& gains) const {
  Scenario s = case_.scenario;
  s.gains = gains;
  return fsmc::make_controller(kind, s);
}

void PreparedCase::simulate_leg(int leg, Controller& controller, LegTrace& trace) const {
  const std::vector<Eigen::Vector3d>& leg_noise = noise(leg);
  const auto& reference = references_.legs[static_cast<std::size_t>(leg)];
  if (leg_noise.empty()) {
    fsmc::simulate_leg(plant_, disturbance_, controller, reference, case_.scenario.simulation, leg + 1, trace);
    return;
  }
  NoisyMeasurement noisy(controller, leg_noise, plant_.sample_time_s);
  fsmc::simulate_leg(plant_, disturbance_, noisy, reference, case_.scenario.simulation, leg + 1, trace);
}

void PreparedCase::task_error_mm(const std::array<LegTrace, 3>& legs, std::vector<double>& out) const {
  const std::size_t n = samples();
  for (const LegTrace& leg : legs)
    if (leg.position.size() != n) throw InputError("tuning: task_error_mm needs the three legs' full traces");
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d theta(legs[0].position[k], legs[1].position[k], legs[2].position[k]);
    const Vec2& desired = references_.task_position_m[k];
    const Vec2 actual = robot_.forward(theta, desired).point_m;
    out[k] = 1e3 * (actual - desired).norm();
  }
}

}  // namespace fsmc::tuning
