#include "fsmc/identification/record_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc::identification {

namespace {

//! Segments shorter than this (in units of the mean step) are dropped, and lengths closer than
//! this are one: timestamps read from text differ from their nominal values by ~1e-13 of a step.
constexpr double length_tolerance = 1e-9;

//! The held input v after the offset and the dead zone, and its derivatives by each.
struct HeldInput {
  double v = 0.0;
  double dv_doffset = 0.0;
  double dv_ddead = 0.0;
};

HeldInput held_input(double u, double offset, double dead_zone) noexcept {
  const double x = u - offset;
  if (!(std::abs(x) > dead_zone)) return {};
  const double sign = x > 0.0 ? 1.0 : -1.0;
  return {.v = x - sign * dead_zone, .dv_doffset = -1.0, .dv_ddead = -sign};
}

//! The columns simulate() may fill, each at most once: a program's misuse (invalid_argument).
std::array<bool, model_columns> wanted_columns(std::span<const std::size_t> columns, int degree) {
  std::array<bool, model_columns> wanted{};
  for (const std::size_t c : columns) {
    const bool absent = (degree < 3 && (c == col_a2 || c == col_ddy0));
    if (c >= model_columns || wanted[c] || absent)
      throw std::invalid_argument("record simulator: column " + std::to_string(c) + " is unknown, repeated or not in the model");
    wanted[c] = true;
  }
  return wanted;
}

}  // namespace

RecordSimulator::RecordSimulator(std::span<const double> t, double delay_s, ModelOrder order, OutputKind output)
    : samples_(t.size()), h_(0.0), delay_s_(delay_s), order_(order), output_(output) {
  const std::size_t n = t.size();
  if (n < 2) throw InputError("record simulator: at least two sample times are needed, got " + std::to_string(n));
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(t[k])) throw InputError("record simulator: t[" + std::to_string(k) + "] is not finite");
    if (k > 0 && !(t[k] > t[k - 1]))
      throw InputError("record simulator: t[" + std::to_string(k) + "] does not increase strictly");
  }
  if (!std::isfinite(delay_s) || delay_s < 0.0)
    reject("record simulator: the delay", "finite and >= 0", delay_s);
  h_ = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  const double tolerance = length_tolerance * h_;

  // Merge the sample instants t_k with the switching instants s_j = t_j + delay: the input is
  // u_j on [s_j, s_j+1), 0 before s_0.
  std::vector<double> raw;
  std::vector<Segment> segments;
  segments.reserve(delay_s > 0.0 ? 2 * n : n);
  raw.reserve(segments.capacity());
  double now = t[0];
  std::size_t k = 1, j = 0;
  std::int32_t input = -1;
  auto add = [&](double end, bool sample_after) {
    // A sliver between a switch and a sample is dropped (the switch is taken at the sample); a
    // segment that ends at a sample is always kept, so that every sample has its output.
    if (sample_after || end - now > tolerance) {
      raw.push_back((end - now) / h_);
      segments.push_back({0, input, sample_after});
    }
    now = end;
  };
  while (k < n) {
    const double next_switch = j < n ? t[j] + delay_s : std::numeric_limits<double>::infinity();
    if (next_switch <= now + tolerance) {
      input = static_cast<std::int32_t>(j++);
    } else if (next_switch < t[k] - tolerance) {
      add(next_switch, false);
      input = static_cast<std::int32_t>(j++);
    } else {
      add(t[k], true);
      ++k;
    }
  }

  // The distinct lengths: sorted, and a length within the tolerance of the previous one is that one.
  std::vector<double> sorted = raw;
  std::sort(sorted.begin(), sorted.end());
  for (const double length : sorted)
    if (lengths_.empty() || length - lengths_.back() > length_tolerance) lengths_.push_back(length);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const auto above = std::upper_bound(lengths_.begin(), lengths_.end(), raw[s] + length_tolerance);
    segments[s].length = static_cast<std::uint32_t>(std::distance(lengths_.begin(), above) - 1);
  }
  segments_ = std::move(segments);
  transitions_.resize(lengths_.size());
}

bool RecordSimulator::set_model(const ServoModel& model, bool with_derivatives) noexcept {
  if (model.degree() != degree_of(order_)) return false;
  const double h = h_;
  if (model.degree() == 3) {
    alpha_ = {model.a0 * h * h * h, model.a1 * h * h, model.a2 * h};
    beta_ = model.b0 * h * h * h;
  } else {
    alpha_ = {model.a0 * h * h, model.a1 * h, 0.0};
    beta_ = model.b0 * h * h;
  }
  offset_ = model.input_offset_v;
  dead_zone_ = model.dead_zone_v;
  with_derivatives_ = with_derivatives;
  for (std::size_t i = 0; i < lengths_.size(); ++i)
    if (!companion_transition(model.degree(), alpha_, lengths_[i], with_derivatives, transitions_[i])) return false;
  return std::isfinite(beta_);
}

