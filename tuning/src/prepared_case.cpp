#include "fsmc/tuning/prepared_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/uniform_draws.hpp"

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

// Standard normals by Box-Muller on uniform_01 (uniform_draws.hpp): unlike the std distributions,
// specified bit for bit, so a seed gives the same noise everywhere.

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
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform_01(generator)));  // 1 - U in (0, 1]
    const double angle = 2.0 * std::numbers::pi * uniform_01(generator);
    spare = radius * std::sin(angle);
    has_spare = true;
    return radius * std::cos(angle);
  };
  for (Eigen::Vector3d& s : samples)
    for (int i = 0; i < 3; ++i) s[i] = sigma[i] * normal();
  return samples;
}

bool same_point(const Vec2& a, const Vec2& b) { return a.x() == b.x() && a.y() == b.y(); }

//! Whether two scenarios' references are the same table: same legs, motion and sample time.
bool same_references(const Scenario& a, const Scenario& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    const LegGeometry &p = a.geometry().legs[i], &q = b.geometry().legs[i];
    if (!same_point(p.base_m, q.base_m) || p.proximal_m != q.proximal_m || p.distal_m != q.distal_m ||
        p.elbow != q.elbow)
      return false;
  }
  const PointToPointMotion &m = a.task_motion(), &n = b.task_motion();
  return same_point(m.start_m, n.start_m) && same_point(m.end_m, n.end_m) && m.duration_s == n.duration_s &&
         m.rest_before_s == n.rest_before_s && m.rest_after_s == n.rest_after_s &&
         m.time_scaling == n.time_scaling && a.simulation.sample_time_s == b.simulation.sample_time_s;
}

ReferenceTable references_of(const TuningCase& c, const ParallelRobot& robot, const PreparedCase* sibling) {
  if (sibling && same_references(sibling->scenario(), c.scenario)) return sibling->references();
  return sample_references(robot, c.scenario.task_motion(), c.scenario.simulation.sample_time_s);
}

}  // namespace

PreparedCase::PreparedCase(TuningCase tuning_case, const PreparedCase* sibling)
    : case_(std::move(tuning_case)),
      robot_(validated(case_).geometry()),
      references_(references_of(case_, robot_, sibling)),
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
  const std::vector<Eigen::Vector3d>& leg_noise = noise(leg);  // checks the leg first
  fsmc::simulate_leg(plant_, disturbance_, controller, references_.legs[static_cast<std::size_t>(leg)],
                     case_.scenario.simulation, leg + 1, trace, leg_noise);
}

LegMetrics PreparedCase::leg_metrics(int leg, Controller& controller) const {
  const std::vector<Eigen::Vector3d>& leg_noise = noise(leg);  // checks the leg first
  return fsmc::simulate_leg_metrics(plant_, disturbance_, controller, references_.legs[static_cast<std::size_t>(leg)],
                                    case_.scenario.simulation, leg + 1, leg_noise);
}

LegRun PreparedCase::leg_run(int leg, Controller& controller) const {
  const std::vector<Eigen::Vector3d>& leg_noise = noise(leg);  // checks the leg first
  return {.plant = &plant_,
          .disturbance = &disturbance_,
          .options = &case_.scenario.simulation,
          .controller = &controller,
          .reference = references_.legs[static_cast<std::size_t>(leg)],
          .noise = leg_noise,
          .leg_number = leg + 1};
}

void PreparedCase::task_error_mm(const std::array<LegTrace, 3>& legs, std::vector<double>& out) const {
  const std::size_t n = samples();
  for (const LegTrace& leg : legs)
    if (leg.position.size() != n) throw InputError("tuning: task_error_mm needs the three legs' full traces");
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d theta(legs[0].position[k], legs[1].position[k], legs[2].position[k]);
    const Vec2& desired = references_.task_position_m[k];
    // The end point as core's simulate_robot finds it, so that the two task errors agree to the bit.
    const Vec2 actual = robot_.end_point(robot_.elbows(theta)).point_m;
    out[k] = 1e3 * (actual - desired).norm();
  }
}

}  // namespace fsmc::tuning
