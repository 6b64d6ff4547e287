#include "fsmc/io/scenario_yaml.hpp"

#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/gain_fields.hpp"
#include "fsmc/io/text_file.hpp"
#include "fsmc/io/yaml_options.hpp"
#include "fsmc/io/yaml_reader.hpp"
#include "mechanism_yaml.hpp"

namespace fsmc::io {

namespace {

ThirdOrderPlant read_plant(YamlSection section) {
  ThirdOrderPlant p;
  p.a0 = section.number("a0");
  p.a1 = section.number("a1");
  p.a2 = section.number("a2");
  p.b0 = section.number("b0");
  if (p.b0 == 0.0) section.fail("b0", "must not be 0 (the input would have no effect)");
  section.finish();
  return p;
}

DisturbanceComponent read_disturbance_component(YamlSection c) {
  const std::string type = c.text("type");
  DisturbanceComponent result;
  if (type == "constant") {
    result = ConstantDisturbance{.value = c.number("value")};
  } else if (type == "step") {
    result = StepDisturbance{.amplitude = c.number("amplitude"),
                             .time_s = c.number("time_s", NumberRule::non_negative)};
  } else if (type == "sinusoid") {
    result = SinusoidDisturbance{.amplitude = c.number("amplitude"),
                                 .frequency_hz = c.number("frequency_hz", NumberRule::non_negative),
                                 .phase_rad = c.number("phase_rad")};
  } else if (type == "band_limited_random") {
    const int seed = c.integer("seed");
    if (seed < 0) c.fail("seed", "expected a whole number >= 0");
    const int components = c.integer("components");
    if (components < 1) c.fail("components", "expected a whole number >= 1");
    result = BandLimitedRandomDisturbance{
        .amplitude = c.number("amplitude", NumberRule::non_negative),
        .max_frequency_hz = c.number("max_frequency_hz", NumberRule::positive),
        .seed = static_cast<std::uint64_t>(seed),
        .components = components};
  } else {
    c.fail("type", "expected constant, step, sinusoid or band_limited_random, got '" + type + "'");
  }
  c.finish();
  return result;
}

Disturbance read_disturbance(YamlSection& parent, const std::string& key) {
  std::vector<DisturbanceComponent> components;
  for (YamlSection& c : parent.sections(key)) components.push_back(read_disturbance_component(c));
  return Disturbance(std::move(components));
}

SimulationOptions read_simulation(YamlSection section) {
  SimulationOptions s;
  read_options(section, s, simulation_option_fields);
  if (section.has("initial_error")) {
    const auto e = section.numbers("initial_error", 3);
    s.initial_error = Eigen::Vector3d(e[0], e[1], e[2]);
  } else {
    section.allow("initial_error");
  }
  section.finish();
  return s;
}

//! The `truth:` section: what is simulated (truth.hpp); friction and the voltage limit apply to
//! every leg's motor.
TruthSpec read_truth(YamlSection section, std::size_t axes) {
  TruthSpec t;
  t.kind = section.word("kind", parse_enum<TruthKind>);
  MotorExtras extras;
  if (auto friction = section.optional_section("friction")) {
    extras.viscous_friction = friction->number("viscous", NumberRule::non_negative);
    extras.coulomb_friction = friction->number("coulomb", NumberRule::non_negative);
    extras.coulomb_smoothing = friction->number("coulomb_smoothing", NumberRule::positive);
    friction->finish();
  }
  if (section.has("voltage_limit_v")) {
    const double limit = section.number("voltage_limit_v", NumberRule::positive_or_infinite);
    if (std::isfinite(limit)) extras.voltage_limit_v = limit;
  } else {
    section.allow("voltage_limit_v");
  }
  t.extras.assign(axes, extras);  // the same friction and limit on every axis
  t.plant_input.voltage_limit_v = extras.voltage_limit_v;  // the reduced truth's amplifier too
  if (auto mechanism = section.optional_section("mechanism")) {
    const double proximal = mechanism->number("proximal_mass_kg", NumberRule::non_negative);
    const double distal = mechanism->number("distal_mass_kg", NumberRule::non_negative);
    t.mechanism.proximal_mass_kg = {proximal, proximal, proximal};
    t.mechanism.distal_mass_kg = {distal, distal, distal};
    t.mechanism.end_effector_mass_kg = mechanism->number("end_effector_mass_kg", NumberRule::non_negative);
    mechanism->finish();
  }
  if (auto encoder = section.optional_section("encoder")) {
    t.encoder_counts_per_rev = encoder->number("counts_per_rev", NumberRule::positive);
    t.encoder_noise_rad = encoder->number("noise_rad", NumberRule::non_negative);
    encoder->finish();
  }
  section.finish();
  return t;
}

NumberRule number_rule(GainRule rule) {
  return rule == GainRule::positive ? NumberRule::positive : NumberRule::non_negative;
}

//! One controller's section, as its gain_fields.hpp table says: `surface: {c0, c1}` when the law
//! has one, then its own keys.
void read_gains(YamlSection section, ControllerKind kind, ControllerGains& gains) {
  const auto fields = controller_gain_fields(kind);
  if (fields.front().in_surface) {
    YamlSection surface = section.section("surface");
    for (const ControllerGainField& f : fields)
      if (f.in_surface) f.value(gains) = surface.number(std::string(f.name), number_rule(f.rule));
    surface.finish();
  }
  for (const ControllerGainField& f : fields)
    if (!f.in_surface) f.value(gains) = section.number(std::string(f.name), number_rule(f.rule));
  section.finish();
}

//! Reads the controllers present; a law the file omits keeps its defaults (its own file's, in
//! laws/<name>.hpp), so that a new law edits no scenario. Returns how many were read.
int read_controllers(YamlSection section, ControllerGains& gains) {
  int read_count = 0;
  for (const ControllerKind kind : all_controller_kinds) {
    const std::string key(to_string(kind));
    if (section.has(key)) {
      read_gains(section.section(key), kind, gains);
      ++read_count;
    } else {
      section.allow(key);
    }
  }
  section.finish();
  return read_count;
}

//! Core validation names core fields; prefix the file so the user knows where to look.
template <typename F>
void with_source(const std::string& source, F&& body) {
  try {
    body();
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.rfind(source, 0) == 0) throw;
    throw InputError(source + ": " + message);
  }
}

}  // namespace

