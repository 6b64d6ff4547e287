#include "fsmc/identification/servo_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fsmc/core/errors.hpp"
#include "fsmc/identification/record_simulator.hpp"

namespace fsmc::identification {

double ServoModel::effective_input(double u) const noexcept {
  const double x = u - input_offset_v;
  if (!(std::abs(x) > dead_zone_v)) return 0.0;
  return x > 0.0 ? x - dead_zone_v : x + dead_zone_v;
}

std::vector<std::complex<double>> ServoModel::poles() const {
  const int n = degree();
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) companion(i, i + 1) = 1.0;
  const double a[3] = {a0, a1, a2};
  for (int j = 0; j < n; ++j) companion(n - 1, j) = -a[j];
  const Eigen::VectorXcd roots = companion.eigenvalues();
  std::vector<std::complex<double>> out(roots.begin(), roots.end());
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return out;
}

ThirdOrderPlant ServoModel::third_order_plant(double lift_pole_rad_s) const {
  if (order == ModelOrder::third) return {.a0 = a0, .a1 = a1, .a2 = a2, .b0 = b0};
  // (s^2 + a1 s + a0)(s + p) = s^3 + (a1 + p) s^2 + (a0 + a1 p) s + a0 p, gain b0 p: G(0) unchanged.
  const double p = lift_pole_rad_s;
  return {.a0 = a0 * p, .a1 = a0 + a1 * p, .a2 = a1 + p, .b0 = b0 * p};
}

std::string ServoModel::to_string() const {
  char line[320];
  std::snprintf(line, sizeof line,
                "%s order: a0 = %.17g, a1 = %.17g, a2 = %.17g, b0 = %.17g, delay = %.17g s, offset = %.17g V, "
                "dead zone = %.17g V",
                std::string(fsmc::to_string(order)).c_str(), a0, a1, a2, b0, delay_s, input_offset_v, dead_zone_v);
  return line;
}

double default_lift_pole_rad_s(const ServoModel& model) {
  double fastest = 0.0;
  for (const auto& p : model.poles()) fastest = std::max(fastest, std::abs(p));
  return 20.0 * std::max(fastest, 1e-9);
}

ServoModel servo_model_of(const ThirdOrderPlant& plant) {
  return {.order = ModelOrder::third, .a0 = plant.a0, .a1 = plant.a1, .a2 = plant.a2, .b0 = plant.b0};
}

std::vector<double> simulate_servo(const ServoModel& model, std::span<const double> t, std::span<const double> u,
                                   OutputKind output, const Eigen::Vector3d& x0) {
  RecordSimulator simulator(t, model.delay_s, model.order, output);
  if (!simulator.set_model(model, false))
    throw InputError("simulate_servo: the model's transition overflows over this record (" + model.to_string() + ")");
  std::vector<double> y(t.size());
  simulator.simulate(u, x0, y);
  return y;
}

}  // namespace fsmc::identification
