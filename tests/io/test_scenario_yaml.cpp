#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/io/text_file.hpp"
#include "support/input_error.hpp"

namespace fsmc::io {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;
namespace fs = std::filesystem;

const std::string kPaper = std::string(FSMC_SOURCE_DIR) + "/scenarios/paper.yaml";

void expect_same_surface(const SlidingSurface& a, const SlidingSurface& b) {
  EXPECT_DOUBLE_EQ(a.c0, b.c0);
  EXPECT_DOUBLE_EQ(a.c1, b.c1);
}

TEST(LoadScenario, PaperYamlSpellsOutThePaperScenarioOfTheCode) {
  // The file users edit and the defaults of the code must never drift apart.
  const Scenario file = load_scenario(kPaper);
  const Scenario code = Scenario::paper();
  EXPECT_EQ(file.name, code.name);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR((file.geometry().legs[i].base_m - code.geometry().legs[i].base_m).norm(), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(file.geometry().legs[i].proximal_m, code.geometry().legs[i].proximal_m);
    EXPECT_DOUBLE_EQ(file.geometry().legs[i].distal_m, code.geometry().legs[i].distal_m);
    EXPECT_EQ(file.geometry().legs[i].elbow, code.geometry().legs[i].elbow);
  }
  EXPECT_NEAR((file.task_motion().start_m - code.task_motion().start_m).norm(), 0.0, 1e-15);
  EXPECT_NEAR((file.task_motion().end_m - code.task_motion().end_m).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(file.task_motion().duration_s, code.task_motion().duration_s);
  EXPECT_DOUBLE_EQ(file.task_motion().rest_before_s, code.task_motion().rest_before_s);
  EXPECT_DOUBLE_EQ(file.task_motion().rest_after_s, code.task_motion().rest_after_s);
  EXPECT_EQ(file.task_motion().time_scaling, code.task_motion().time_scaling);
  EXPECT_DOUBLE_EQ(file.plant.a0, code.plant.a0);
  EXPECT_DOUBLE_EQ(file.plant.a1, code.plant.a1);
  EXPECT_DOUBLE_EQ(file.plant.a2, code.plant.a2);
  EXPECT_DOUBLE_EQ(file.plant.b0, code.plant.b0);
  EXPECT_FALSE(file.controller_model.has_value());
  EXPECT_DOUBLE_EQ(file.disturbance.bound(), code.disturbance.bound());
  for (double t = 0.0; t < 11.5; t += 0.0371) EXPECT_DOUBLE_EQ(file.disturbance(t), code.disturbance(t)) << t;
  EXPECT_DOUBLE_EQ(file.simulation.sample_time_s, code.simulation.sample_time_s);
  EXPECT_DOUBLE_EQ(file.simulation.u_max_v, code.simulation.u_max_v);
  EXPECT_DOUBLE_EQ(file.simulation.divergence_limit_rad, code.simulation.divergence_limit_rad);
  const ControllerGains& f = file.gains;
  const ControllerGains& c = code.gains;
  expect_same_surface(f.classic.surface, c.classic.surface);
  EXPECT_DOUBLE_EQ(f.classic.k, c.classic.k);
  EXPECT_DOUBLE_EQ(f.classic.epsilon, c.classic.epsilon);
  EXPECT_DOUBLE_EQ(f.classic.disturbance_bound, c.classic.disturbance_bound);
  expect_same_surface(f.boundary.surface, c.boundary.surface);
  EXPECT_DOUBLE_EQ(f.boundary.phi, c.boundary.phi);
  EXPECT_DOUBLE_EQ(f.boundary.k, c.boundary.k);
  expect_same_surface(f.fuzzy.surface, c.fuzzy.surface);
  EXPECT_DOUBLE_EQ(f.fuzzy.k, c.fuzzy.k);
  EXPECT_DOUBLE_EQ(f.fuzzy.input_scale, c.fuzzy.input_scale);
  EXPECT_DOUBLE_EQ(f.fuzzy.output_scale, c.fuzzy.output_scale);
  EXPECT_DOUBLE_EQ(f.fuzzy.spread_alpha, c.fuzzy.spread_alpha);
  EXPECT_DOUBLE_EQ(f.pid.kp, c.pid.kp);
  EXPECT_DOUBLE_EQ(f.pid.ki, c.pid.ki);
  EXPECT_DOUBLE_EQ(f.pid.kd, c.pid.kd);
}

TEST(LoadScenario, The600SecondPresetDiffersOnlyInTheDuration) {
  const Scenario long_run = load_scenario(std::string(FSMC_SOURCE_DIR) + "/scenarios/paper-600s.yaml");
  EXPECT_DOUBLE_EQ(long_run.task_motion().duration_s, 600.0);
  EXPECT_DOUBLE_EQ(long_run.gains.fuzzy.input_scale, Scenario::paper().gains.fuzzy.input_scale);
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("fsmc-yaml-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(LoadGains, OverridesOnlyTheControllersTheFileLists) {
  const fs::path file = write_file("gains.yaml",
                                   "controllers:\n"
                                   "  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1.5}\n");
  ControllerGains gains = Scenario::paper().gains;
  load_gains(file.string(), gains);
  EXPECT_DOUBLE_EQ(gains.fuzzy.surface.c0, 900.0);
  EXPECT_DOUBLE_EQ(gains.fuzzy.spread_alpha, 1.5);
  EXPECT_DOUBLE_EQ(gains.classic.k, Scenario::paper().gains.classic.k);
  fs::remove(file);
}

TEST(LoadGains, AnIncompleteControllerIsAnErrorAndChangesNothing) {
  const fs::path file = write_file("bad-gains.yaml", "controllers:\n  pid: {kp: 1, ki: 2}\n");
  ControllerGains gains = Scenario::paper().gains;
  EXPECT_THAT(input_error_of([&] { load_gains(file.string(), gains); }), HasSubstr("controllers.pid.kd: missing key"));
  EXPECT_DOUBLE_EQ(gains.pid.kp, Scenario::paper().gains.pid.kp);
  fs::remove(file);
}

TEST(LoadGains, AFileMustHoldAControllerAndTheOneItIsUsedFor) {
  const fs::path empty = write_file("empty-gains.yaml", "controllers: {}\n");
  const fs::path pid = write_file("pid-gains.yaml", "controllers:\n  pid: {kp: 1, ki: 2, kd: 0}\n");
  ControllerGains gains = Scenario::paper().gains;
  EXPECT_THAT(input_error_of([&] { load_gains(empty.string(), gains); }), HasSubstr("controllers: holds no controller's gains"));
  EXPECT_THAT(input_error_of([&] { load_gains(pid.string(), gains, ControllerKind::fuzzy); }),
              HasSubstr("pid-gains.yaml:2: controllers: holds no gains for the fuzzy controller"));
  load_gains(pid.string(), gains, ControllerKind::pid);
  EXPECT_EQ(gains.pid.ki, 2.0);
  fs::remove(empty);
  fs::remove(pid);
}

TEST(LoadPlant, ATypoOfThePlantKeyIsAnErrorThoughTheRestIsIgnored) {
  const fs::path file = write_file("typo-plant.yaml", "plnt: {a0: 0, a1: 1, a2: 2, b0: 3}\nfit: {fit_percent: 99}\n");
  EXPECT_THAT(input_error_of([&] { (void)load_plant(file.string()); }), HasSubstr("plant: missing key (is 'plnt' a typo?)"));
  fs::remove(file);
}

TEST(LoadPlant, ReadsThePlantMappingAndIgnoresProvenance) {
  const fs::path file = write_file("plant.yaml", "source: identify\nfit_percent: 99.9\nplant: {a0: 0, a1: 120000, a2: 470, b0: 3000}\n");
  const ThirdOrderPlant p = load_plant(file.string());
  EXPECT_DOUBLE_EQ(p.a1, 120000.0);
  EXPECT_DOUBLE_EQ(p.b0, 3000.0);
  const fs::path bad = write_file("plant-bad.yaml", "plant: {a0: 0, a1: 120000, a2: 470, b0: 0}\n");
  EXPECT_THAT(input_error_of([&] { (void)load_plant(bad.string()); }), HasSubstr("plant.b0: must not be 0"));
  fs::remove(file);
  fs::remove(bad);
}

// A law the file leaves out keeps the defaults of its own file (laws/<name>.hpp), so that a new
// law edits no scenario; the laws the file lists are read as written.
TEST(ParseScenario, ALawTheFileOmitsKeepsItsOwnDefaults) {
  std::string text = read_text_file(kPaper);
  const std::size_t pid = text.find("  pid:");
  ASSERT_NE(pid, std::string::npos);
  std::size_t end = text.find('\n', pid) + 1;
  while (end < text.size() && text.compare(end, 4, "    ") == 0) end = text.find('\n', end) + 1;
  text.erase(pid, end - pid);
  text += "\n";
  const Scenario s = parse_scenario(text, "inline.yaml");
  const PidGains defaults;
  EXPECT_EQ(s.gains.pid.kp, defaults.kp);
  EXPECT_EQ(s.gains.pid.ki, defaults.ki);
  EXPECT_EQ(s.gains.pid.kd, defaults.kd);
  EXPECT_EQ(s.gains.classic.disturbance_bound, 2000.0);  // as paper.yaml writes it
  const std::size_t controllers = text.find("controllers:");
  text.erase(controllers);
  EXPECT_EQ(parse_scenario(text, "inline.yaml").gains.fuzzy.input_scale, FuzzySmcGains{}.input_scale);
}

TEST(ParseScenario, AnOptionalControllerModelIsRead) {
  std::string text = read_text_file(kPaper);
  text += "controller_model: {a0: 0, a1: 100000, a2: 400, b0: 2500}\n";
  const Scenario s = parse_scenario(text, "inline.yaml");
  ASSERT_TRUE(s.controller_model.has_value());
  EXPECT_DOUBLE_EQ(s.model().b0, 2500.0);
  EXPECT_DOUBLE_EQ(s.plant.b0, Scenario::paper().plant.b0);
}

TEST(ParseScenario, TheTruthSectionNamesTheSimulatedRobot) {
  // paper.yaml runs the study on the mechanism; a scenario built in code (Scenario::paper()) is
  // the reduced plant unless it says otherwise.
  const Scenario file = load_scenario(kPaper);
  EXPECT_EQ(file.truth.kind, TruthKind::mechanism);
  EXPECT_EQ(Scenario::paper().truth.kind, TruthKind::reduced);
  EXPECT_DOUBLE_EQ(file.truth.extras[2].coulomb_friction, 0.1);
  EXPECT_FALSE(file.truth.extras[0].voltage_limit_v.has_value());  // .inf: no limit
  EXPECT_DOUBLE_EQ(file.truth.mechanism.end_effector_mass_kg, 1.0);
  EXPECT_DOUBLE_EQ(file.truth.encoder_counts_per_rev, 131072.0);

  std::string text = read_text_file(kPaper);
  const std::string kind = "kind: mechanism";
  std::string motor = text;
  motor.replace(motor.find(kind), kind.size(), "kind: motor");
  EXPECT_EQ(parse_scenario(motor, "m.yaml").truth.kind, TruthKind::motor);
  std::string rigid = text;
  rigid.replace(rigid.find(kind), kind.size(), "kind: rigid");
  const std::string message = input_error_of([&] { (void)parse_scenario(rigid, "r.yaml"); });
  EXPECT_THAT(message, HasSubstr("r.yaml:"));
  EXPECT_THAT(message, HasSubstr("truth.kind"));
  EXPECT_THAT(message, HasSubstr("expected reduced, motor or mechanism, got 'rigid'"));
  std::string limited = text;
  const std::string limit = "voltage_limit_v: .inf";
  limited.replace(limited.find(limit), limit.size(), "voltage_limit_v: 48");
  EXPECT_DOUBLE_EQ(*parse_scenario(limited, "l.yaml").truth.extras[1].voltage_limit_v, 48.0);
  std::string negative = text;
  negative.replace(negative.find("coulomb: 0.1"), 12, "coulomb: -1");
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(negative, "n.yaml"); }), HasSubstr("truth.friction.coulomb"));
}

