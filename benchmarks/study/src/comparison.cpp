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
  constexpr double widening = 1.1;
  if (c.empty() || chattering < c.front() / widening || chattering > c.back() * widening) return std::nullopt;
  if (chattering <= c.front()) return front.iae.front();
  if (chattering >= c.back()) return front.iae.back();
  const auto upper = static_cast<std::size_t>(std::upper_bound(c.begin(), c.end(), chattering) - c.begin());
  const std::size_t hi = std::min(upper, c.size() - 1);
  const std::size_t lo = hi - 1;
  if (c[hi] == c[lo]) return std::min(front.iae[lo], front.iae[hi]);
  const double s = (std::log(chattering) - std::log(c[lo])) / (std::log(c[hi]) - std::log(c[lo]));
  return std::exp(std::log(front.iae[lo]) + s * (std::log(front.iae[hi]) - std::log(front.iae[lo])));
}

namespace {

//! How many of `b`'s points some point of `a` dominates.
std::size_t dominated(const HeldOutFront& a, const HeldOutFront& b) {
  std::size_t count = 0;
  for (std::size_t j = 0; j < b.chattering.size(); ++j)
    for (std::size_t i = 0; i < a.chattering.size(); ++i) {
      const bool no_worse = a.chattering[i] <= b.chattering[j] && a.iae[i] <= b.iae[j];
      const bool better = a.chattering[i] < b.chattering[j] || a.iae[i] < b.iae[j];
      if (no_worse && better) {
        ++count;
        break;
      }
    }
  return count;
}

}  // namespace

MatchedComparison matched_comparison(const StudyResult& result) {
  std::vector<HeldOutFront> fronts;
  std::vector<double> levels;
  for (const ControllerStudy& c : result.controllers) {
    fronts.push_back(held_out_front(c));
    levels.insert(levels.end(), fronts.back().chattering.begin(), fronts.back().chattering.end());
  }
  std::sort(levels.begin(), levels.end());
  // Points within 2 % of each other are one level.
  std::vector<double> distinct;
  for (double c : levels)
    if (distinct.empty() || c > 1.02 * distinct.back()) distinct.push_back(c);
  MatchedComparison out;
  const HeldOutFront* fuzzy = nullptr;
  const HeldOutFront* boundary = nullptr;
  for (const HeldOutFront& f : fronts) {
    if (f.controller == "fuzzy") fuzzy = &f;
    if (f.controller == "boundary") boundary = &f;
  }
  for (double c : distinct) {
    MatchedLevel level{.chattering = c};
    for (const HeldOutFront& f : fronts)
      if (const auto iae = iae_at(f, c)) level.iae.emplace_back(f.controller, *iae);
    if (fuzzy && boundary) {
      const auto a = iae_at(*fuzzy, c), b = iae_at(*boundary, c);
      if (a && b) {
        ++out.shared_levels;
        if (*a < *b) out.fuzzy_better_than_boundary.push_back(c);
      }
    }
    out.levels.push_back(std::move(level));
  }
  if (fuzzy && boundary) {
    out.fuzzy_points = fuzzy->chattering.size();
    out.boundary_points = boundary->chattering.size();
    out.boundary_points_dominated_by_fuzzy = dominated(*fuzzy, *boundary);
    out.fuzzy_points_dominated_by_boundary = dominated(*boundary, *fuzzy);
  }
  return out;
}

}  // namespace fsmc::study
