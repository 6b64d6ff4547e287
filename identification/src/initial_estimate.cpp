#include "fsmc/identification/initial_estimate.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "fsmc/identification/output_sensitivity.hpp"
#include "fsmc/identification/record_simulator.hpp"
#include "robust_statistics.hpp"

namespace fsmc::identification {

namespace {

//! 1/(s + lambda)^n (n = 2 or 3) in companion form, discretised in samples: xi_k+1 = phi xi_k +
//! g0 w_k + g1 (w_k+1 - w_k) for w linear between samples (g1 = 0 makes it a zero-order hold).
//! The rows below n are zero (a third state that stays 0 for n = 2).
struct SvfFilter {
  Eigen::Matrix3d phi;
  Eigen::Vector3d g0, g1;
  std::array<double, 3> c{};  //!< (s + lambda)^n = s^n + c_n-1 s^n-1 + ... + c_0
  int degree = 3;
  double lambda = 0.0;

  SvfFilter(int n, double lambda_rad_s, double h) : degree(n), lambda(lambda_rad_s) {
    const double l = lambda_rad_s;
    c = n == 3 ? std::array<double, 3>{l * l * l, 3.0 * l * l, 3.0 * l} : std::array<double, 3>{l * l, 2.0 * l, 0.0};
    Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
    for (int i = 0; i + 1 < n; ++i) m(i, i + 1) = h;
    for (int j = 0; j < n; ++j) m(n - 1, j) = -c[static_cast<std::size_t>(j)] * h;
    m(n - 1, 3) = h;  // w = q1 drives the last state (time in samples: every rate times h)
    m(3, 4) = 1.0;    // q1' = q2 = the slope of w per sample
    const Eigen::Matrix<double, 5, 5> e = m.exp();
    phi = e.block<3, 3>(0, 0);
    g0 = e.block<3, 1>(0, 3);
    g1 = e.block<3, 1>(0, 4);
  }
};

//! Least squares through the normal equations, accumulated row by row: the regressions here have
//! at most 7 columns, and no n x 7 matrix is ever stored. Columns are scaled to unit norm first,
//! so the rank decision does not depend on the coefficients' units. False when singular.
template <int Max>
class StreamingLeastSquares {
public:
  explicit StreamingLeastSquares(int columns) : m_(columns) {
    ata_.setZero();
    atb_.setZero();
  }
  void add(const double* row, double target) {
    for (int i = 0; i < m_; ++i) {
      atb_(i) += row[i] * target;
      for (int j = 0; j <= i; ++j) ata_(i, j) += row[i] * row[j];
    }
  }
  bool solve(double* theta) const {
    Eigen::MatrixXd a = ata_.topLeftCorner(m_, m_).template selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd d = a.diagonal().cwiseSqrt();
    if (!(d.minCoeff() > 0.0) || !d.allFinite()) return false;
    a = d.cwiseInverse().asDiagonal() * a * d.cwiseInverse().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(a);
    if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(0) > 1e-13 * eigen.eigenvalues()(m_ - 1))) return false;
    const Eigen::VectorXd x = eigen.eigenvectors() *
                              (eigen.eigenvalues().cwiseInverse().asDiagonal() *
                               (eigen.eigenvectors().transpose() * atb_.head(m_).cwiseQuotient(d)));
    const Eigen::VectorXd solution = x.cwiseQuotient(d);
    for (int i = 0; i < m_; ++i) theta[i] = solution(i);
    return solution.allFinite();
  }

private:
  int m_;
  Eigen::Matrix<double, Max, Max> ata_;
  Eigen::Matrix<double, Max, 1> atb_;
};

