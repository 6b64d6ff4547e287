#include "fsmc/core/reference_spline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Sparse>
#include <boost/math/quadrature/gauss.hpp>
#include <unsupported/Eigen/Splines>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc {

namespace {

constexpr int degree = 5;
constexpr std::size_t min_samples = 6;  // as many B-splines as samples needs 6 of them
using Basis = Eigen::Spline<double, 1, degree>;
using Knots = Eigen::Array<double, 1, Eigen::Dynamic>;
using Sparse = Eigen::SparseMatrix<double>;

//! Degree + 1 copies of each end, and every sample time between but the two next to each end
//! (not-a-knot): n + 6 knots, n B-splines.
Knots not_a_knot(const std::vector<double>& t) {
  const auto n = static_cast<Eigen::Index>(t.size());
  Knots knots(n + degree + 1);
  for (Eigen::Index i = 0; i <= degree; ++i) {
    knots(i) = t.front();
    knots(n + degree - i) = t.back();
  }
  for (Eigen::Index j = 3; j <= n - 4; ++j) knots(degree + 1 + j - 3) = t[static_cast<std::size_t>(j)];
  return knots;
}

//! B(k, i) = N_i(t_k): the value of every B-spline at every sample.
Sparse collocation(const std::vector<double>& t, const Knots& knots) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(t.size() * (degree + 1));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Eigen::Index span = Basis::Span(t[k], degree, knots);
    const auto values = Basis::BasisFunctions(t[k], degree, knots);
    for (Eigen::Index a = 0; a <= degree; ++a)
      entries.emplace_back(static_cast<Eigen::Index>(k), span - degree + a, values(a));
  }
  const auto n = static_cast<Eigen::Index>(t.size());
  Sparse b(n, n);
  b.setFromTriplets(entries.begin(), entries.end());
  return b;
}

//! G(i, j) = integral of N_i''' N_j''' dt, interval by interval; f'''^2 is a quartic there, which
//! three Gauss-Legendre points integrate exactly.
Sparse jerk_penalty(const Knots& knots, Eigen::Index n) {
  using Gauss = boost::math::quadrature::gauss<double, 3>;
  // Boost keeps the abscissae x >= 0 of the symmetric rule: each x > 0 stands for +x and -x.
  std::vector<std::pair<double, double>> points;
  for (std::size_t g = 0; g < Gauss::abscissa().size(); ++g) {
    const double x = Gauss::abscissa()[g], w = Gauss::weights()[g];
    points.emplace_back(x, w);
    if (x > 0.0) points.emplace_back(-x, w);
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index j = degree; j + 1 < knots.size() - degree; ++j) {
    const double lo = knots(j), hi = knots(j + 1);
    if (!(hi > lo)) continue;
    for (const auto& [x, w] : points) {
      const double u = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x;
      const auto d = Basis::BasisFunctionDerivatives(u, 3, degree, knots);
      for (Eigen::Index a = 0; a <= degree; ++a)
        for (Eigen::Index b = 0; b <= degree; ++b)
          entries.emplace_back(j - degree + a, j - degree + b, 0.5 * (hi - lo) * w * d(3, a) * d(3, b));
    }
  }
  Sparse g(n, n);
  g.setFromTriplets(entries.begin(), entries.end());  // sums the duplicates
  return g;
}

void validate_samples(const std::vector<double>& t, const std::vector<std::vector<double>>& columns,
                      const std::string& source) {
  if (t.size() < min_samples)
    throw InputError(source + ": " + std::to_string(t.size()) + " samples; a reference smooth to y''' needs at least " +
                     std::to_string(min_samples));
  if (columns.empty()) throw InputError(source + ": no column besides t");
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::string where = source + ": sample " + std::to_string(k + 1) + " (t = " + printf_string("%g", t[k]) + " s)";
    if (!std::isfinite(t[k])) throw InputError(where + ": t is not finite");
    if (k > 0 && !(t[k] > t[k - 1])) throw InputError(where + ": t does not increase");
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (columns[j].size() != t.size())
        throw std::logic_error("ReferenceSpline: column " + std::to_string(j + 1) + " has " +
                               std::to_string(columns[j].size()) + " samples for " + std::to_string(t.size()) + " times");
      if (!std::isfinite(columns[j][k])) throw InputError(where + ": column " + std::to_string(j + 1) + " is not finite");
    }
  }
}

