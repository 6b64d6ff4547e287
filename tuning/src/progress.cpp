#include "fsmc/tuning/progress.hpp"

#include <algorithm>
#include <cmath>

namespace fsmc::tuning {

std::string format_progress(const SearchProgress& p, bool bar, int bar_width) {
  char numbers[160];
  const char* goal = p.best_feasible ? "" : " (misses a goal)";
  if (bar) {
    const double share = p.max_evaluations > 0 ? std::clamp(double(p.evaluations) / p.max_evaluations, 0.0, 1.0) : 0.0;
    const int width = std::max(bar_width, 1);
    const int filled = static_cast<int>(std::lround(share * width));
    std::string line = std::string(p.stage) + " [" + std::string(static_cast<std::size_t>(filled), '#') +
                       std::string(static_cast<std::size_t>(width - filled), '.') + "] ";
    std::snprintf(numbers, sizeof numbers, "%4d/%d  best %.6g%s  %.1f s, ~%.1f s left", p.evaluations,
                  p.max_evaluations, p.best_cost, goal, p.elapsed_s, p.remaining_s);
    return line + numbers;
  }
  std::snprintf(numbers, sizeof numbers, " %d/%d evaluations, best %.6g%s, %.1f s elapsed, ~%.1f s left",
                p.evaluations, p.max_evaluations, p.best_cost, goal, p.elapsed_s, p.remaining_s);
  return "tune: " + std::string(p.stage) + numbers;
}

void ProgressPrinter::operator()(const SearchProgress& progress) {
  const std::string line = format_progress(progress, terminal_);
  if (terminal_)
    std::fprintf(stream_, "\r%s\033[K%s", line.c_str(), progress.finished ? "\n" : "");
  else
    std::fprintf(stream_, "%s\n", line.c_str());
  std::fflush(stream_);
}

}  // namespace fsmc::tuning