//! Candidate model from the SVF least squares at one lambda; false when the system is singular.
bool svf_least_squares(const SampledRecord& data, const ModelStructure& structure, std::size_t delay,
                       const SvfFilter& f, ServoModel& model) {
  const std::size_t n = data.size();
  const int degree = f.degree;
  const bool a0_free = structure.estimates_a0();
  const int ic = structure.estimate_initial_state ? degree : 0;
  // Columns: a_n-1 .. a1, [a0], b0, [c_0 .. c_n-1]; the target is s^n F y.
  const int columns = degree + (a0_free ? 1 : 0) + ic;
  StreamingLeastSquares<7> ls(columns);
  Eigen::Vector3d xy = Eigen::Vector3d::Zero(), xu = Eigen::Vector3d::Zero();
  Eigen::Vector3d xi = Eigen::Vector3d::Unit(degree - 1);  // free response: e^{A_f t} e_n
  double row[7];
  for (std::size_t k = 0; k < n; ++k) {
    // The last state's derivative, w - sum c_j s^j F w, is s^n F w: the n-th derivative of the filtered w.
    double target = data.y[k];
    for (int j = 0; j < degree; ++j) target -= f.c[static_cast<std::size_t>(j)] * xy(j);
    int c = 0;
    for (int j = degree - 1; j >= 1; --j) row[c++] = -xy(j);
    if (a0_free) row[c++] = -xy(0);
    row[c++] = xu(0);
    for (int j = 0; j < ic; ++j) row[c++] = xi(j);
    ls.add(row, target);
    if (k + 1 == n) break;
    const double uk = k >= delay ? data.u[k - delay] : 0.0;
    xy = f.phi * xy + f.g0 * data.y[k] + f.g1 * (data.y[k + 1] - data.y[k]);
    xu = f.phi * xu + f.g0 * uk;
    xi = f.phi * xi;
  }
  double theta[7];
  if (!ls.solve(theta)) return false;
  model = ServoModel{.order = structure.order};
  int c = 0;
  if (degree == 3) model.a2 = theta[c++];
  model.a1 = theta[c++];
  model.a0 = a0_free ? theta[c++] : 0.0;
  model.b0 = theta[c++];
  return true;
}

bool in_family(const ServoModel& m) {
  return m.a1 > 0.0 && (m.degree() < 3 || m.a2 > 0.0) && std::isfinite(m.a0) && std::isfinite(m.a1) &&
         std::isfinite(m.a2);
}

//! What the candidates of one record share: its simulator (angle, the estimate's delay) and work space.
struct CandidateScorer {
  const SampledRecord& data;
  ModelStructure structure;
  RecordSimulator simulator;
  std::vector<double> y, jacobian;

  CandidateScorer(const SampledRecord& record, const ModelStructure& s, std::size_t delay)
      : data(record),
        structure(s),
        simulator(record.t, static_cast<double>(delay) * record.sample_time_s(), s.order, OutputKind::angle),
        y(record.size()),
        jacobian(4 * record.size()) {}

  //! With the poles of `model` fixed, the b0 and initial state that reproduce the record best (y
  //! is linear in both); returns the RMS output error, +inf when the candidate is unusable.
  double refit_linear_part(ServoModel& model, Eigen::Vector3d& x0) {
    const std::size_t n = data.size();
    model.b0 = 1.0;  // y = b0 dy/db0 + (dy/dx0) x0 exactly, for any b0: compute at b0 = 1
    if (!simulator.set_model(model, true)) return std::numeric_limits<double>::infinity();
    static constexpr std::array<std::size_t, 4> wanted = {col_b0, col_y0, col_dy0, col_ddy0};
    const int columns = structure.estimate_initial_state ? 1 + model.degree() : 1;
    const auto used = std::span<const std::size_t>(wanted).first(static_cast<std::size_t>(columns));
    simulator.simulate(data.u, Eigen::Vector3d::Zero(), y, std::span<double>(jacobian).first(n * used.size()), used);
    StreamingLeastSquares<4> ls(columns);
    for (std::size_t k = 0; k < n; ++k) ls.add(jacobian.data() + used.size() * k, data.y[k]);
    double theta[4];
    if (!ls.solve(theta) || theta[0] == 0.0) return std::numeric_limits<double>::infinity();
    model.b0 = theta[0];
    x0.setZero();
    for (int j = 1; j < columns; ++j) x0(j - 1) = theta[j];
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double* s = jacobian.data() + used.size() * k;
      double model_y = 0.0;
      for (int j = 0; j < columns; ++j) model_y += theta[j] * s[j];
      sum += (model_y - data.y[k]) * (model_y - data.y[k]);
    }
    const double rms = std::sqrt(sum / static_cast<double>(n));
    return std::isfinite(rms) ? rms : std::numeric_limits<double>::infinity();
  }

  //! The candidate, scored; false when it is outside the servo family or unusable.
  bool score(ServoModel model, InitialEstimate& out) {
    if (!in_family(model)) return false;
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    const double error = refit_linear_part(model, x0);
    if (!std::isfinite(error)) return false;
    out.model = model;
    out.plant = model.third_order_plant(default_lift_pole_rad_s(model));
    out.initial_state = x0;
    out.output_error_rms = error;
    return true;
  }

};