ServoMotorParameters read_motor_section(YamlSection section) {
  ServoMotorParameters m;
  constexpr auto positive = NumberRule::positive;
  m.k_pre = section.number("k_pre", positive);
  m.k_i = section.number("k_i", NumberRule::non_negative);
  m.k_a = section.number("k_a", positive);
  m.k_tp = section.number("k_tp", positive);
  m.l_p = section.number("l_p", positive);
  m.r_p = section.number("r_p", positive);
  m.j_motor = section.number("j_motor", positive);
  m.gear_ratio = section.number("gear_ratio", positive);
  m.j_load = section.number("j_load", NumberRule::non_negative);
  m.k_v = section.number("k_v", NumberRule::non_negative);
  m.k_e = section.number("k_e", NumberRule::non_negative);
  section.finish();
  return m;
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name) {
  Scenario scenario;
  with_source(source_name, [&] {
    YamlSection root = YamlSection::parse(yaml_text, source_name);
    scenario.name = root.text("name");
    scenario.mechanism = read_mechanism(root);
    scenario.motion = read_motion(root.section("motion"), scenario.mechanism);
    // A servo known only by its plant (identify's) has no motor: section.
    const auto motor = root.optional_section("motor");
    scenario.motor.reset();
    if (motor) scenario.motor = read_motor_section(*motor);
    const auto plant = root.optional_section("plant");
    if (!plant && !motor) root.fail("plant", "give the servo: its plant (plant: a0, a1, a2, b0, as identify --out writes it) or its motor (motor:)");
    scenario.plant = plant ? read_plant(*plant) : reduced_plant(*scenario.motor);
    // The plant derived from the motor is not in the file: a failure there is the motor's.
    if (!plant && !(std::isfinite(scenario.plant.a1) && std::isfinite(scenario.plant.a2) &&
                    std::isfinite(scenario.plant.b0) && scenario.plant.b0 != 0.0))
      root.fail("motor", "its values give no finite plant (a1 = " + format_number(scenario.plant.a1) +
                             ", a2 = " + format_number(scenario.plant.a2) + ", b0 = " + format_number(scenario.plant.b0) +
                             "): check their magnitudes and units");
    if (auto model = root.optional_section("controller_model")) scenario.controller_model = read_plant(*model);
    if (auto truth = root.optional_section("truth")) scenario.truth = read_truth(*truth, scenario.axes());
    else scenario.truth.extras.assign(scenario.axes(), MotorExtras{});
    scenario.disturbance = read_disturbance(root, "disturbance");
    scenario.simulation = read_simulation(root.section("simulation"));
    if (auto controllers = root.optional_section("controllers")) read_controllers(*controllers, scenario.gains);
    root.finish();
    try {
      validate(scenario);
    } catch (const InputError& error) {
      root.rethrow_at_path(error);  // a check across keys, or one the reader left to the library
    }
  });
  return scenario;
}

Scenario load_scenario(const std::string& file) {
  return parse_scenario(read_text_file(file, max_yaml_file_bytes), file);
}

void load_gains(const std::string& file, ControllerGains& gains, std::optional<ControllerKind> used_for) {
  with_source(file, [&] {
    YamlSection root = YamlSection::load_file(file);
    ControllerGains updated = gains;
    YamlSection controllers = root.section("controllers");
    // A gains file that holds nothing, or not the controller it is given for, would silently
    // leave the scenario's gains in place.
    if (used_for && !controllers.has(std::string(to_string(*used_for))))
      root.fail("controllers", "holds no gains for the " + std::string(to_string(*used_for)) + " controller");
    if (read_controllers(controllers, updated) == 0) root.fail("controllers", "holds no controller's gains");
    root.finish();
    try {
      validate(updated);  // the checks across a law's gains, at the key they name
    } catch (const InputError& error) {
      root.rethrow_at_path(error);
    }
    gains = updated;
  });
}

ThirdOrderPlant load_plant(const std::string& file) {
  ThirdOrderPlant plant;
  with_source(file, [&] {
    YamlSection root = YamlSection::load_file(file);
    // Other top-level keys carry what produced the plant (fit, uncertainty) and are not needed here.
    plant = read_plant(root.section("plant"));
    // A plant whose fit left a coefficient undetermined (a standard error that is not a finite
    // number) is no model to control: identify refuses to write one, and a plant file edited or
    // written elsewhere is held to the same rule.
    if (std::optional<YamlSection> errors = root.optional_section("standard_errors")) {
      for (const char* coefficient : {"a0", "a1", "a2", "b0"}) {
        if (!errors->has(coefficient)) continue;
        try {
          (void)errors->number(coefficient, NumberRule::finite);
        } catch (const InputError&) {
          errors->fail(coefficient, "the fit did not determine this coefficient (its standard error is not a finite "
                                    "number); identify the plant from a record that excites it");
        }
      }
      errors->finish_ignoring_the_rest();
    }
    root.finish_ignoring_the_rest();
  });
  return plant;
}

}  // namespace fsmc::io