void RecordSimulator::simulate(std::span<const double> u, const Eigen::Vector3d& x0, std::span<double> y,
                               std::span<double> jacobian, std::span<const std::size_t> columns) {
  const std::size_t n = samples_;
  const int degree = degree_of(order_);
  if (y.size() != n || u.size() < n - 1)
    throw std::invalid_argument("record simulator: " + std::to_string(n) + " samples need " + std::to_string(n) +
                     " outputs and at least " + std::to_string(n - 1) + " inputs, got " + std::to_string(y.size()) +
                     " and " + std::to_string(u.size()));
  const bool with_jacobian = !jacobian.empty();
  const std::size_t m = columns.size();
  const std::array<bool, model_columns> wanted = wanted_columns(columns, degree);
  if (with_jacobian && (jacobian.size() != m * n || !with_derivatives_))
    throw std::invalid_argument("record simulator: the jacobian needs " + std::to_string(m * n) +
                     " values and a model set with derivatives");

  const double h = h_;
  const std::size_t out = output_ == OutputKind::angle ? 0 : 1;  // y = z_0, or y' = z_1 / h
  const double out_scale = output_ == OutputKind::angle ? 1.0 : 1.0 / h;
  // Back to SI: dy/da_i = dy/dalpha_i h^(n-i), dy/db0 = dy/dbeta h^n, dy/dx0_j = dy/dz0_j h^j.
  const double hn = degree == 3 ? h * h * h : h * h;
  const std::array<double, 3> alpha_to_si = degree == 3 ? std::array<double, 3>{h * h * h, h * h, h}
                                                        : std::array<double, 3>{h * h, h, 0.0};
  const std::array<double, 3> state_to_si = {1.0, h, h * h};
  std::array<bool, 3> alpha_wanted{};
  for (std::size_t i = 0; i < 3; ++i) alpha_wanted[i] = with_jacobian && wanted[col_a0 + i];
  const bool beta_wanted = with_jacobian && wanted[col_b0];
  const bool offset_wanted = with_jacobian && wanted[col_offset];
  const bool dead_zone_wanted = with_jacobian && wanted[col_dead_zone];
  const bool state_wanted = with_jacobian && (wanted[col_y0] || wanted[col_dy0] || wanted[col_ddy0]);

  Eigen::Vector3d z(x0(0), h * x0(1), degree == 3 ? h * h * x0(2) : 0.0);
  std::array<Eigen::Vector3d, 3> dz_dalpha = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                              Eigen::Vector3d::Zero()};
  Eigen::Vector3d dz_dbeta = Eigen::Vector3d::Zero(), dz_doffset = Eigen::Vector3d::Zero(),
                  dz_ddead = Eigen::Vector3d::Zero();
  Eigen::Matrix3d dz_dz0 = Eigen::Matrix3d::Identity();
  std::array<double, model_columns> full{};

  std::size_t k = 0;
  auto write = [&] {
    y[k] = out_scale * z(out);
    if (!with_jacobian) return;
    for (std::size_t i = 0; i < 3; ++i) full[col_a0 + i] = out_scale * dz_dalpha[i](out) * alpha_to_si[i];
    full[col_b0] = out_scale * dz_dbeta(out) * hn;
    for (std::size_t i = 0; i < 3; ++i) full[col_y0 + i] = out_scale * dz_dz0(out, i) * state_to_si[i];
    full[col_offset] = out_scale * dz_doffset(out);
    full[col_dead_zone] = out_scale * dz_ddead(out);
    double* row = jacobian.data() + m * k;
    for (std::size_t i = 0; i < m; ++i) row[i] = full[columns[i]];
  };
  write();
  for (const Segment& s : segments_) {
    const auto [v, dv_doffset, dv_ddead] =
        s.input >= 0 ? held_input(u[static_cast<std::size_t>(s.input)], offset_, dead_zone_) : HeldInput{};
    const CompanionTransition& tr = transitions_[s.length];
    const double f = beta_ * v;
    // The sensitivities use z before the step, so they are updated first.
    for (std::size_t i = 0; i < 3; ++i)
      if (alpha_wanted[i]) dz_dalpha[i] = tr.phi * dz_dalpha[i] + tr.dphi[i] * z + tr.dgamma[i] * f;
    if (beta_wanted) dz_dbeta = tr.phi * dz_dbeta + tr.gamma * v;
    if (offset_wanted) dz_doffset = tr.phi * dz_doffset + tr.gamma * (beta_ * dv_doffset);
    if (dead_zone_wanted) dz_ddead = tr.phi * dz_ddead + tr.gamma * (beta_ * dv_ddead);
    if (state_wanted) dz_dz0 = tr.phi * dz_dz0;
    z = tr.phi * z + tr.gamma * f;
    if (s.sample_after) {
      ++k;
      write();
    }
  }
}

}  // namespace fsmc::identification
