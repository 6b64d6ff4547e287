// The tuning suite's allocation check (support/allocation_counter.cpp is linked into this suite).
#include <gtest/gtest.h>

#include "fsmc/tuning/objective.hpp"
#include "support/allocation_counter.hpp"
#include "tuning_fixture.hpp"

namespace fsmc::tuning {
namespace {

//! Heap allocations of one evaluation (after a first one has sized the scratch), on a motion of
//! `duration_s` with the noisy case included.
std::size_t allocations_of_an_evaluation(double duration_s) {
  Scenario s = test::short_scenario();
  s.task_motion().duration_s = duration_s;
  std::vector<TuningCase> cases{{.name = "nominal", .scenario = s},
                                {.name = "noise", .scenario = s, .noise = {.position_rad = 1e-6}}};
  Objective objective(ControllerKind::fuzzy, cases, s.gains, {.space = ErrorSpace::task, .threads = 1});
  ControllerGains g = s.gains;
  g.fuzzy.k = 0.1;
  (void)objective.evaluate(g);
  test::AllocationCounter counter;
  (void)objective.evaluate(g);
  return counter.allocations();
}

TEST(Objective, AnEvaluationAllocatesTheSameWhateverTheLengthOfTheRun) {
  // Controllers, their clones and the result are allocated per evaluation; nothing per sample.
  EXPECT_EQ(allocations_of_an_evaluation(2.0), allocations_of_an_evaluation(1.0));
}

}  // namespace
}  // namespace fsmc::tuning
