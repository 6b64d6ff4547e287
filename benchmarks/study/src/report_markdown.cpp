// report.md, section by section. Every number comes from the StudyResult; the prose around it
// says how it was measured, never what it should be.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "fsmc/study/summary.hpp"
#include "printed.hpp"
#include "report_parts.hpp"

namespace fsmc::study::detail {

namespace {

//! The value and, when there is a nominal value to compare with (not 0), its change: "1.2e-4 (+35 %)".
std::string with_change(double value, double nominal) {
  std::string text = printed(value);
  if (nominal != 0.0) text += " (" + printed(100.0 * (value / nominal - 1.0), "%+.0f") + " %)";
  return text;
}

//! "diverged at t = 3.2 s (leg 2)"
std::string diverged(const RunFailure& failure) {
  return "diverged at t = " + printed(failure.time_s, "%.3g") + " s" +
         (failure.leg > 0 ? " (leg " + std::to_string(failure.leg) + ")" : std::string(" (legs apart)"));
}

//! A table row of every summary field, or the divergence across the row.
std::string metric_cells(const ControllerRun& run, const std::optional<RunSummary>& nominal) {
  std::string cells;
  if (run.failure) {
    cells = " " + diverged(*run.failure) + " |";
    for (std::size_t i = 1; i < summary_fields().size(); ++i) cells += " - |";
    return cells;
  }
  const RunSummary s = summarise(run.metrics);
  for (const SummaryField& field : summary_fields())
    cells += " " + with_change(s.*field.value, nominal ? (*nominal).*field.value : 0.0) + " |";
  return cells;
}

void gains_section(std::ostringstream& md, const StudyResult& r) {
  md << "## 2. The gains\n\n";
  if (r.yardstick) {
    std::string cases;
    for (const auto& c : r.tuning_cases) cases += (cases.empty() ? "`" : ", `") + c.first + "`";
    const Yardstick& y = *r.yardstick;
    md << "Every controller is tuned with the same objective, the same robust set and the same budget. The objective "
          "is the mean over the cases " << cases << " of J = iae / E_ref + " << printed(y.chatter_weight)
       << " chattering / C_ref + " << printed(y.saturation_weight)
       << " (share of samples at the actuator limit), with one yardstick for all: E_ref = " << printed(y.error)
       << " rad s and C_ref = " << printed(y.chattering) << " V/s are the iae and chattering of the paper's own design ("
       << y.controller << ") on the nominal case, so the paper's design costs " << printed(1.0 + y.chatter_weight)
       << " there. Budget: " << r.budget.tuning
       << " evaluations per controller (a global search, then a local one), seed " << r.seed << "; each Pareto point "
       << r.budget.pareto << " more. `fuzzy_paper` is the fuzzy law tuned as the paper means it: its spread is held "
          "at the paper's and its output scale bounded below so that the fuzzy term reaches D / b0 + epsilon = "
       << printed(r.paper_fuzzy_reach_v, "%.3g") << " V, as the switching term of eq. (4) does.\n\n"
       << "The cases the tuner saw (none of them judges a claim):\n\n";
    for (const auto& [name, description] : r.tuning_cases) md << "- `" << name << "`: " << description << "\n";
    md << "\n";
    std::string read;
    for (const ControllerStudy& c : r.controllers)
      if (!c.tuning) read += (read.empty() ? "`" : ", `") + c.name + "`";
    if (!read.empty())
      md << "Read from `--gains-dir` and not tuned: " << read << " (the table names each file); the others were tuned "
            "as above.\n\n";
  } else {
    md << "The gains were read, not tuned (`--gains-dir`); the source of each is below.\n\n";
  }
  md << table_head({"controller", "source", "evaluations", "cost at start", "cost tuned", "parameters"});
  for (const ControllerStudy& c : r.controllers) {
    md << "| " << c.name << " | " << c.gains_source << " | ";
    if (c.tuning) {
      md << c.tuning->search_result.evaluations << " | " << printed(c.tuning->start.cost) << " | " << printed(c.tuning->best.cost) << " | ";
      for (std::size_t i = 0; i < c.tuning->parameters.size(); ++i)
        md << (i ? ", " : "") << c.tuning->parameters[i].name << " = " << printed(c.tuning->best_values[i]);
    } else {
      md << " | | | ";
    }
    md << " |\n";
  }
  md << "\n";
}

std::vector<std::string> metric_columns(const std::string& first) {
  std::vector<std::string> columns = {first};
  for (const SummaryField& field : summary_fields()) columns.emplace_back(field.heading);
  return columns;
}

void nominal_section(std::ostringstream& md, const StudyResult& r) {
  md << "## 3. The paper case, on the truth\n\nJoint errors e = theta - theta_d (rad; iae and energy are the legs' mean, rms over "
        "the legs, max the worst leg), the end point's error |C - C_d| (mm), chattering (the legs' mean total "
        "variation of u per second), energy (integral of u^2), peak |u| and the share of samples at the limit.\n\n"
     << table_head(metric_columns("controller"));
  for (const ControllerStudy& c : r.controllers)
    md << "| " << c.name << " |" << metric_cells(c.runs.front(), std::nullopt) << "\n";
  md << "\n";
}

void robustness_section(std::ostringstream& md, const StudyResult& r) {
  md << "## 4. Robustness, on cases the tuner never saw\n\nEvery case runs on the truth; every controller keeps its "
        "design (its gains and the identified model). The cases, by family (`plant`: the truth changed; `model`: the "
        "truth as given and the controllers' model wrong, which is not a change of the object):\n\n";
  for (const StudyCase& c : r.cases)
    md << "- `" << c.name << "` (" << to_string(c.family) << "): " << c.description << "\n";
  md << "\nIn `position_only` the laws cannot read e' and e'': a steady-state Kalman observer on the identified model, "
        "with the disturbance as an extra random-walk state, estimates y', y'' and d from the encoder's angle. An "
        "observer and not Levant's robust exact differentiator, because the plant is known (identified), so nothing "
        "has to be differentiated: differentiating a quantised angle twice amplifies the quantum by 1/h^2, which the "
        "filter averages instead; and the estimated d removes the bias a load leaves in y''. Its price, dependence on "
        "the model, is what the `model_*` cases measure.\n\n"
     << "### max |e| relative to the nominal case\n\n";
  std::vector<std::string> columns = {"case"};
  for (const ControllerStudy& c : r.controllers) columns.push_back(c.name);
  md << table_head(columns);
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    md << "| " << r.cases[k].name << " |";
    for (const ControllerStudy& c : r.controllers) {
      const auto run = summarise(c.runs[k]);
      const auto nominal = summarise(c.runs.front());
      md << " " << (!run ? "diverged" : !nominal ? "-" : printed(run->joint_max / nominal->joint_max, "%.3g")) << " |";
    }
    md << "\n";
  }
  md << "\n";
  bool any_failure = false;
  for (const ControllerStudy& c : r.controllers)
    for (std::size_t k = 0; k < c.runs.size(); ++k)
      if (c.runs[k].failure) {
        if (!any_failure) md << "Runs that diverged (their rows below say when):\n\n";
        any_failure = true;
        md << "- " << c.name << " on `" << r.cases[k].name << "`: " << c.runs[k].failure->message << "\n";
      }
  if (any_failure) md << "\n";
  // Forward kinematics that did not settle is reported, never averaged into the end point's error.
  for (const ControllerStudy& c : r.controllers)
    for (std::size_t k = 0; k < c.runs.size(); ++k)
      if (!c.runs[k].failure && c.runs[k].metrics.unconverged_end_points > 0)
        md << "- " << c.name << " on `" << r.cases[k].name << "`: the end point was not found at "
           << c.runs[k].metrics.unconverged_end_points << " samples (the legs " << printed(c.runs[k].metrics.max_leg_mismatch_mm, "%.3g")
           << " mm apart at worst); its task-space errors there are forward kinematics' best fit\n";
  for (std::size_t k = 1; k < r.cases.size(); ++k) {
    md << "### " << r.cases[k].name << ": every metric, and its change from nominal\n\n"
       << table_head(metric_columns("controller"));
    for (const ControllerStudy& c : r.controllers)
      md << "| " << c.name << " |" << metric_cells(c.runs[k], summarise(c.runs.front())) << "\n";
    md << "\n";
  }
}

void verdict_section(std::ostringstream& md, const StudyResult& r, const std::vector<ClaimCheck>& claims) {
  md << "## 7. Verdict\n\n";
  if (r.yardstick) {
    struct Ranked {
      std::string name;
      double cost;
    };
    const Yardstick& y = *r.yardstick;
    std::vector<Ranked> ranking;
    for (const ControllerStudy& c : r.controllers) {
      const auto s = summarise(c.runs.front());
      ranking.push_back({c.name, s ? s->joint_iae / y.error + y.chatter_weight * s->chattering / y.chattering +
                                                  y.saturation_weight * s->saturated_fraction
                                            : std::numeric_limits<double>::infinity()});
    }
    std::stable_sort(ranking.begin(), ranking.end(), [](const Ranked& a, const Ranked& b) { return a.cost < b.cost; });
    md << "Overall, by the tuning's own objective on the paper case (lower is better; the paper's hand-picked design "
          "costs " << printed(1.0 + y.chatter_weight) << "): ";
    for (std::size_t i = 0; i < ranking.size(); ++i)
      md << (i ? ", " : "") << ranking[i].name << " "
         << (std::isinf(ranking[i].cost) ? std::string("(diverged)") : printed(ranking[i].cost, "%.3g"));
    md << ".\n\n";
  }
  md << "Each claim of the paper, the measure that tests it, and what the numbers say.\n\n";
  for (const ClaimCheck& claim : claims) {
    const char* judged = std::isnan(claim.fuzzy_ratio) ? "cannot be judged" : claim.supported ? "supported" : "not supported";
    md << "### \"" << claim.claim << "\": " << judged << "\n\n" << claim.measure << ".\n\n"
       << table_head({"controller", "ratio"});
    for (const auto& [name, ratio] : claim.ratios)
      md << "| " << name << " | " << printed(ratio) << " |\n";
    md << "\n" << claim.finding << "\n\n";
  }
}

}  // namespace