//! Every B-spline's third derivative at t, as a vector over all n: f'''(t) = d(t)^T c.
Eigen::VectorXd third_derivatives(double t, const Knots& knots, Eigen::Index n) {
  const Eigen::Index span = Basis::Span(t, degree, knots);
  const auto d = Basis::BasisFunctionDerivatives(t, 3, degree, knots);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (Eigen::Index a = 0; a <= degree; ++a) out(span - degree + a) = d(3, a);
  return out;
}

//! f''' is linear in the samples, f'''(t) = w(t)^T y, with w = B A^-1 d(t) (A symmetric) at
//! each point of `third`; the larger figure of the points is stated.
template <class Solve>
void state_jerk_noise(const Sparse& b, const std::vector<Eigen::VectorXd>& third, const Solve& solve,
                      const ReferenceSmoothing& smoothing, ReferenceColumnFit& fit) {
  for (const Eigen::VectorXd& d : third) {
    const Eigen::VectorXd w = b * solve(d);
    fit.jerk_noise_rms = std::max(fit.jerk_noise_rms, smoothing.tolerance() * w.norm());
    fit.jerk_quantum_bound = std::max(fit.jerk_quantum_bound, 0.5 * smoothing.quantum * w.lpNorm<1>());
  }
}

//! The smoothing spline of one column whose rms residual is sigma (discrepancy principle), by
//! bisection in log lambda: the residual grows with lambda, from 0 (interpolation) towards that of
//! the best parabola (the penalty's null space).
class SmoothingSolver {
public:
  SmoothingSolver(const Sparse& b, const Sparse& g) : b_(b), g_(g), normal_(Sparse(b.transpose()) * b) {
    // lambda in units that make both terms alike in size, so that the search's range is fixed.
    scale_ = normal_.diagonal().sum() / std::max(g_.diagonal().sum(), 1e-300);
    solver_.analyzePattern(normal_ + g_);
  }

  //! The coefficients; `fit` gets the residuals and lambda. Leaves A factored at that lambda.
  Eigen::VectorXd fit(const Eigen::VectorXd& y, double sigma, ReferenceColumnFit& fit) {
    const Eigen::VectorXd rhs = b_.transpose() * y;
    Eigen::VectorXd c;
    const auto rms_at = [&](double log_mu) {
      solver_.factorize(normal_ + (std::pow(10.0, log_mu) * scale_) * g_);
      c = solver_.solve(rhs);
      return std::sqrt((b_ * c - y).squaredNorm() / static_cast<double>(y.size()));
    };
    double lo = log_mu_min, hi = log_mu_max;
    if (rms_at(hi) <= sigma) {
      fit.at_tolerance = false;
      lo = hi;
    } else {
      while (hi - lo > 1e-3) {  // in decades of lambda: the residual to about 1e-3 of sigma
        const double mid = 0.5 * (lo + hi);
        (rms_at(mid) < sigma ? lo : hi) = mid;
      }
    }
    fit.rms_residual = rms_at(lo);
    fit.max_residual = (b_ * c - y).cwiseAbs().maxCoeff();
    fit.lambda = scale_ * std::pow(10.0, lo);
    return c;
  }

  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const { return solver_.solve(rhs); }

private:
  // The normal equations lose about 10^log_mu_max of double's 16 digits in the penalty's null
  // space (where only B^T B holds f): 10^9 keeps 7, and smooths over some 30 samples.
  static constexpr double log_mu_min = -16.0, log_mu_max = 9.0;
  const Sparse& b_;
  const Sparse& g_;
  Sparse normal_;
  double scale_ = 1.0;
  Eigen::SimplicialLDLT<Sparse> solver_;
};

}  // namespace

double ReferenceSmoothing::tolerance() const { return std::sqrt(quantum * quantum / 12.0 + noise_rms * noise_rms); }

