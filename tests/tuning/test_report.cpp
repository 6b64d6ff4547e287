#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <random>
#include <sstream>

#include "fsmc/tuning/report.hpp"
#include "tuning_fixture.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::StartsWith;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

double number(const std::string& text) {
  double v = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

TEST(HistoryCsv, HasOneRowPerEvaluationWithTheParametersLast) {
  const TuningResult r = tune_gains(ControllerKind::classic, test::short_case(), {.search = {.max_evaluations = 12}});
  const auto rows = lines(history_csv(r));
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0],
            "evaluation,stage,cost,error_ratio,chatter_ratio,error_term,chatter_term,penalty,max_abs_error,peak_u_v,"
            "diverged,feasible,best_cost,c0,c1,k,epsilon");
  const auto start = fields(rows[1]);
  ASSERT_EQ(start.size(), 17u);
  EXPECT_EQ(start[0], "0");
  EXPECT_EQ(start[1], "start");
  EXPECT_EQ(number(start[2]), r.history[0].evaluation.cost);
  EXPECT_EQ(start[10], "0");
  EXPECT_EQ(start[11], "1");
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(number(start[13 + k]), r.history[0].values[k]);
  const auto last = fields(rows.back());
  EXPECT_EQ(number(last[12]), r.best.cost);
}

TEST(ParetoCsv, HasOneRowPerPointAndTheFrontOnePerFrontPoint) {
  TuningOptions options;
  options.search.max_evaluations = 10;
  const ParetoResult r = pareto_front(ControllerKind::pid, test::short_case(), options, {.points = 2});
  const auto points = lines(pareto_csv(r));
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0],
            "point,chatter_weight,error_weight,error_ratio,chatter_ratio,error,chattering_v_s,feasible,dominated,"
            "evaluations,time_s,kp,ki,kd");
  const auto first = fields(points[1]);
  EXPECT_EQ(first[0], "1");
  EXPECT_EQ(number(first[1]), r.points[0].chatter_weight);
  EXPECT_EQ(number(first[5]), r.points[0].error_ratio * r.error_reference);
  const auto front = lines(front_csv(r));
  EXPECT_EQ(front.size(), r.front.size() + 1);
  EXPECT_THAT(front[0], StartsWith("error_ratio,chatter_ratio,error,chattering_v_s,sweep_point,evaluation,kp"));
}

}  // namespace
}  // namespace fsmc::tuning