std::string table_head(const std::vector<std::string>& columns) {
  std::string head = "|", rule = "|";
  for (const std::string& c : columns) {
    head += " " + c + " |";
    rule += "---|";
  }
  return head + "\n" + rule + "\n";
}

std::string report_markdown(const StudyResult& r, const std::vector<ClaimCheck>& claims,
                            const std::vector<FigureEntry>& figures) {
  std::ostringstream md;
  md << "# Classic vs fuzzy sliding-mode control of the paper's parallel robot\n\n"
     << "Scenario `" << r.scenario.name << "`: the end point moves from (" << printed(1e3 * r.scenario.task_motion().start_m.x(), "%g")
     << ", " << printed(1e3 * r.scenario.task_motion().start_m.y(), "%g") << ") mm to (" << printed(1e3 * r.scenario.task_motion().end_m.x(), "%g")
     << ", " << printed(1e3 * r.scenario.task_motion().end_m.y(), "%g") << ") mm in "
     << printed(r.scenario.task_motion().duration_s) << " s under a disturbance of bound " << printed(r.scenario.disturbance.bound())
     << " rad/s^3 on every leg, each leg's controller at " << printed(1.0 / r.scenario.simulation.sample_time_s)
     << " Hz. Controllers: ";
  for (std::size_t i = 0; i < r.controllers.size(); ++i) md << (i ? ", " : "") << r.controllers[i].name;
  md << ". The simulated robot (the truth) is the `" << to_string(r.scenario.truth.kind)
     << "` truth; the controllers know only the model identified from experiments on it. The whole study took "
     << printed(r.time_s, "%.1f") << " s.\n\n";
  plant_section(md, r);
  gains_section(md, r);
  nominal_section(md, r);
  robustness_section(md, r);
  monte_carlo_section(md, r);
  matched_section(md, r);
  verdict_section(md, r, claims);
  assumptions_section(md, r);
  md << "## 9. Figures\n\n";
  if (figures.empty()) md << "None drawn (`benchmark --no-figures`, or no run to draw).\n\n";
  for (const FigureEntry& f : figures) md << "**" << f.caption << "**\n\n![" << f.caption << "](" << f.file << ")\n\n";
  return md.str();
}

}  // namespace fsmc::study::detail
