// What a bench_*.cpp tells the report that follows Google Benchmark's table (fuzzysmc_bench_main.cpp,
// the main of fuzzysmc_bench and of every bench_<name>): ratios to references measured in the same
// run, the rows of the fuzzy-inference table, and the benchmarks too long to run unless named.
//
// The cost of a run is its counter "per_sample" (seconds per item: a leg step, a disturbance
// value) when it has one, else its time per iteration: real time for UseRealTime benchmarks
// (threads), CPU time otherwise (the machine is shared; wall time counts the others' work). Of
// repeated runs (--benchmark_repetitions) the cheapest counts.
#pragma once

#include <string>
#include <vector>

namespace fsmc::bench {

//! "item costs ratio x reference": both benchmark names as the table prints them.
struct Ratio {
  std::string item;
  std::string reference;
  std::string what;  //!< what the ratio says, e.g. "fuzzy leg step / exact ZOH plant step"
};

//! Adds ratios to the report, printed when both runs ran. Returns how many, so that a file can
//! register them statically:  [[maybe_unused]] const int ratios = bench::report_ratios({...});
int report_ratios(std::vector<Ratio> ratios);

//! Benchmarks that take minutes (whole tunings): left out unless --benchmark_filter is given.
int run_only_when_named(std::vector<std::string> names);

//! The fuzzy-inference table's rows are the runs with a "max_error" counter (largest |U - U_exact|
//! over a dense sweep), labelled "tool|setting", optionally with a "monotone" counter (1 or 0);
//! their ratio column is against this run, the closed-form exact centroid.
inline constexpr const char* inference_reference = "BM_FlcClosedForm";

}  // namespace fsmc::bench