TEST(ParseScenario, ADelayInSamplesIsRead) {
  std::string text = read_text_file(kPaper);
  const std::string limit = "divergence_limit_rad: 10";
  text.replace(text.find(limit), limit.size(), limit + "\n  delay_samples: 2");
  EXPECT_EQ(parse_scenario(text, "d.yaml").simulation.delay_samples, 2);
}

// The `simulation:` keys come from SimulationOptions' table: one left out keeps the struct's
// default, one out of its rule is named with its file and line as it is read.
TEST(ParseScenario, SimulationKeysLeftOutKeepTheirDefaults) {
  std::string text = read_text_file(kPaper);
  const std::string period = "  sample_time_s: 0.001";
  const std::string limit = "  divergence_limit_rad: 10";
  text.replace(text.find(period), text.find('\n', text.find(period)) - text.find(period), "  # no sample time");
  text.replace(text.find(limit), text.find('\n', text.find(limit)) - text.find(limit), "  # no divergence limit");
  const SimulationOptions read = parse_scenario(text, "s.yaml").simulation;
  EXPECT_EQ(read.sample_time_s, SimulationOptions{}.sample_time_s);
  EXPECT_EQ(read.divergence_limit_rad, SimulationOptions{}.divergence_limit_rad);
  EXPECT_EQ(read.u_max_v, 10.0);
  std::string delayed = read_text_file(kPaper);
  delayed.replace(delayed.find(limit), limit.size(), limit + "\n  delay_samples: -1");
  const std::string message = input_error_of([&] { (void)parse_scenario(delayed, "d.yaml"); });
  EXPECT_THAT(message, HasSubstr("d.yaml:74: simulation.delay_samples: expected a whole number >= 0, got -1"));
  std::string slow = read_text_file(kPaper);
  slow.replace(slow.find(period), period.size(), "  sample_time_s: 0");
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(slow, "p.yaml"); }),
              HasSubstr("p.yaml:71: simulation.sample_time_s: expected a finite number > 0, got 0"));
}

