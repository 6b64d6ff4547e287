// The solver's parameters: the map round-trips, its chain factors are the exact derivatives of
// the map (checked by differences), and it refuses plants outside its domain.
#include "support/enum_table_checks.hpp"
#include "fsmc/identification/model_structure.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "identification_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using test::input_error_of;

TEST(ParameterMap, HoldsWhatTheStructureEstimatesInOrder) {
  const ParameterMap integrating({}, 1e-3, 1.0, 1.0);
  EXPECT_EQ(integrating.size(), 3u);
  EXPECT_THAT(integrating.names(), ElementsAre("a1", "a2", "b0"));
  const ParameterMap everything({.a0 = A0Mode::free, .estimate_initial_state = true}, 1e-3, 1.0, 1.0);
  EXPECT_THAT(everything.names(), ElementsAre("a1", "a2", "b0", "a0", "y(0)", "y'(0)", "y''(0)"));
  EXPECT_THAT(std::vector<std::size_t>(everything.columns().begin(), everything.columns().end()),
              ElementsAre(col_a1, col_a2, col_b0, col_a0, col_y0, col_dy0, col_ddy0));
}

TEST(ParameterMap, RoundTripsPlantAndInitialStateWithLogarithmsAndScales) {
  const double h = 2e-3;
  const ParameterMap map({.a0 = A0Mode::free, .estimate_initial_state = true}, h, 500.0, -1.0);
  const ThirdOrderPlant plant{.a0 = -70.0, .a1 = 1.2e5, .a2 = 480.0, .b0 = -3000.0};
  const Eigen::Vector3d x0(0.01, -0.4, 25.0);
  const std::vector<double> p = map.to_parameters(plant, x0);
  EXPECT_DOUBLE_EQ(p[0], std::log(1.2e5));
  EXPECT_DOUBLE_EQ(p[2], std::log(3000.0));  // log |b0|, the sign kept by the map
  EXPECT_DOUBLE_EQ(p[3], -70.0 / 500.0);
  EXPECT_DOUBLE_EQ(p[5], -0.4 * h);  // z0 = (y, h y', h^2 y'')
  ThirdOrderPlant back;
  Eigen::Vector3d x0_back;
  map.to_model(p, back, x0_back);
  EXPECT_NEAR(back.a1, plant.a1, 1e-10 * plant.a1);
  EXPECT_NEAR(back.a2, plant.a2, 1e-12 * plant.a2);
  EXPECT_NEAR(back.b0, plant.b0, 1e-12 * 3000.0);
  EXPECT_NEAR(back.a0, plant.a0, 1e-12 * 70.0);
  EXPECT_NEAR((x0_back - x0).norm(), 0.0, 1e-12 * x0.norm());
}

TEST(ParameterMap, UnestimatedQuantitiesComeBackZero) {
  const ParameterMap map({}, 1e-3, 1.0, 1.0);
  ThirdOrderPlant plant;
  Eigen::Vector3d x0(1, 2, 3);
  map.to_model(std::vector<double>{1.0, 2.0, 3.0}, plant, x0);
  EXPECT_EQ(plant.a0, 0.0);
  EXPECT_EQ(x0, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(plant.b0, std::exp(3.0));
}

TEST(ParameterMap, ChainFactorsAreTheDerivativesOfTheMap) {
  const ParameterMap map({.a0 = A0Mode::free, .estimate_initial_state = true}, 1e-3, 300.0, -1.0);
  const std::vector<double> p = map.to_parameters({.a0 = 40.0, .a1 = 9e4, .a2 = 350.0, .b0 = -2500.0},
                                                  Eigen::Vector3d(0.02, 0.3, -8.0));
  std::vector<double> factors(map.size());
  map.chain_factors(p, factors);
  auto quantity = [&](const std::vector<double>& q, std::size_t i) {
    ThirdOrderPlant plant;
    Eigen::Vector3d x0;
    map.to_model(q, plant, x0);
    const double all[7] = {plant.a0, plant.a1, plant.a2, plant.b0, x0(0), x0(1), x0(2)};
    return all[map.columns()[i]];
  };
  for (std::size_t i = 0; i < map.size(); ++i) {
    const double d = 1e-6;
    std::vector<double> plus = p, minus = p;
    plus[i] += d;
    minus[i] -= d;
    const double derivative = (quantity(plus, i) - quantity(minus, i)) / (2 * d);
    EXPECT_NEAR(factors[i], derivative, 1e-7 * std::abs(derivative)) << map.names()[i];
  }
}

TEST(ParameterMap, RefusesPlantsOutsideItsDomainAndBadScales) {
  const ParameterMap map({}, 1e-3, 1.0, 1.0);
  EXPECT_THAT(input_error_of([&] { (void)map.to_parameters({.a1 = -1.0, .a2 = 1.0, .b0 = 1.0}, {}); }),
              HasSubstr("a1 and a2 must be > 0"));
  EXPECT_THAT(input_error_of([&] { (void)map.to_parameters({.a1 = 1.0, .a2 = 1.0, .b0 = -1.0}, {}); }),
              HasSubstr("b0 of sign 1"));
  EXPECT_THAT(input_error_of([] { ParameterMap({}, 0.0, 1.0, 1.0); }), HasSubstr("sample_time_s"));
  EXPECT_THAT(input_error_of([] { ParameterMap({}, 1e-3, 0.0, 1.0); }), HasSubstr("a0_scale"));
}

TEST(A0Mode, NamesRoundTrip) {
  test::check_enum_table<A0Mode>();
  EXPECT_THAT(input_error_of([] { (void)parse_enum<A0Mode>("fixed", "--a0"); }), HasSubstr("--a0: expected zero or free"));
}

}  // namespace
}  // namespace fsmc::identification
