#include "fsmc/tuning/prepared_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/mechanism_registry.hpp"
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

bool same_mechanism(const MechanismSpec& a, const MechanismSpec& b) {
  if (a.index() != b.index()) return false;
  if (const auto* axes = std::get_if<AxesSpec>(&a)) return axes->count == std::get<AxesSpec>(b).count;
  const RobotGeometry &g = std::get<Planar3rrrSpec>(a).geometry, &h = std::get<Planar3rrrSpec>(b).geometry;
  for (std::size_t i = 0; i < g.legs.size(); ++i) {
    const LegGeometry &p = g.legs[i], &q = h.legs[i];
    if (!same_point(p.base_m, q.base_m) || p.proximal_m != q.proximal_m || p.distal_m != q.distal_m ||
        p.elbow != q.elbow)
      return false;
  }
  return true;
}

bool same_motion(const Motion& a, const Motion& b) {
  if (const auto* m = std::get_if<PointToPointMotion>(&a)) {
    const auto* n = std::get_if<PointToPointMotion>(&b);
    return n && same_point(m->start_m, n->start_m) && same_point(m->end_m, n->end_m) &&
           m->duration_s == n->duration_s && m->rest_before_s == n->rest_before_s &&
           m->rest_after_s == n->rest_after_s && m->time_scaling == n->time_scaling;
  }
  if (const auto* joint = std::get_if<JointMotion>(&a)) return std::holds_alternative<JointMotion>(b) && *joint == std::get<JointMotion>(b);
  if (const auto* waypoints = std::get_if<WaypointMotion>(&a))
    return std::holds_alternative<WaypointMotion>(b) && *waypoints == std::get<WaypointMotion>(b);
  // A record: the same fit of the same file, shared by the scenario's copies.
  return std::holds_alternative<RecordedMotion>(b) && std::get<RecordedMotion>(a) == std::get<RecordedMotion>(b);
}

//! Whether two scenarios' references are the same table: same mechanism, motion and sample time.
bool same_references(const Scenario& a, const Scenario& b) {
  return same_mechanism(a.mechanism, b.mechanism) && same_motion(a.motion, b.motion) &&
         a.simulation.sample_time_s == b.simulation.sample_time_s;
}

ReferenceTable references_of(const TuningCase& c, const Mechanism& mechanism, const PreparedCase* sibling) {
  if (sibling && same_references(sibling->scenario(), c.scenario)) return sibling->references();
  return mechanism.references(c.scenario.motion, c.scenario.simulation.sample_time_s);
}

}  // namespace

PreparedCase::PreparedCase(TuningCase tuning_case, const PreparedCase* sibling)
    : case_(std::move(tuning_case)),
      mechanism_(make_mechanism(validated(case_).mechanism)),
      references_(references_of(case_, *mechanism_, sibling)),
      plant_(DiscretePlant::discretise(case_.scenario.plant, case_.scenario.simulation.sample_time_s)),
      disturbance_(sample_disturbance(case_.scenario.disturbance, case_.scenario.simulation.sample_time_s, samples())),
      noise_(mechanism_->axes()) {
  if (case_.noise.active())
    for (std::size_t leg = 0; leg < noise_.size(); ++leg)
      noise_[leg] = noise_samples(case_.noise, static_cast<int>(leg), samples());
}

const std::vector<Eigen::Vector3d>& PreparedCase::noise(int leg) const {
  if (leg < 0 || static_cast<std::size_t>(leg) >= noise_.size())
    throw std::logic_error("tuning: leg index " + std::to_string(leg) + " is outside 0.." +
                           std::to_string(noise_.size() - 1));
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

void PreparedCase::task_error_mm(std::span<const LegTrace> legs, std::vector<double>& out) const {
  const std::size_t n = samples();
  if (legs.size() != axes()) throw std::logic_error("tuning: task_error_mm needs every leg's trace");
  for (const LegTrace& leg : legs)
    if (leg.position.size() != n) throw std::logic_error("tuning: task_error_mm needs every leg's full trace");
  out.resize(n);
  std::vector<double> theta(legs.size());  // once a call, not once a sample
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t leg = 0; leg < legs.size(); ++leg) theta[leg] = legs[leg].position[k];
    const Vec2& desired = references_.task_position_m[k];
    // The end point as core's simulate_robot finds it, so that the two task errors agree to the bit.
    const Vec2 actual = mechanism_->end_point_of(theta);
    out[k] = 1e3 * (actual - desired).norm();
  }
}

}  // namespace fsmc::tuning
