#include "mechanism_yaml.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/mechanisms/axes.hpp"
#include "fsmc/core/mechanisms/planar_3rrr.hpp"
#include "fsmc/io/reference_csv.hpp"

namespace fsmc::io {

namespace {

constexpr double millimetre = 1e-3;

Vec2 point_mm(YamlSection& section, const std::string& key) {
  const auto xy = section.numbers(key, 2);
  return {xy[0] * millimetre, xy[1] * millimetre};
}

//! The planar robot's legs, in a `geometry:` section or a planar_3rrr `mechanism:` section (its
//! kind already read).
RobotGeometry read_legs(YamlSection& section) {
  auto legs = section.sections("legs");
  if (legs.size() != 3) section.fail("legs", "expected 3 legs, got " + std::to_string(legs.size()));
  RobotGeometry geometry;
  for (std::size_t i = 0; i < 3; ++i) {
    YamlSection& leg = legs[i];
    LegGeometry& g = geometry.legs[i];
    g.base_m = point_mm(leg, "base_mm");
    g.proximal_m = leg.number("proximal_mm", NumberRule::positive) * millimetre;
    g.distal_m = leg.number("distal_mm", NumberRule::positive) * millimetre;
    g.elbow = leg.integer("elbow");
    if (g.elbow != 1 && g.elbow != -1) leg.fail("elbow", "expected 1 or -1, got " + std::to_string(g.elbow));
    leg.finish();
  }
  section.finish();
  return geometry;
}

// Each kind's own keys after `kind:`; the overload for a new kind goes here.
void read_spec(YamlSection& section, Planar3rrrSpec& spec) { spec.geometry = read_legs(section); }

void read_spec(YamlSection& section, AxesSpec& spec) {
  const int count = section.integer("count");
  if (count < 1 || static_cast<std::size_t>(count) > AxesSpec::max_axes)
    section.fail("count", "expected a whole number from 1 to " + std::to_string(AxesSpec::max_axes) + ", got " +
                              std::to_string(count));
  spec.count = static_cast<std::size_t>(count);
  section.finish();
}

//! The default parameters of `kind`, then the section's.
MechanismSpec read_kind(YamlSection& section, MechanismKind kind) {
  MechanismSpec spec = default_spec(kind);
  std::visit([&](auto& s) { read_spec(section, s); }, spec);
  return spec;
}

//! The keys every motion has: when it moves, for how long, on which time scaling.
template <class Timed>
void read_timing(YamlSection& section, Timed& motion) {
  motion.duration_s = section.number("duration_s", NumberRule::positive);
  motion.rest_before_s = section.number("rest_before_s", NumberRule::non_negative);
  motion.rest_after_s = section.number("rest_after_s", NumberRule::non_negative);
  motion.time_scaling = section.word("time_scaling", parse_enum<TimeScaling>);
  section.finish();
}

}  // namespace

MechanismSpec read_mechanism(YamlSection& root) {
  if (root.has("mechanism")) {
    if (root.has("geometry"))
      root.fail("geometry", "give the robot once: in mechanism: (kind: planar_3rrr, legs: ...) or in geometry:");
    YamlSection section = root.section("mechanism");
    return read_kind(section, section.word("kind", parse_enum<MechanismKind>));
  }
  root.allow("mechanism");
  if (!root.has("geometry")) {
    root.allow("geometry");
    return MechanismSpec{};
  }
  YamlSection geometry = root.section("geometry");
  return Planar3rrrSpec{.geometry = read_legs(geometry)};
}

namespace {

//! `motion: {file: ...}`: a recorded reference, its path relative to the scenario's folder.
RecordedMotion read_recorded(YamlSection& section, const MechanismSpec& spec) {
  namespace fs = std::filesystem;
  fs::path file = section.text("file");
  if (file.is_relative()) file = fs::path(section.source()).parent_path() / file;
  std::error_code ignored;
  if (!fs::is_regular_file(file, ignored))
    section.fail("file", "no file '" + file.string() + "' (a relative path is the scenario's folder's)");
  ReferenceRecordOptions options;
  const auto optional_text = [&](const std::string& key, std::string& value) {
    if (section.has(key)) value = section.text(key);
    else section.allow(key);
  };
  optional_text("columns", options.columns);
  optional_text("units", options.units);
  options.quantum = section.optional_number("quantum", NumberRule::non_negative).value_or(0.0);
  options.noise_rms = section.optional_number("noise_rms", NumberRule::non_negative).value_or(0.0);
  section.finish();
  const std::shared_ptr<const Mechanism> mechanism = make_mechanism(spec);
  try {
    return load_reference_csv(file.string(), mechanism->axes(), mechanism->has_end_point(), options);
  } catch (const InputError& error) {
    // An option's value ("motion.units: y: ..."): at its line here; else the record's own line.
    const std::string& key = error.place().key;
    const std::string what = error.what();
    if (key.rfind("motion.", 0) == 0 && what.rfind(key + ": ", 0) == 0)
      section.fail(key.substr(7), what.substr(key.size() + 2));
    throw;
  }
}

//! `motion: {waypoints: [[...], ...]}` per axis, or `waypoints_mm: [[x, y], ...]` for the end point,
//! with one duration for every segment (duration_s) or one each (durations_s).
WaypointMotion read_waypoints(YamlSection& section) {
  WaypointMotion motion;
  motion.task_space = section.has("waypoints_mm");
  if (motion.task_space && section.has("waypoints"))
    section.fail("waypoints", "give the waypoints once: per axis (waypoints) or of the end point (waypoints_mm)");
  section.allow("waypoints");
  section.allow("waypoints_mm");
  motion.points = section.number_lists(motion.task_space ? "waypoints_mm" : "waypoints");
  if (motion.task_space)
    for (auto& point : motion.points)
      for (double& v : point) v *= millimetre;
  const std::size_t segments = motion.points.size() > 1 ? motion.points.size() - 1 : 1;
  if (section.has("duration_s") == section.has("durations_s"))
    section.fail("durations_s", "give duration_s (every segment's) or durations_s (one per segment), one of the two");
  section.allow("duration_s");
  section.allow("durations_s");
  if (section.has("duration_s")) motion.durations_s.assign(segments, section.number("duration_s", NumberRule::positive));
  else motion.durations_s = section.number_list("durations_s");
  motion.dwell_s = section.optional_number("dwell_s", NumberRule::non_negative).value_or(0.0);
  motion.rest_before_s = section.number("rest_before_s", NumberRule::non_negative);
  motion.rest_after_s = section.number("rest_after_s", NumberRule::non_negative);
  motion.time_scaling = section.word("time_scaling", parse_enum<TimeScaling>);
  section.finish();
  return motion;
}

}  // namespace

Motion read_motion(YamlSection section, const MechanismSpec& spec) {
  if (section.has("file")) return read_recorded(section, spec);
  section.allow("file");
  if (section.has("waypoints") || section.has("waypoints_mm")) return read_waypoints(section);
  if (section.has("start") || section.has("end")) {
    JointMotion motion;
    motion.start = section.number_list("start");
    motion.end = section.number_list("end");
    read_timing(section, motion);
    return motion;
  }
  PointToPointMotion motion;
  motion.start_m = point_mm(section, "start_mm");
  motion.end_m = point_mm(section, "end_mm");
  read_timing(section, motion);
  return motion;
}

}  // namespace fsmc::io
