// The core's options tables (simulation_option_fields, ode_sample_option_fields) against the
// structs' validate(): each field refused under its own name by its rule, the defaults accepted.
#include <gtest/gtest.h>

#include <limits>

#include "fsmc/core/ode_sample.hpp"
#include "fsmc/core/simulation.hpp"
#include "support/option_table_checks.hpp"

namespace fsmc {
namespace {

using test::expect_each_field_refused_by_name;
using test::input_error_of;

TEST(OptionTables, EverySimulationFieldIsCheckedByItsRule) {
  EXPECT_EQ(expect_each_field_refused_by_name(
                simulation_option_fields, [](const SimulationOptions& o) { validate(o); }, "simulation"),
            4);
  SimulationOptions late;
  late.delay_samples = max_delay_samples + 1;
  EXPECT_EQ(input_error_of([&] { validate(late); }), "simulation.delay_samples must be <= 1000, got 1001");
  SimulationOptions unlimited;
  unlimited.u_max_v = std::numeric_limits<double>::infinity();  // "no limit" keeps its rule
  EXPECT_NO_THROW(validate(unlimited));
}

TEST(OptionTables, EveryIntegrationFieldIsCheckedByItsRule) {
  EXPECT_EQ(expect_each_field_refused_by_name(
                ode_sample_option_fields, [](const OdeSampleOptions& o) { validate(o); }, "integration"),
            3);
  OdeSampleOptions whole;
  whole.first_step_fraction = 1.0;  // the whole piece is a step
  EXPECT_NO_THROW(validate(whole));
  whole.first_step_fraction = 1.5;
  EXPECT_EQ(input_error_of([&] { validate(whole); }), "integration.first_step_fraction must be in (0, 1], got 1.5");
}

}  // namespace
}  // namespace fsmc
