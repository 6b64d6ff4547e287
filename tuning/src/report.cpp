#include "fsmc/tuning/report.hpp"

#include "fsmc/core/format_number.hpp"

namespace fsmc::tuning {

namespace {

void field(std::string& row, double value) {
  row += ',';
  row += format_number(value);
}

void field(std::string& row, bool value) { row += value ? ",1" : ",0"; }

void values(std::string& row, const std::vector<double>& v) {
  for (double x : v) field(row, x);
  row += '\n';
}

std::string header(const char* columns, const std::vector<std::string>& names) {
  std::string h = columns;
  for (const std::string& n : names) {
    h += ',';
    h += n;
  }
  h += '\n';
  return h;
}

}  // namespace

std::string history_csv(const TuningResult& r) {
  std::vector<std::string> names;
  for (const Parameter& p : r.parameters) names.push_back(p.name);
  std::string csv = header(
      "evaluation,stage,cost,error_ratio,chatter_ratio,error_term,chatter_term,penalty,max_abs_error,peak_u_v,"
      "diverged,feasible,best_cost",
      names);
  for (const HistoryEntry& h : r.history) {
    const Evaluation& e = h.evaluation;
    csv += std::to_string(h.index);
    csv += ',';
    csv += h.stage;
    for (double x : {e.cost, e.error_ratio, e.chatter_ratio, e.error_term, e.chatter_term, e.penalty, e.max_abs_error,
                     e.peak_u})
      field(csv, x);
    field(csv, e.diverged);
    field(csv, e.feasible);
    field(csv, h.best_cost);
    values(csv, h.values);
  }
  return csv;
}

std::string pareto_csv(const ParetoResult& r) {
  std::string csv = header(
      "point,chatter_weight,error_weight,error_ratio,chatter_ratio,error,chattering_v_s,feasible,dominated,"
      "evaluations,time_s",
      r.parameter_names);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const ParetoPoint& p = r.points[i];
    csv += std::to_string(i + 1);
    for (double x : {p.chatter_weight, p.error_weight, p.error_ratio, p.chatter_ratio, p.error_ratio * r.error_reference,
                     p.chatter_ratio * r.chatter_reference})
      field(csv, x);
    field(csv, p.feasible);
    field(csv, p.dominated);
    csv += ',';
    csv += std::to_string(p.evaluations);
    field(csv, p.time_s);
    values(csv, p.values);
  }
  return csv;
}

std::string front_csv(const ParetoResult& r) {
  std::string csv = header("error_ratio,chatter_ratio,error,chattering_v_s,sweep_point,evaluation", r.parameter_names);
  for (const FrontPoint& f : r.front) {
    csv += format_number(f.error_ratio);
    for (double x : {f.chatter_ratio, f.error_ratio * r.error_reference, f.chatter_ratio * r.chatter_reference})
      field(csv, x);
    csv += ',';
    csv += std::to_string(f.sweep_point + 1);
    csv += ',';
    csv += std::to_string(f.evaluation);
    values(csv, f.values);
  }
  return csv;
}

}  // namespace fsmc::tuning
