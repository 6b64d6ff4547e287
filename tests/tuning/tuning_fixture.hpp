// Shared by the tuning tests: the paper's robot, servo and disturbance on a short motion, 10 mm in
// 1 s (1.3 s in all: 1301 samples per leg instead of 11 501; the joints move about as fast as in
// the paper's 50 mm in 10 s times two, well inside the 10 V limit), so that an evaluation costs a
// fraction of a millisecond and a search of a few hundred evaluations well under a second.
#pragma once

#include <vector>

#include "fsmc/core/scenario.hpp"
#include "fsmc/tuning/cases.hpp"

namespace fsmc::test {

inline Scenario short_scenario() {
  Scenario s = Scenario::paper();
  s.name = "short";
  s.task_motion().end_m = Vec2(0.26, 0.26);
  s.task_motion().duration_s = 1.0;
  s.task_motion().rest_before_s = 0.1;
  s.task_motion().rest_after_s = 0.2;
  return s;
}

inline std::vector<tuning::TuningCase> short_case() { return {{.name = "nominal", .scenario = short_scenario()}}; }

}  // namespace fsmc::test
