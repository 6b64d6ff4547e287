// write_study: the report, the machine-readable results, the traces and the figures, staged in a
// sibling folder and moved into place only when everything is written.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsmc/io/plot.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/study/study.hpp"
#include "fsmc/study/summary.hpp"
#include "fsmc/study/verdict.hpp"

namespace fsmc::study {

namespace {

namespace fs = std::filesystem;

std::string number(double x, const char* format = "%.4g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

nlohmann::json plant_json(const ThirdOrderPlant& p) {
  return {{"a0", p.a0}, {"a1", p.a1}, {"a2", p.a2}, {"b0", p.b0}};
}

nlohmann::json summary_json(const RunSummary& s) {
  return {{"joint_iae_rad_s", s.joint_iae}, {"joint_rms_rad", s.joint_rms}, {"joint_max_abs_error_rad", s.joint_max},
          {"task_iae_mm_s", s.task_iae},    {"task_rms_mm", s.task_rms},     {"task_max_abs_error_mm", s.task_max},
          {"chattering_v_s", s.chattering}, {"energy_v2_s", s.energy},       {"peak_u_v", s.peak_u},
          {"saturated_fraction", s.saturated_fraction}};
}

nlohmann::json results_json(const StudyResult& r, const std::vector<ClaimCheck>& claims) {
  nlohmann::json j;
  j["scenario"] = r.scenario.name;
  j["plant"] = {{"formula", plant_json(r.identification.formula)}, {"controllers_model", plant_json(r.model)}};
  for (const MotorExperimentFit& fit : r.identification.fits)
    j["plant"]["fits"][fit.experiment] = {{"plant", plant_json(fit.result.plant)},
                                          {"fit_percent", fit.result.fit_percent},
                                          {"formula_fit_percent", fit.formula_fit_percent}};
  for (const StudyCase& c : r.cases) j["cases"].push_back({{"name", c.name}, {"description", c.description}});
  for (const ControllerStudy& c : r.controllers) {
    nlohmann::json controller;
    controller["gains_source"] = c.gains_source;
    if (c.tuning) {
      controller["tuning"] = {{"evaluations", c.tuning->evaluations},
                              {"start_cost", c.tuning->start.cost},
                              {"best_cost", c.tuning->best.cost},
                              {"parameters", nlohmann::json::object()}};
      for (std::size_t i = 0; i < c.tuning->parameters.size(); ++i)
        controller["tuning"]["parameters"][c.tuning->parameters[i].name] = c.tuning->best_values[i];
    }
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      nlohmann::json run = io::to_json(c.runs[i].metrics);
      run["summary"] = summary_json(summarise(c.runs[i].metrics));
      controller["cases"][r.cases[i].name] = std::move(run);
    }
    if (c.pareto) controller["pareto"] = {{"error", c.pareto->error}, {"chattering_v_s", c.pareto->chattering}};
    j["controllers"][std::string(to_string(c.kind))] = std::move(controller);
  }
  for (const ClaimCheck& claim : claims)
    j["verdict"].push_back({{"claim", claim.claim}, {"measure", claim.measure}, {"fuzzy_ratio", claim.fuzzy_ratio},
                            {"threshold", claim.threshold}, {"supported", claim.supported}});
  return j;
}

std::string report_markdown(const StudyResult& r, const std::vector<ClaimCheck>& claims,
                            const std::vector<std::string>& figures) {
  std::ostringstream md;
  md << "# Classic vs fuzzy sliding-mode control of the paper's parallel robot\n\n"
     << "Scenario `" << r.scenario.name << "`: the end point moves from (250, 250) mm to (300, 300) mm in "
     << number(r.scenario.motion.duration_s) << " s under a disturbance of bound "
     << number(r.scenario.disturbance.bound()) << " rad/s^3 on every leg, each leg's controller at "
     << number(1.0 / r.scenario.simulation.sample_time_s) << " Hz.\n\n";

  md << "## 1. The plant\n\nThe servo identified from the full-order motor model (current loop, back-EMF), beside "
        "the analytic reduction. The controllers use the PRBS fit.\n\n"
     << "| plant | a0 | a1 | a2 | b0 | fit to its record (%) | formula's fit (%) |\n|---|---|---|---|---|---|---|\n"
     << "| formula | " << number(r.identification.formula.a0) << " | " << number(r.identification.formula.a1, "%.7g")
     << " | " << number(r.identification.formula.a2, "%.7g") << " | " << number(r.identification.formula.b0, "%.7g")
     << " | | |\n";
  for (const MotorExperimentFit& fit : r.identification.fits)
    md << "| " << fit.experiment << " fit | " << number(fit.result.plant.a0) << " | " << number(fit.result.plant.a1, "%.7g")
       << " | " << number(fit.result.plant.a2, "%.7g") << " | " << number(fit.result.plant.b0, "%.7g") << " | "
       << number(fit.result.fit_percent, "%.6f") << " | " << number(fit.formula_fit_percent, "%.6f") << " |\n";

  md << "\n## 2. The gains\n\nEvery controller is tuned with the same objective (iae + 0.1 chattering, relative to its "
        "starting gains), the same robust set (nominal, model +-20 %, disturbance x2, measurement noise) and the same "
        "budget.\n\n| controller | source | tuned parameters |\n|---|---|---|\n";
  for (const ControllerStudy& c : r.controllers) {
    md << "| " << to_string(c.kind) << " | " << c.gains_source << " | ";
    if (c.tuning)
      for (std::size_t i = 0; i < c.tuning->parameters.size(); ++i)
        md << c.tuning->parameters[i].name << " = " << number(c.tuning->best_values[i]) << " ";
    md << "|\n";
  }

  md << "\n## 3. Nominal case\n\n| controller | iae (rad s) | rms (rad) | max abs e (rad) | task rms (mm) | task max "
        "(mm) | chattering (V/s) | energy (V^2 s) | peak abs u (V) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ControllerStudy& c : r.controllers) {
    const RunSummary s = summarise(c.runs.front().metrics);
    md << "| " << to_string(c.kind) << " | " << number(s.joint_iae) << " | " << number(s.joint_rms) << " | "
       << number(s.joint_max) << " | " << number(s.task_rms) << " | " << number(s.task_max) << " | "
       << number(s.chattering) << " | " << number(s.energy) << " | " << number(s.peak_u) << " |\n";
  }