ReferenceSpline::ReferenceSpline(std::vector<double> time_s, const std::vector<std::vector<double>>& columns,
                                 const std::vector<ReferenceSmoothing>& smoothing, const std::string& source)
    : time_s_(std::move(time_s)), fits_(columns.size()) {
  validate_samples(time_s_, columns, source);
  if (smoothing.size() != 1 && smoothing.size() != columns.size())
    throw std::logic_error("ReferenceSpline: " + std::to_string(smoothing.size()) + " smoothings for " +
                           std::to_string(columns.size()) + " columns");
  const auto smoothing_of = [&](std::size_t j) -> const ReferenceSmoothing& { return smoothing[smoothing.size() == 1 ? 0 : j]; };
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const ReferenceSmoothing& s = smoothing_of(j);
    if (!(std::isfinite(s.quantum) && s.quantum >= 0.0 && std::isfinite(s.noise_rms) && s.noise_rms >= 0.0))
      throw InputError(source + ": the quantum and the noise must be finite and >= 0 (got " + printf_string("%g", s.quantum) +
                       " and " + printf_string("%g", s.noise_rms) + ")");
  }
  knots_ = not_a_knot(time_s_);
  const Sparse b = collocation(time_s_, knots_);
  const auto n = b.rows();
  coefficients_.resize(n, static_cast<Eigen::Index>(columns.size()));
  offsets_.assign(columns.size(), 0.0);
  // Interpolation needs B only; smoothing the normal matrix and the penalty, made when needed.
  std::optional<Eigen::SparseLU<Sparse>> lu;
  std::optional<Sparse> g;
  std::optional<SmoothingSolver> solver;
  // The jerk's noise is stated mid-record, at a sample and halfway to the next (the larger).
  const std::size_t middle = time_s_.size() / 2;
  const std::array<double, 2> stated_at{time_s_[middle], 0.5 * (time_s_[middle] + time_s_[middle + 1])};
  for (std::size_t j = 0; j < columns.size(); ++j) {
    // About the column's middle value: the solve's and the sum's rounding scale with |c|, and
    // reach f''' multiplied by about 15 / h^3; a column's offset (C at 250 mm moving by 50) would
    // otherwise set that floor, not its motion.
    const Eigen::Map<const Eigen::VectorXd> samples(columns[j].data(), n);
    offsets_[j] = 0.5 * (samples.minCoeff() + samples.maxCoeff());
    const Eigen::VectorXd y = samples.array() - offsets_[j];
    const ReferenceSmoothing& s = smoothing_of(j);
    ReferenceColumnFit& fit = fits_[j];
    fit.tolerance = s.tolerance();
    const auto column = static_cast<Eigen::Index>(j);
    if (fit.tolerance == 0.0) {
      if (!lu) {
        lu.emplace();
        lu->compute(b);
        if (lu->info() != Eigen::Success) throw InputError(source + ": the samples give no interpolating spline");
      }
      coefficients_.col(column) = lu->solve(y);
      const Eigen::VectorXd r = b * coefficients_.col(column) - y;
      fit.rms_residual = std::sqrt(r.squaredNorm() / static_cast<double>(n));
      fit.max_residual = r.cwiseAbs().maxCoeff();
      continue;
    }
    if (!solver) solver.emplace(b, g.emplace(jerk_penalty(knots_, n)));
    coefficients_.col(column) = solver->fit(y, fit.tolerance, fit);
    std::vector<Eigen::VectorXd> third;
    for (const double t : stated_at) third.push_back(third_derivatives(t, knots_, n));
    state_jerk_noise(b, third, [&](const Eigen::VectorXd& v) { return solver->solve(v); }, s, fit);
  }
}

void ReferenceSpline::series(double t, std::span<Taylor<3>> out) const {
  const double u = time_s_.front() + t;
  const Eigen::Index span = Basis::Span(u, degree, knots_);
  const auto d = Basis::BasisFunctionDerivatives(u, 3, degree, knots_);
  constexpr std::array<double, 4> inverse_factorial{1.0, 1.0, 0.5, 1.0 / 6.0};
  for (std::size_t j = 0; j < out.size(); ++j) {
    for (std::size_t k = 0; k < 4; ++k) {
      double v = 0.0;
      for (Eigen::Index a = 0; a <= degree; ++a)
        v += d(static_cast<Eigen::Index>(k), a) * coefficients_(span - degree + a, static_cast<Eigen::Index>(j));
      out[j].c[k] = v * inverse_factorial[k];
    }
    out[j].c[0] += offsets_[j];
  }
}

}  // namespace fsmc
