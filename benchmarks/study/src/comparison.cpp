#include "fsmc/study/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fsmc::study {

double percentile(std::vector<double> values, double q) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

std::vector<MonteCarloSpread> monte_carlo_spreads(const StudyResult& result) {
  std::vector<MonteCarloSpread> spreads;
  for (const ControllerStudy& c : result.controllers) {
    MonteCarloSpread s{.controller = c.name, .truths = c.monte_carlo.size()};
    std::vector<double> error, chattering, peak;
    for (const std::optional<RunSummary>& run : c.monte_carlo) {
      if (!run) {
        ++s.diverged;
        continue;
      }
      error.push_back(run->joint_max);
      chattering.push_back(run->chattering);
      peak.push_back(run->peak_u);
    }
    s.max_error_rad = {percentile(error, 0.5), percentile(error, 0.95)};
    s.chattering_v_s = {percentile(chattering, 0.5), percentile(chattering, 0.95)};
    s.peak_u_v = {percentile(peak, 0.5), percentile(peak, 0.95)};
    spreads.push_back(s);
  }
  return spreads;
}

HeldOutFront held_out_front(const ControllerStudy& controller) {
  std::vector<HeldOutPoint> points;
  for (const HeldOutPoint& p : controller.held_out_front)
    if (!p.diverged && p.chattering > 0.0 && p.iae > 0.0) points.push_back(p);
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.chattering < b.chattering; });
  HeldOutFront front{.controller = controller.name};
  for (const HeldOutPoint& p : points) {
    front.chattering.push_back(p.chattering);
    front.iae.push_back(p.iae);
  }
  return front;
}

std::optional<double> iae_at(const HeldOutFront& front, double chattering) {
  const std::vector<double>& c = front.chattering;
  if (c.empty() || chattering < c.front() || chattering > c.back()) return std::nullopt;
  if (c.size() == 1) return front.iae.front();
  const auto upper = static_cast<std::size_t>(std::upper_bound(c.begin(), c.end(), chattering) - c.begin());
  const std::size_t hi = std::min(upper, c.size() - 1);
  const std::size_t lo = hi - 1;
  if (c[hi] == c[lo]) return std::min(front.iae[lo], front.iae[hi]);
  const double s = (std::log(chattering) - std::log(c[lo])) / (std::log(c[hi]) - std::log(c[lo]));
  return std::exp(std::log(front.iae[lo]) + s * (std::log(front.iae[hi]) - std::log(front.iae[lo])));
}

MatchedComparison matched_comparison(const StudyResult& result, std::size_t levels) {
  std::vector<HeldOutFront> fronts;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const ControllerStudy& c : result.controllers) {
    fronts.push_back(held_out_front(c));
    if (!fronts.back().chattering.empty()) {
      lo = std::min(lo, fronts.back().chattering.front());
      hi = std::max(hi, fronts.back().chattering.back());
    }
  }
  MatchedComparison out;
  if (!(hi > 0.0) || levels < 2) return out;
  const HeldOutFront* fuzzy = nullptr;
  const HeldOutFront* boundary = nullptr;
  for (const HeldOutFront& f : fronts) {
    if (f.controller == "fuzzy") fuzzy = &f;
    if (f.controller == "boundary") boundary = &f;
  }
  for (std::size_t k = 0; k < levels; ++k) {
    const double c = std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * static_cast<double>(k) /
                                                 static_cast<double>(levels - 1));
    MatchedLevel level{.chattering = c};
    for (const HeldOutFront& f : fronts)
      if (const auto iae = iae_at(f, c)) level.iae.emplace_back(f.controller, *iae);
    out.levels.push_back(std::move(level));
  }
  // Dominance is read on the two fronts' shared range, sampled as finely as the levels.
  if (fuzzy && boundary && !fuzzy->chattering.empty() && !boundary->chattering.empty()) {
    const double from = std::max(fuzzy->chattering.front(), boundary->chattering.front());
    const double to = std::min(fuzzy->chattering.back(), boundary->chattering.back());
    if (from <= to)
      for (std::size_t k = 0; k < levels; ++k) {
        const double c = levels == 1 || from == to
                             ? from
                             : std::exp(std::log(from) + (std::log(to) - std::log(from)) * static_cast<double>(k) /
                                                             static_cast<double>(levels - 1));
        ++out.shared_levels;
        if (*iae_at(*fuzzy, c) < *iae_at(*boundary, c)) out.fuzzy_better_than_boundary.push_back(c);
      }
  }
  return out;
}

}  // namespace fsmc::study
