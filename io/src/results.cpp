#include "fsmc/io/results.hpp"

#include <array>

namespace fsmc::io {

std::string trace_to_csv(const Trace& trace, std::size_t every) {
  if (every == 0) every = 1;
  // The end point's columns only for a mechanism that has one (not for independent axes).
  const bool end_point = !trace.task_actual_m.empty();
  std::string csv = end_point ? "t_s,leg,theta_d_rad,theta_rad,e_rad,s,u_v,x_d_mm,y_d_mm,x_mm,y_mm\n"
                              : "t_s,axis,theta_d_rad,theta_rad,e_rad,s,u_v\n";
  csv.reserve(trace.size() / every * trace.legs.size() * 160);
  auto field = [&csv](double value) {
    csv += ',';
    csv += format_number(value);
  };
  for (std::size_t k = 0; k < trace.size(); ++k) {
    if (k % every != 0 && k + 1 != trace.size()) continue;
    for (std::size_t leg = 0; leg < trace.legs.size(); ++leg) {
      const LegTrace& l = trace.legs[leg];
      csv += format_number(trace.time_s()[k]);
      csv += ',';
      csv += std::to_string(leg + 1);
      field(l.reference[k]);
      field(l.position[k]);
      field(l.error[k]);
      field(l.surface[k]);
      field(l.u[k]);
      if (end_point) {
        field(1e3 * trace.task_desired_m()[k].x());
        field(1e3 * trace.task_desired_m()[k].y());
        field(1e3 * trace.task_actual_m[k].x());
        field(1e3 * trace.task_actual_m[k].y());
      }
      csv += '\n';
    }
  }
  return csv;
}

nlohmann::json to_json(const ThirdOrderPlant& p) { return {{"a0", p.a0}, {"a1", p.a1}, {"a2", p.a2}, {"b0", p.b0}}; }

nlohmann::json to_json(const ErrorMetrics& m) {
  return {{"iae", m.iae}, {"ise", m.ise}, {"itae", m.itae}, {"rms", m.rms}, {"max_abs_error", m.max_abs_error}};
}

nlohmann::json to_json(const LegMetrics& m) {
  nlohmann::json j = to_json(m.error);
  j["chattering"] = m.chattering;
  j["energy"] = m.energy;
  j["peak_u"] = m.peak_u;
  j["saturated_fraction"] = m.saturated_fraction;
  return j;
}

nlohmann::json to_json(const Metrics& m) {
  nlohmann::json legs = nlohmann::json::array();
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    nlohmann::json leg = to_json(m.legs[i]);
    leg["leg"] = i + 1;
    legs.push_back(std::move(leg));
  }
  // Independent axes have no end point: only their own metrics apply.
  if (!m.task_mm) return {{"legs", std::move(legs)}};
  return {{"legs", std::move(legs)},
          {"task_space_mm", to_json(*m.task_mm)},
          // How well the three angles meet at one end point, and what three actuators on two
          // degrees of freedom spend pushing against each other (0 for independent legs).
          {"max_leg_mismatch_mm", m.max_leg_mismatch_mm},
          {"unconverged_end_points", m.unconverged_end_points},
          {"internal_torque_rms_n_m", m.internal_torque_rms_nm},
          {"internal_joule_j", m.internal_joule_j}};
}

}  // namespace fsmc::io