// The mechanism kinds in YAML: a `mechanism:` section names the kind and its keys; the paper's
// `geometry:` still reads as the planar_3rrr kind; a motion of `start`/`end` lists is every axis's.
TEST(ParseScenario, TheOneAxisScenarioIsOneIndependentAxisInJointSpace) {
  const Scenario s = load_scenario(std::string(FSMC_SOURCE_DIR) + "/scenarios/one-axis.yaml");
  EXPECT_EQ(kind_of(s.mechanism), MechanismKind::axes);
  EXPECT_EQ(s.axes(), 1u);
  const auto& move = std::get<JointMotion>(s.motion);
  EXPECT_EQ(move.start, std::vector<double>{0.0});
  EXPECT_EQ(move.end, std::vector<double>{0.2});
  EXPECT_EQ(move.duration_s, 2.0);
  EXPECT_EQ(s.truth.extras.size(), 1u);
  EXPECT_EQ(s.truth.extras[0].viscous_friction, 0.01);
  EXPECT_EQ(kind_of(load_scenario(kPaper).mechanism), MechanismKind::planar_3rrr);
}

// Waypoints in YAML: per axis (`waypoints`) or of the end point in mm (`waypoints_mm`), one
// duration for every segment or one each; a problem is one line at its key.
TEST(ParseScenario, WaypointsArePerAxisOrOfTheEndPoint) {
  const std::string axis = read_text_file(std::string(FSMC_SOURCE_DIR) + "/scenarios/one-axis.yaml");
  const auto with_motion = [](std::string text, const std::string& motion) {
    const auto at = text.find("motion:");
    text.replace(at, text.find("\n\n", at) - at, motion);
    return text;
  };
  const Scenario s = parse_scenario(
      with_motion(axis, "motion: {waypoints: [[0], [0.1], [0.05]], duration_s: 1, dwell_s: 0.2, rest_before_s: 0.1,\n"
                        "         rest_after_s: 0.3, time_scaling: minimum_snap}"),
      "w.yaml");
  const auto& w = std::get<WaypointMotion>(s.motion);
  EXPECT_FALSE(w.task_space);
  EXPECT_EQ(w.points, (std::vector<std::vector<double>>{{0.0}, {0.1}, {0.05}}));
  EXPECT_EQ(w.durations_s, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(w.time_scaling, TimeScaling::minimum_snap);
  EXPECT_DOUBLE_EQ(w.total_time_s(), 0.1 + 1 + 0.2 + 1 + 0.3);

  const Scenario paper = parse_scenario(
      with_motion(read_text_file(kPaper), "motion: {waypoints_mm: [[250, 250], [300, 250], [300, 300]], durations_s: [2, 3],\n"
                                          "         rest_before_s: 0.5, rest_after_s: 1, time_scaling: minimum_jerk}"),
      "p.yaml");
  const auto& c = std::get<WaypointMotion>(paper.motion);
  EXPECT_TRUE(c.task_space);
  EXPECT_DOUBLE_EQ(c.points[1][0], 0.300);
  EXPECT_EQ(c.durations_s, (std::vector<double>{2.0, 3.0}));

  EXPECT_THAT(input_error_of([&] {
                (void)parse_scenario(with_motion(axis, "motion: {waypoints: [[0], [0.1]], durations_s: [1, 2], rest_before_s: 0,\n"
                                                       "         rest_after_s: 0, time_scaling: minimum_jerk}"),
                                     "w.yaml");
              }),
              HasSubstr("w.yaml:12: motion.durations_s: 2 durations for 1 segments"));
  EXPECT_THAT(input_error_of([&] {
                (void)parse_scenario(with_motion(axis, "motion: {waypoints: [[0], [0.1]], rest_before_s: 0, rest_after_s: 0,\n"
                                                       "         time_scaling: minimum_jerk}"),
                                     "w.yaml");
              }),
              HasSubstr("give duration_s (every segment's) or durations_s (one per segment)"));
  EXPECT_THAT(input_error_of([&] {
                (void)parse_scenario(with_motion(axis, "motion: {waypoints_mm: [[0, 0], [1, 1]], duration_s: 1, rest_before_s: 0,\n"
                                                       "         rest_after_s: 0, time_scaling: minimum_jerk}"),
                                     "w.yaml");
              }),
              HasSubstr("independent axes have no end point"));
}

// A servo known only by its plant: no motor: section, the truth the plant plus a stated limit
// (and the loop's delay, simulation.delay_samples, as for every truth); a truth built from motor parameters is then refused, naming what is missing.
TEST(ParseScenario, AServoKnownOnlyByItsPlantNeedsNoMotor) {
  std::string text = read_text_file(std::string(FSMC_SOURCE_DIR) + "/scenarios/one-axis.yaml");
  const auto motor = text.find("motor:");
  text.replace(motor, text.find("\n\n", motor) - motor, "plant: {a0: 0, a1: 132.6, a2: 132.7, b0: 15950}");
  const auto truth = text.find("truth:");
  text.replace(truth, text.find("\n\n", truth) - truth, "truth: {kind: reduced, voltage_limit_v: 12}");
  const Scenario s = parse_scenario(text, "p.yaml");
  EXPECT_FALSE(s.motor.has_value());
  EXPECT_EQ(s.plant.b0, 15950.0);
  EXPECT_EQ(s.truth.plant_input.voltage_limit_v, 12.0);
  EXPECT_EQ(s.nominal_b0(), 15950.0);
  EXPECT_NO_THROW((void)run(s, ControllerKind::fuzzy));
  EXPECT_THAT(input_error_of([&] { (void)s.servo(); }), HasSubstr("motor: this needs the servo's parameters"));

  std::string motor_truth = text;
  motor_truth.replace(motor_truth.find("kind: reduced"), 13, "kind: motor");
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(motor_truth, "p.yaml"); }),
              HasSubstr("truth.kind: motor: this truth is built from the servo's parameters (motor:)"));
  std::string neither = text;
  neither.replace(neither.find("plant: {"), 6, "plont:");
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(neither, "p.yaml"); }), HasSubstr("plant"));
}

TEST(ParseScenario, AMechanismSectionIsCheckedWhereItIsWritten) {
  const std::string text = read_text_file(std::string(FSMC_SOURCE_DIR) + "/scenarios/one-axis.yaml");
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return changed;
  };
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(variant("count: 1}", "count: 0}"), "a.yaml"); }),
              HasSubstr("a.yaml:10: mechanism.count: expected a whole number from 1 to 64, got 0"));
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(variant("{kind: axes, count: 1}", "{kind: gantry, count: 1}"), "a.yaml"); }),
              HasSubstr("a.yaml:10: mechanism.kind: expected planar_3rrr or axes, got 'gantry'"));
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(variant("count: 1}", "count: 2}"), "a.yaml"); }),
              HasSubstr("motion.start: 1 values for 2 axes"));
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(variant("start: [0]", "start: []"), "a.yaml"); }),
              HasSubstr("a.yaml:13: motion.start: expected a list of one or more numbers"));
  const std::string both = read_text_file(kPaper) + "mechanism: {kind: axes, count: 1}\n";
  EXPECT_THAT(input_error_of([&] { (void)parse_scenario(both, "b.yaml"); }), HasSubstr("give the robot once"));
}

}  // namespace
}  // namespace fsmc::io
