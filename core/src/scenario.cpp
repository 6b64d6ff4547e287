#include "fsmc/core/scenario.hpp"

#include "fsmc/core/errors.hpp"

namespace fsmc {

std::string_view to_string(ControllerKind kind) noexcept {
  switch (kind) {
    case ControllerKind::classic: return "classic";
    case ControllerKind::boundary: return "boundary";
    case ControllerKind::fuzzy: return "fuzzy";
    case ControllerKind::super_twisting: return "super_twisting";
    case ControllerKind::pid: return "pid";
  }
  return "unknown";
}

std::optional<ControllerKind> parse_controller_kind(std::string_view name) noexcept {
  for (ControllerKind kind : all_controller_kinds)
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

std::string controller_kind_names(std::string_view separator) {
  std::string names;
  for (ControllerKind kind : all_controller_kinds) {
    if (!names.empty()) names += separator;
    names += to_string(kind);
  }
  return names;
}

Scenario Scenario::paper() {
  Scenario s;
  // The switching terms assume exactly the bound of the disturbance that acts.
  s.gains.classic.disturbance_bound = s.disturbance.bound();
  s.gains.boundary.disturbance_bound = s.disturbance.bound();
  return s;
}

void validate(const Scenario& scenario) {
  validate(scenario.geometry);
  validate(scenario.motion);
  validate(scenario.plant, "plant");
  if (scenario.controller_model) validate(*scenario.controller_model, "controller_model");
  validate(scenario.simulation);
  validate(scenario.gains.classic, "controllers.classic");
  validate(scenario.gains.boundary, "controllers.boundary");
  validate(scenario.gains.fuzzy, "controllers.fuzzy");
  validate(scenario.gains.super_twisting, "controllers.super_twisting");
  validate(scenario.gains.pid, "controllers.pid");
  // An unreachable or singular point anywhere on the path makes the scenario invalid, not the run.
  try {
    validate_path(ParallelRobot(scenario.geometry), scenario.motion);
  } catch (const InputError& error) {
    throw InputError(std::string("motion: ") + error.what());
  }
}

std::unique_ptr<Controller> make_controller(ControllerKind kind, const Scenario& scenario) {
  const ThirdOrderPlant model = scenario.model();
  switch (kind) {
    case ControllerKind::classic: return std::make_unique<ClassicSmc>(model, scenario.gains.classic);
    case ControllerKind::boundary:
      return std::make_unique<BoundaryLayerSmc>(model, scenario.gains.boundary);
    case ControllerKind::fuzzy: return std::make_unique<FuzzySmc>(model, scenario.gains.fuzzy);
    case ControllerKind::super_twisting:
      return std::make_unique<SuperTwistingSmc>(model, scenario.gains.super_twisting,
                                                scenario.simulation.sample_time_s, scenario.simulation.u_max_v);
    case ControllerKind::pid:
      return std::make_unique<Pid>(scenario.gains.pid, scenario.simulation.sample_time_s,
                                   scenario.simulation.u_max_v, scenario.gains.classic.surface);
  }
  throw InputError("unknown controller kind");
}

RunResult run(const Scenario& scenario, ControllerKind kind) {
  validate(scenario);
  const ParallelRobot robot(scenario.geometry);
  const ReferenceTable references =
      sample_references(robot, scenario.motion, scenario.simulation.sample_time_s);
  const auto controller = make_controller(kind, scenario);
  SimulationOptions options = scenario.simulation;
  // The observer knows what the controllers know.
  if (options.sensing && !options.sensing->model) options.sensing->model = scenario.model();
  RunResult result;
  result.trace = simulate_robot(robot, references, scenario.plant, scenario.disturbance, *controller, options);
  result.metrics = compute_metrics(result.trace, scenario.simulation.u_max_v);
  return result;
}

}  // namespace fsmc
