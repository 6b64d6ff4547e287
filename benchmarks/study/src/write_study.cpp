// write_study: the report, the machine-readable results, the traces and the figures, staged in
// the output folder's staging folder and published with one rename when everything is written
// (io::OutputFolder: a failure or a kill leaves the old result as it was).
#include <algorithm>
#include <filesystem>

#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/plot.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/study/study.hpp"
#include "fsmc/study/verdict.hpp"
#include "report_parts.hpp"

namespace fsmc::study {

std::vector<std::string> write_study(const StudyResult& r, io::OutputFolder& out, bool draw_figures) {
  std::vector<std::string> files;
  // The figures and traces show the paper case of every controller that completed it.
  std::vector<ControllerRun> nominal;
  for (const ControllerStudy& c : r.controllers) {
    if (c.runs.front().failure) continue;
    nominal.push_back(c.runs.front());
    const std::string csv = "traces/" + c.name + ".csv";
    out.write(csv, io::trace_to_csv(c.runs.front().trace));
    files.push_back(csv);
  }
  std::vector<ControllerRun> classic_and_fuzzy;
  for (const ControllerRun& run : nominal)
    if (run.controller == "classic" || run.controller == "fuzzy") classic_and_fuzzy.push_back(run);

  struct Planned {
    detail::FigureEntry entry;
    io::Figure figure;
  };
  std::vector<Planned> figures = {
      {{"figures/fig6_task_velocity.png", "Fig. 6: X and Y velocity of the end point, desired and actual"},
       task_velocity_figure(nominal)},
      {{"figures/fig7_limb_A1B1C.png", "Fig. 7: limb A1B1C, desired and actual angle, classic and fuzzy SMC"},
       limb_tracking_figure(classic_and_fuzzy, 0)},
      {{"figures/fig8_limb_A2B2C.png", "Fig. 8: limb A2B2C, desired and actual angle, classic and fuzzy SMC"},
       limb_tracking_figure(classic_and_fuzzy, 1)},
      {{"figures/fig9_limb_A3B3C.png", "Fig. 9: limb A3B3C, desired and actual angle, classic and fuzzy SMC"},
       limb_tracking_figure(classic_and_fuzzy, 2)},
      {{"figures/tracking_errors.png", "Tracking error of every limb, every controller"}, tracking_error_figure(nominal)},
      {{"figures/control_u.png", "The command u of limb A1B1C, and a 50 ms zoom that shows chattering"},
       control_figure(nominal, 5.0, 0.05)},
      {{"figures/sliding_variable.png", "The sliding variable S of limb A1B1C on each law's own surface (its tuned c0, c1; PID: "
                                        "classic SMC's), and the same zooms"},
       surface_figure(nominal, 5.0, 0.05)},
      {{"figures/path.png", "The end point's path in the workspace, and its distance from the desired point"},
       path_figure(nominal, r.scenario.geometry())}};
  for (const ControllerStudy& c : r.controllers)
    if (c.name == "fuzzy")
      figures.push_back({{"figures/fuzzy_map.png", "The tuned fuzzy law: membership functions and u_fuzz(S)"},
                         fuzzy_map_figure(c.gains.fuzzy, c.gains.classic, r.model.b0)});
  std::vector<ParetoFront> fronts;
  for (const ControllerStudy& c : r.controllers)
    if (c.pareto && !c.pareto->error.empty()) fronts.push_back(*c.pareto);
  if (!fronts.empty())
    figures.push_back({{"figures/pareto.png", "Pareto fronts: tracking error against chattering, every controller"},
                       pareto_figure(fronts, "iae, mean over the robust set (rad s)")});

  std::vector<detail::FigureEntry> entries;
  std::vector<io::Figure> drawn;
  if (!draw_figures) figures.clear();
  for (Planned& planned : figures) {
    // A figure of runs that all diverged has nothing to draw; the report's tables say why.
    const bool has_data = std::any_of(planned.figure.panels.begin(), planned.figure.panels.end(), [](const io::PlotPanel& p) {
      return std::any_of(p.series.begin(), p.series.end(), [](const io::PlotSeries& s) { return !s.x.empty(); });
    });
    if (!has_data) continue;
    entries.push_back(planned.entry);
    drawn.push_back(std::move(planned.figure));
  }
  const std::vector<std::string> pngs = io::render_png_bytes(drawn);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    out.write(entries[i].file, pngs[i]);
    files.push_back(entries[i].file);
  }

  const std::vector<ClaimCheck> claims = check_claims(r);
  out.write("results.json", detail::results_json(r, claims).dump(2) + "\n");
  out.write("report.md", detail::report_markdown(r, claims, entries));
  files.push_back("results.json");
  files.push_back("report.md");

  out.publish();
  return files;
}

}  // namespace fsmc::study
