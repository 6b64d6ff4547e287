#include "fit_engine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "fsmc/core/fit_percent.hpp"
#include "robust_statistics.hpp"

namespace fsmc::identification::detail {

TerminationType termination_of(ceres::TerminationType type) {
  switch (type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS: return TerminationType::converged;
    case ceres::NO_CONVERGENCE: return TerminationType::budget_reached;  // max_num_iterations, the only budget set
    default: return TerminationType::failure;
  }
}

FitProblem::FitProblem(const SampledRecord& data, const ParameterMap& map, double delay_s, double scale,
                       std::shared_ptr<const ceres::LossFunction> loss, std::vector<double>& p)
    : simulator(data.t, delay_s, map.structure().order, map.structure().output) {
  cost = new OutputErrorCost(data, map, simulator, scale, std::move(loss));
  problem.AddResidualBlock(cost, nullptr, p.data());
  if (const std::size_t i = map.index_of(col_dead_zone); i < map.size())
    problem.SetParameterLowerBound(p.data(), static_cast<int>(i), 0.0);
}

namespace {

// Our tolerances are tight on purpose (a clean record is fitted to ~1e-9); on a cost that is flat
// along a direction the record cannot see (a pole faster than the sampling shows, an estimated
// initial state against a slow pole) Levenberg-Marquardt then crawls along the valley for
// thousands of iterations without changing the fit (tests/identification's flat-cost record ran
// out of 2000). When the last 10 iterations lowered the sum of squares by less than a tenth of
// the noise variance sigma^2 = SSR/(N - m) (an estimated parameter is worth sigma^2 on average),
// the rest is noise-fitting: stop, as converged (counted over successful steps only). A
// noise-free record has sigma -> 0, and this never fires.
constexpr std::size_t stall_window = 10;
constexpr double worth_of_a_parameter = 0.1;
constexpr const char* stall_message =
    "Converged: the last 10 iterations lowered the sum of squares by less than a tenth of the noise variance.";

class StallCallback final : public ceres::IterationCallback {
public:
  explicit StallCallback(double degrees_of_freedom) : dof_(degrees_of_freedom) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    // Rejected steps leave the cost as it was while the trust region shrinks: not a stall.
    if (summary.iteration > 0 && !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
    costs_[count_++ % (stall_window + 1)] = summary.cost;
    if (count_ <= stall_window || !(dof_ > 0.0)) return ceres::SOLVER_CONTINUE;
    const double before = costs_[count_ % (stall_window + 1)];  // stall_window iterations ago
    const double after = summary.cost;
    if (after > 0.0 && dof_ * (before - after) / after < worth_of_a_parameter) {
      stalled = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool stalled = false;

private:
  double dof_;
  std::array<double, stall_window + 1> costs_{};
  std::size_t count_ = 0;
};

}  // namespace

Fitter::Fitter(const SampledRecord& data, const ParameterMap& map, double scale, const IdentificationOptions& options)
    : data_(data), map_(map), scale_(scale), spread_(0.0), options_(options) {
  const double mean = std::accumulate(data.y.begin(), data.y.end(), 0.0) / static_cast<double>(data.size());
  for (const double v : data.y) spread_ += (v - mean) * (v - mean);
}

Fit Fitter::solve(double delay_s, std::vector<double> start, const std::shared_ptr<const ceres::LossFunction>& loss) {
  Fit fit;
  fit.p = std::move(start);
  fit.delay_s = delay_s;
  FitProblem fp(data_, map_, delay_s, scale_, loss, fit.p);
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options_.max_iterations;
  so.function_tolerance = options_.function_tolerance;
  so.gradient_tolerance = options_.gradient_tolerance;
  so.parameter_tolerance = options_.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  StallCallback stall(static_cast<double>(data_.size()) - static_cast<double>(map_.size()));
  so.callbacks.push_back(&stall);
  ceres::Solve(so, &fp.problem, &fit.summary);
  fit.cost = fit.summary.final_cost;
  if (stall.stalled) fit.summary.message = stall_message;
  ++fits;
  iterations += fit.summary.num_successful_steps + fit.summary.num_unsuccessful_steps;
  return fit;
}

Fit Fitter::solve_with_delay(std::vector<double> start) {
  const double h = data_.sample_time_s();
  if (!options_.estimate_delay)
    return solve(options_.delay_s.value_or(h * static_cast<double>(options_.delay_samples)), std::move(start));
  Fit best;
  std::vector<std::pair<double, double>> tried;  // (delay in samples, cost)
  std::size_t best_whole = 0, worse_in_a_row = 0;
  for (std::size_t delay = 0; delay <= options_.max_delay_samples; ++delay) {
    Fit fit = solve(h * static_cast<double>(delay), best.p.empty() ? start : best.p);
    tried.emplace_back(static_cast<double>(delay), fit.cost);
    if (best.p.empty() || fit.cost < best.cost) {
      best = std::move(fit);
      best_whole = delay;
      worse_in_a_row = 0;
    } else if (++worse_in_a_row == 2) {
      break;  // past the true delay the fit only gets worse: stop looking
    }
  }
  delay_at_limit = options_.max_delay_samples > 0 && best_whole == options_.max_delay_samples;
  if (!options_.fractional_delay || tried.size() < 3) return best;
  // Successive parabolic interpolation through the three best delays so far (the grid's costs
  // first), each new fit started from the best; stopped when the step falls below 0.01 sample
  // or after 5 fits. The cost is smooth in the delay between input switches, so the parabola
  // converges in 2-3 fits where golden sections need ~9.
  const double lowest = 0.0, highest = static_cast<double>(options_.max_delay_samples);
  for (int step = 0; step < 5; ++step) {
    std::sort(tried.begin(), tried.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const auto [x0, f0] = tried[0];
    const auto [x1, f1] = tried[1];
    const auto [x2, f2] = tried[2];
    // The vertex of the parabola through the three points.
    const double num = (x0 - x1) * (x0 - x1) * (f0 - f2) - (x0 - x2) * (x0 - x2) * (f0 - f1);
    const double den = (x0 - x1) * (f0 - f2) - (x0 - x2) * (f0 - f1);
    if (!(std::abs(den) > 0.0)) break;
    const double vertex = std::clamp(x0 - 0.5 * num / den, std::max(lowest, x0 - 1.0), std::min(highest, x0 + 1.0));
    if (std::abs(vertex - x0) < 0.01) break;
    Fit fit = solve(h * vertex, best.p);
    tried.emplace_back(vertex, fit.cost);
    if (fit.cost < best.cost) best = std::move(fit);
  }
  return best;
}

double Fitter::fit_percent(const Fit& fit) const {
  const double ssr = 2.0 * fit.cost * scale_ * scale_;
  return fit_percent_of_sums(ssr, spread_);
}

bool Fitter::better(const Fit& a, const Fit& b) {
  const bool ca = termination_of(a.summary.termination_type) == TerminationType::converged;
  const bool cb = termination_of(b.summary.termination_type) == TerminationType::converged;
  if (ca != cb) return ca;
  return a.cost < b.cost;
}

std::vector<double> residuals_of(const SampledRecord& data, const ParameterMap& map, double delay_s,
                                 std::span<const double> p) {
  ServoModel model;
  Eigen::Vector3d x0;
  map.to_servo_model(p, model, x0);
  model.delay_s = delay_s;
  std::vector<double> r = simulate_servo(model, data.t, data.u, map.structure().output, x0);
  for (std::size_t k = 0; k < r.size(); ++k) r[k] -= data.y[k];
  return r;
}

double robust_spread(const std::vector<double>& r) {
  const double centre = median(r);
  std::vector<double> deviation(r.size());
  std::transform(r.begin(), r.end(), deviation.begin(), [centre](double v) { return std::abs(v - centre); });
  return 1.4826 * median(std::move(deviation));
}

std::shared_ptr<const ceres::LossFunction> make_loss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::huber: return std::make_shared<ceres::HuberLoss>(scale);
    case RobustLoss::cauchy: return std::make_shared<ceres::CauchyLoss>(scale);
    case RobustLoss::none: break;
  }
  return nullptr;
}

double output_scale(const std::vector<double>& y) {
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  double sum = 0.0, peak = 0.0;
  for (const double v : y) {
    sum += (v - mean) * (v - mean);
    peak = std::max(peak, std::abs(v));
  }
  const double spread = std::sqrt(sum / static_cast<double>(y.size()));
  if (spread > 0.0) return spread;
  return peak > 0.0 ? peak : 1.0;
}

Eigen::MatrixXd ceres_covariance(ceres::Problem& problem, std::vector<double>& p, double reciprocal_condition) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = 0;
  co.min_reciprocal_condition_number = reciprocal_condition;
  co.apply_loss_function = true;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks = {{p.data(), p.data()}};
  if (!covariance.Compute(blocks, &problem)) return {};
  const auto m = static_cast<Eigen::Index>(p.size());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values(m, m);
  covariance.GetCovarianceBlock(p.data(), p.data(), values.data());
  return values;
}

}  // namespace fsmc::identification::detail