//! The SVF candidates of the ladder lambda = 0.5/h, 0.5/(h r), ... down to 4/T, each scored.
std::vector<InitialEstimate> svf_ladder(CandidateScorer& scorer, std::size_t delay, double ratio,
                                        std::vector<double>* a1s = nullptr, std::vector<double>* a2s = nullptr) {
  const SampledRecord& data = scorer.data;
  const double h = data.sample_time_s();
  const double duration = h * static_cast<double>(data.size() - 1);
  std::vector<InitialEstimate> out;
  for (double lambda = 0.5 / h; lambda >= 4.0 / duration; lambda /= ratio) {
    ServoModel candidate;
    if (!svf_least_squares(data, scorer.structure, delay, SvfFilter(degree_of(scorer.structure.order), lambda, h),
                           candidate))
      continue;
    if (a1s != nullptr) a1s->push_back(std::abs(candidate.a1));
    if (a2s != nullptr) a2s->push_back(std::abs(candidate.a2));
    InitialEstimate e;
    if (!scorer.score(candidate, e)) continue;
    e.filter_bandwidth_rad_s = lambda;
    e.method = "state-variable filter";
    out.push_back(e);
  }
  return out;
}

//! The real polynomial prod (s - p_i), lowest coefficient first.
std::vector<double> polynomial_of(const std::vector<std::complex<double>>& poles) {
  std::vector<std::complex<double>> c = {1.0};
  for (const auto& p : poles) {
    std::vector<std::complex<double>> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i + 1] += c[i];
      next[i] -= p * c[i];
    }
    c = next;
  }
  std::vector<double> real(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) real[i] = c[i].real();
  return real;
}

//! The ARX candidate (see the header); false when its poles cannot be those of a servo.
bool arx_estimate(CandidateScorer& scorer, std::size_t delay, InitialEstimate& out) {
  const SampledRecord& data = scorer.data;
  const std::size_t n = data.size();
  const double h = data.sample_time_s();
  const bool integrating = !scorer.structure.estimates_a0();
  const int degree = degree_of(scorer.structure.order);
  const int q = integrating ? degree - 1 : degree;  // order of the discrete model
  auto signal = [&](std::size_t k) { return integrating ? (k == 0 ? 0.0 : data.y[k] - data.y[k - 1]) : data.y[k]; };
  auto input = [&](std::size_t k) { return k >= delay ? data.u[k - delay] : 0.0; };
  StreamingLeastSquares<7> ls(2 * q);
  double row[7];
  for (std::size_t k = static_cast<std::size_t>(q) + 1; k < n; ++k) {
    for (int i = 1; i <= q; ++i) {
      row[i - 1] = -signal(k - static_cast<std::size_t>(i));
      row[q + i - 1] = input(k - static_cast<std::size_t>(i));
    }
    ls.add(row, signal(k));
  }
  double theta[7];
  if (!ls.solve(theta)) return false;
  // Discrete poles: roots of z^q + alpha_1 z^(q-1) + ... + alpha_q.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(q, q);
  for (int i = 0; i + 1 < q; ++i) companion(i + 1, i) = 1.0;
  for (int i = 0; i < q; ++i) companion(0, i) = -theta[i];
  const Eigen::VectorXcd z = companion.eigenvalues();
  std::vector<std::complex<double>> poles;
  if (integrating) poles.emplace_back(0.0, 0.0);
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    // A real pole at z <= 0 has no continuous-time counterpart.
    if (std::abs(z(i).imag()) < 1e-12 && z(i).real() <= 0.0) return false;
    poles.push_back(std::log(z(i)) / h);
  }
  const std::vector<double> c = polynomial_of(poles);  // c[0] + c[1] s + ... + s^degree
  ServoModel model{.order = scorer.structure.order, .a0 = integrating ? 0.0 : c[0], .a1 = c[1],
                   .a2 = degree == 3 ? c[2] : 0.0};
  if (!scorer.score(model, out)) return false;
  out.method = "ARX";
  return true;
}

}  // namespace

