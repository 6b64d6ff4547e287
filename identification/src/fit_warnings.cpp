// The checks of a finished fit (identification_report.hpp): what a user should hear before they
// trust the plant.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "identification_report.hpp"

namespace fsmc::identification::detail {

namespace {

//! The L1 norms of the impulse responses from v to y^(j), j = 0, 1, 2 (those the model has as
//! states; +inf for the angle of an integrating model): the largest |y^(j)| that any input with
//! |v| <= 1 can produce from rest (the BIBO bound, attained by a bang-bang input).
std::array<double, 3> impulse_l1(const ServoModel& model) {
  const int n = model.degree();
  double fastest = 0.0, slowest = std::numeric_limits<double>::infinity();
  for (const auto& p : model.poles()) {
    if (std::abs(p) < 1e-12) continue;
    if (p.real() >= 0.0) return {INFINITY, INFINITY, INFINITY};  // unstable: no bound
    fastest = std::max(fastest, std::abs(p));
    slowest = std::min(slowest, std::abs(p.real()));
  }
  if (!(fastest > 0.0)) return {INFINITY, INFINITY, INFINITY};
  const double step = 0.02 / fastest;
  const auto steps = static_cast<std::size_t>(std::min(2e5, 25.0 / slowest / step));
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  for (int i = 0; i + 1 < n; ++i) a(i, i + 1) = 1.0;
  const double coefficients[3] = {model.a0, model.a1, model.a2};
  for (int j = 0; j < n; ++j) a(n - 1, j) = -coefficients[j];
  const Eigen::Matrix3d phi = (a * step).exp();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  x(n - 1) = model.b0;
  std::array<double, 3> l1{};
  for (std::size_t k = 0; k < steps; ++k) {
    for (int j = 0; j < n; ++j) l1[static_cast<std::size_t>(j)] += std::abs(x(j)) * step;
    x = phi * x;
  }
  if (model.a0 == 0.0) l1[0] = INFINITY;
  for (int j = n; j < 3; ++j) l1[static_cast<std::size_t>(j)] = INFINITY;
  return l1;
}

//! The noise of a record from its second differences: 1.4826 MAD / sqrt(6) (white noise of
//! variance s^2 gives second differences of variance 6 s^2).
double measurement_noise(const std::vector<double>& y) {
  std::vector<double> d;
  for (std::size_t k = 1; k + 1 < y.size(); ++k) d.push_back(std::abs(y[k + 1] - 2.0 * y[k] + y[k - 1]));
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return 1.4826 * d[d.size() / 2] / std::sqrt(6.0);
}

//! A record that does not start where a fit from rest must start (at 0): judged against the
//! record's own noise (its second differences, which a smooth response hardly has), not the fit's.
void rest_start_warnings(const SampledRecord& data, bool speed, std::vector<std::string>& w) {
  const double first = data.y.front();
  double peak = 0.0;
  for (const double y : data.y) peak = std::max(peak, std::abs(y));
  if (!(std::abs(first) > 5.0 * measurement_noise(data.y) && std::abs(first) > 1e-3 * peak)) return;
  w.push_back(speed ? printf_string("The record starts at a speed of %.4g rad/s, which no plant at rest before the "
                                    "record can have (the model starts at 0): estimate the initial state "
                                    "(--initial-state) or cut the record where the plant rests.",
                                    first)
                    : printf_string("The record starts at y = %.4g rad, but a plant at rest before the record "
                                    "starts at 0 (the model assumes rest with u = 0 before the first sample): "
                                    "subtract the starting angle, or estimate the initial state (--initial-state).",
                                    first));
}

//! An estimated start that the record's first sample contradicts, or that no input within the
//! record's range could have produced from rest.
void estimated_start_warnings(const SampledRecord& data, const IdentificationResult& r, bool speed,
                              std::vector<std::string>& w) {
  const double y0 = r.initial_state(0), se0 = r.initial_state_standard_errors(0);
  if (!speed && std::isfinite(se0) && std::abs(y0 - data.y.front()) > std::max(5.0 * r.noise_std_rad, 3.0 * se0) &&
      std::abs(y0 - data.y.front()) > 5.0 * measurement_noise(data.y))
    w.push_back(printf_string(
        "The estimated initial angle y(0) = %.4g rad is %.3g rad from the record's first sample (%.4g rad), far "
        "beyond its noise: the fit starts where the record is not, so its coefficients describe another start; "
        "check the structure, the delay and the output's offset.",
        y0, std::abs(y0 - data.y.front()), data.y.front()));
  double peak_input = 0.0;
  for (const double u : data.u) peak_input = std::max(peak_input, std::abs(r.model.effective_input(u)));
  const std::array<double, 3> l1 = impulse_l1(r.model);
  const char* names[3] = {"y(0)", "y'(0)", "y''(0)"};
  const char* units[3] = {"rad", "rad/s", "rad/s^2"};
  for (std::size_t j = 0; j < 3; ++j) {
    const double bound = peak_input * l1[j];
    const double value = r.initial_state(static_cast<Eigen::Index>(j));
    const double se = r.initial_state_standard_errors(static_cast<Eigen::Index>(j));
    if (!std::isfinite(bound) || !std::isfinite(se)) continue;
    if (std::abs(value) > 1.05 * bound + 3.0 * se)
      w.push_back(printf_string(
          "The estimated initial state %s = %.4g %s is more than any input within this record's range (|v| <= "
          "%.4g V) can produce from rest (at most %.4g %s): no plant at rest before the record can have it. The "
          "record probably does not start where the model thinks (a delay at its limit, an output offset, or "
          "the wrong structure).",
          names[j], value, units[j], peak_input, bound, units[j]));
  }
}

//! A pole faster than the record's Nyquist frequency is not something the record showed: its
//! samples cannot resolve it, and the coefficients that place it follow the structure. (The pole
//! that lifts a lower order to third is the lift's, placed far out on purpose.)
void nyquist_warning(const SampledRecord& data, const IdentificationResult& r, std::vector<std::string>& w) {
  const double nyquist_rad_s = std::numbers::pi / data.sample_time_s();
  const double lift_pole = r.lift_pole_rad_s();
  for (const std::complex<double>& pole : r.plant().poles()) {
    const bool lift = lift_pole > 0.0 && std::abs(std::abs(pole) - lift_pole) <= 1e-6 * lift_pole;
    if (!(std::abs(pole) > nyquist_rad_s) || lift) continue;
    w.push_back(printf_string(
        "The fitted pole at %.4g rad/s lies beyond the record's Nyquist frequency (pi / h = %.4g rad/s for its "
        "mean step h = %.4g s): the samples cannot resolve it, so what places it (and its errors) comes from the "
        "structure, not the record; a faster sample rate, or a lower order (--structure first or second), says "
        "what the record can.",
        std::abs(pole), nyquist_rad_s, data.sample_time_s()));
    return;
  }
}

//! What the residual tests say: coloured noise, a closed loop, dynamics the model misses.
void residual_warnings(const IdentificationResult& r, std::vector<std::string>& w) {
  const IdentificationOptions& o = r.options;
  const ResidualTests& tests = r.residual_tests;
  if (!tests.whiteness.passed() && tests.samples > 0) {
    std::string noise = "an AR(" + std::to_string(r.noise_model.ar_coefficients.size()) + ") model of the residuals";
    w.push_back(printf_string(
        "The residuals are not white (Ljung-Box Q = %.4g over %zu lags, 99 %% limit %.4g; largest autocorrelation "
        "%.3g at lag %zu, band +-%.3g): the noise is coloured, or the model misses dynamics. ",
        tests.whiteness.statistic, tests.whiteness.values.size(), tests.whiteness.threshold, tests.whiteness.largest,
        tests.whiteness.largest_lag, tests.whiteness.band) +
                (o.standard_errors == StandardErrors::coloured && o.loss == RobustLoss::none
                     ? "The standard errors account for the colour (" + noise + ")."
                     : std::string("The standard errors assume white residuals and are too small.")));
  }
  // Residuals that the later inputs follow: the noise reached u through a controller. A misfit
  // correlates them with the earlier inputs, and only through the input's own colour, more
  // weakly, with later ones: when both show, feedback is said only when the later inputs
  // follow the residuals at least half as strongly as the earlier ones explain them.
  if (r.feedback.feedback() &&
      (tests.independence.passed() || r.feedback.statistic >= 0.5 * tests.independence.statistic))
    w.push_back(printf_string(
        "The input follows the residuals: they correlate with the inputs after them (Q = %.4g over %zu lags, 99 %% "
        "limit %.4g), not with those before. The record was probably taken in closed loop, where the noise reaches u "
        "through the controller: an open-loop fit of it is biased, and the noise is not to blame. Identify from a "
        "record with the loop open (a step or a PRBS on the amplifier), or treat these coefficients as biased.",
        r.feedback.statistic, r.feedback.lags, r.feedback.threshold));
  if (!tests.independence.passed() && tests.samples > 0)
    w.push_back(printf_string(
        "The residuals correlate with past inputs (Q = %.4g over %zu lags, 99 %% limit %.4g; largest "
        "cross-correlation %.3g at lag %zu, band +-%.3g): the model misses dynamics the input excites; try a "
        "higher order, a delay or a dead zone (--structure auto), or check the record for feedback.",
        tests.independence.statistic, tests.independence.values.size(), tests.independence.threshold,
        tests.independence.largest, tests.independence.largest_lag, tests.independence.band));
}

}  // namespace

std::vector<std::string> fit_warnings(const SampledRecord& data, const IdentificationResult& r, bool delay_at_limit) {
  std::vector<std::string> w;
  const IdentificationOptions& o = r.options;
  const bool speed = o.output == OutputKind::speed;
  if (r.fit_percent < o.warn_fit_percent) {
    std::string s = printf_string("The fit is only %.1f %% (below %.0f %%): the model reproduces little of the record. ",
                                  r.fit_percent, o.warn_fit_percent);
    s += !r.residual_tests.independence.passed()
             ? "Its residuals follow the input, so it misses dynamics the input excites: try another structure "
               "(--structure auto), a delay (--delay) or a dead zone (--dead-zone)."
             : "Its residuals do not follow the input: the record is mostly noise or disturbance, or the output is "
               "not what --output says.";
    w.push_back(s);
  }
  if (delay_at_limit)
    w.push_back(printf_string("The estimated delay (%.4g ms, %zu samples) is at the search limit (--max-delay %zu): "
                              "the true delay may be longer; raise --max-delay.",
                              1e3 * r.model.delay_s, r.delay_samples(), o.max_delay_samples));
  // The start: at rest before the record (x0 = 0), or an estimated state that rest must allow.
  if (o.estimate_initial_state)
    estimated_start_warnings(data, r, speed, w);
  else
    rest_start_warnings(data, speed, w);
  nyquist_warning(data, r, w);
  residual_warnings(r, w);
  return w;
}

}  // namespace fsmc::identification::detail