  md << "\n## 4. Robustness\n\nmax |e| (rad) in each case, and its change from nominal; chattering (V/s) in "
        "brackets.\n\n| case |";
  for (const ControllerStudy& c : r.controllers) md << " " << to_string(c.kind) << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < r.controllers.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    md << "| " << r.cases[k].name << " |";
    for (const ControllerStudy& c : r.controllers) {
      const RunSummary s = summarise(c.runs[k].metrics);
      const RunSummary n = summarise(c.runs.front().metrics);
      md << " " << number(s.joint_max);
      if (k > 0) md << " (" << number(100.0 * (s.joint_max / n.joint_max - 1.0), "%+.0f") << " %)";
      md << " [" << number(s.chattering, "%.3g") << "] |";
    }
    md << "\n";
  }
  md << "\n";
  for (const StudyCase& c : r.cases) md << "- `" << c.name << "`: " << c.description << "\n";

  md << "\n## 5. Verdict\n\nEach claim of the paper, the measure that tests it, and what the numbers say.\n\n";
  for (const ClaimCheck& claim : claims) {
    md << "### \"" << claim.claim << "\"\n\n" << claim.measure << ".\n\n| controller | ratio |\n|---|---|\n";
    for (const auto& [name, ratio] : claim.ratios) md << "| " << name << " | " << number(ratio) << " |\n";
    md << "\n" << claim.finding << "\n\n";
  }

  md << "## 6. Figures\n\n";
  for (const std::string& f : figures) md << "- [" << f << "](" << f << ")\n";
  return md.str();
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(file.string() + ": cannot write the file");
}

}  // namespace

std::vector<std::string> write_study(const StudyResult& r, const fs::path& out) {
  const fs::path staging = out.string() + ".partial-" + std::to_string(::getpid());
  std::error_code ignored;
  fs::remove_all(staging, ignored);
  fs::create_directories(staging / "figures");
  fs::create_directories(staging / "traces");
  std::vector<std::string> files;
  try {
    std::vector<ControllerRun> nominal;
    for (const ControllerStudy& c : r.controllers) {
      nominal.push_back(c.runs.front());
      const std::string csv = "traces/" + std::string(to_string(c.kind)) + ".csv";
      write_text(staging / csv, io::trace_to_csv(c.runs.front().trace));
      files.push_back(csv);
    }
    std::vector<ControllerRun> classic_and_fuzzy;
    for (const ControllerRun& run : nominal)
      if (run.controller == "classic" || run.controller == "fuzzy") classic_and_fuzzy.push_back(run);

    std::vector<std::pair<std::string, io::Figure>> figures = {
        {"figures/fig6_task_velocity.png", task_velocity_figure(nominal)},
        {"figures/fig7_limb_A1B1C.png", limb_tracking_figure(classic_and_fuzzy, 0)},
        {"figures/fig8_limb_A2B2C.png", limb_tracking_figure(classic_and_fuzzy, 1)},
        {"figures/fig9_limb_A3B3C.png", limb_tracking_figure(classic_and_fuzzy, 2)},
        {"figures/tracking_errors.png", tracking_error_figure(nominal)},
        {"figures/control_u.png", control_figure(nominal, 5.0, 0.05)},
        {"figures/sliding_variable.png", surface_figure(nominal, 5.0, 0.05)},
        {"figures/path.png", path_figure(nominal, r.scenario.geometry)}};
    for (const ControllerStudy& c : r.controllers)
      if (c.kind == ControllerKind::fuzzy)
        figures.emplace_back("figures/fuzzy_map.png", fuzzy_map_figure(c.gains.fuzzy, c.gains.classic, r.model.b0));
    std::vector<ParetoFront> fronts;
    for (const ControllerStudy& c : r.controllers)
      if (c.pareto && !c.pareto->error.empty()) fronts.push_back(*c.pareto);
    if (!fronts.empty()) figures.emplace_back("figures/pareto.png", pareto_figure(fronts, "iae (rad s)"));

    std::vector<std::string> figure_files;
    for (const auto& [name, figure] : figures) {
      io::render_png(figure, staging / name);
      figure_files.push_back(name);
    }
    files.insert(files.end(), figure_files.begin(), figure_files.end());

    const std::vector<ClaimCheck> claims = check_claims(r);
    write_text(staging / "results.json", results_json(r, claims).dump(2) + "\n");
    write_text(staging / "report.md", report_markdown(r, claims, figure_files));
    files.push_back("results.json");
    files.push_back("report.md");

    fs::remove_all(out, ignored);
    fs::create_directories(out.parent_path().empty() ? fs::path(".") : out.parent_path());
    fs::rename(staging, out);
  } catch (...) {
    fs::remove_all(staging, ignored);
    throw;
  }
  return files;
}

}  // namespace fsmc::study