SampledRecord working_record(const SampledRecord& data, OutputKind output) {
  SampledRecord w = data;
  const std::size_t n = data.size();
  if (!data.uniformly_sampled(1e-6)) {
    const double h = data.sample_time_s();
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = data.t.front() + static_cast<double>(k) * h;
      while (j + 2 < n && data.t[j + 1] <= t) ++j;  // t_j <= t < t_j+1
      const double s = std::clamp((t - data.t[j]) / (data.t[j + 1] - data.t[j]), 0.0, 1.0);
      w.t[k] = t;
      w.u[k] = data.u[j];  // held
      w.y[k] = data.y[j] + s * (data.y[j + 1] - data.y[j]);
    }
    w.t.back() = data.t.back();
    w.u.back() = data.u.back();
    w.y.back() = data.y.back();
  }
  if (output == OutputKind::speed) {
    const std::vector<double> speed = w.y;
    w.y[0] = 0.0;
    for (std::size_t k = 1; k < n; ++k) w.y[k] = w.y[k - 1] + 0.5 * (w.t[k] - w.t[k - 1]) * (speed[k] + speed[k - 1]);
  }
  return w;
}

InitialEstimate estimate_initial_plant(const SampledRecord& data, const ModelStructure& structure,
                                       std::size_t delay_samples) {
  validate(data);
  const SampledRecord record = working_record(data, structure.output);
  const double h = record.sample_time_s();
  CandidateScorer scorer(record, structure, delay_samples);
  std::vector<double> a1s, a2s;
  // The ladder: from 0.5/h (a filter as fast as the sampling allows) down by factors of 2.5 to
  // ~4/T (a filter that still settles within the record).
  const std::vector<InitialEstimate> candidates = svf_ladder(scorer, delay_samples, 2.5, &a1s, &a2s);
  if (!candidates.empty()) {
    InitialEstimate best = *std::min_element(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
      return a.output_error_rms < b.output_error_rms;
    });
    best.candidates = candidates.size();
    return best;
  }

  // No candidate in the servo family: keep the typical magnitudes and refit b0.
  InitialEstimate best;
  best.method = "state-variable filter";
  ServoModel fallback{.order = structure.order, .a1 = detail::median(a1s), .a2 = detail::median(a2s), .b0 = 1.0};
  if (!std::isfinite(fallback.a1) || fallback.a1 <= 0.0) fallback.a1 = 0.01 / (h * h);
  if (fallback.degree() == 3 && (!std::isfinite(fallback.a2) || fallback.a2 <= 0.0)) fallback.a2 = 0.1 / h;
  if (fallback.degree() < 3) fallback.a2 = 0.0;
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
  best.output_error_rms = scorer.refit_linear_part(fallback, x0);
  if (!std::isfinite(best.output_error_rms) || !std::isfinite(fallback.b0) || fallback.b0 == 0.0) fallback.b0 = 1.0;
  best.model = fallback;
  best.initial_state = x0;
  best.plant = fallback.third_order_plant(default_lift_pole_rad_s(fallback));
  return best;
}

std::vector<InitialEstimate> alternative_starts(const SampledRecord& data, const ModelStructure& structure,
                                                std::size_t delay_samples, std::size_t count) {
  validate(data);
  const SampledRecord record = working_record(data, structure.output);
  CandidateScorer scorer(record, structure, delay_samples);
  std::vector<InitialEstimate> starts = svf_ladder(scorer, delay_samples, std::cbrt(2.5));
  std::sort(starts.begin(), starts.end(),
            [](const auto& a, const auto& b) { return a.output_error_rms < b.output_error_rms; });
  // Neighbouring lambdas give nearly the same start: keep those whose a1 differs by 5 % or more.
  std::vector<InitialEstimate> distinct;
  for (const InitialEstimate& e : starts) {
    const bool near = std::any_of(distinct.begin(), distinct.end(), [&](const InitialEstimate& d) {
      return std::abs(std::log(e.model.a1 / d.model.a1)) < 0.05 &&
             (e.model.degree() < 3 || std::abs(std::log(e.model.a2 / d.model.a2)) < 0.05);
    });
    if (!near) distinct.push_back(e);
  }
  if (distinct.size() + 1 > count) distinct.resize(count > 0 ? count - 1 : 0);
  InitialEstimate arx;
  if (count > 0 && arx_estimate(scorer, delay_samples, arx)) distinct.push_back(arx);
  for (InitialEstimate& e : distinct) e.candidates = starts.size();
  return distinct;
}

}  // namespace fsmc::identification
