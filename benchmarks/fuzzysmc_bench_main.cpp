// The main of fuzzysmc_bench (every bench_*.cpp in one binary) and of each bench_<name>: Google
// Benchmark's console table, then the ratios each file registered (fuzzysmc_bench.hpp) and the
// fuzzy-inference table, both from this run's own measurements.
//   build/fuzzysmc_bench                                   everything but the whole tunings
//   build/fuzzysmc_bench --benchmark_filter=Flc --table-out flc.md
//   build/fuzzysmc_bench --benchmark_repetitions=5        the cheapest of five counts
// --table-out FILE also writes the two tables to FILE (Markdown, replaced atomically).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fuzzysmc_bench.hpp"

namespace fsmc::bench {

namespace {

std::vector<Ratio>& ratios() {
  static std::vector<Ratio> registered;
  return registered;
}

std::vector<std::string>& long_runs() {
  static std::vector<std::string> registered;
  return registered;
}

struct Measured {
  double cost_ns = 0.0;
  std::string label;
  std::map<std::string, double> counters;
};

double nanoseconds_per(benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond: return 1.0;
    case benchmark::kMicrosecond: return 1e3;
    case benchmark::kMillisecond: return 1e6;
    case benchmark::kSecond: return 1e9;
  }
  return 1.0;
}

//! The console table as usual; every iteration run kept (the cheapest of repetitions) for the
//! tables printed after it.
class Report : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      Measured m{.label = run.report_label};
      for (const auto& [name, counter] : run.counters) m.counters[name] = counter.value;
      const auto per_sample = m.counters.find("per_sample");
      const bool real = run.run_name.time_type == "real_time";
      m.cost_ns = per_sample != m.counters.end()
                      ? 1e9 * per_sample->second
                      : (real ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime()) * nanoseconds_per(run.time_unit);
      const auto [it, inserted] = measured_.try_emplace(run.benchmark_name(), m);
      if (inserted) order_.push_back(run.benchmark_name());
      if (!inserted && m.cost_ns < it->second.cost_ns) it->second = m;
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    text_ = ratio_table() + inference_table();
    std::fputs(text_.c_str(), stdout);
  }

  [[nodiscard]] const std::string& text() const noexcept { return text_; }

private:
  [[nodiscard]] const Measured* find(const std::string& name) const {
    const auto it = measured_.find(name);
    return it == measured_.end() || !(it->second.cost_ns > 0.0) ? nullptr : &it->second;
  }

  [[nodiscard]] std::string ratio_table() const {
    std::ostringstream out;
    bool any = false;
    char line[512];
    for (const Ratio& r : ratios()) {
      const Measured* item = find(r.item);
      const Measured* reference = find(r.reference);
      if (!item || !reference) continue;
      if (!any) {
        out << "\n## Ratios, each to a reference measured in this run (CPU time; real time for threads)\n\n"
            << "| what | item | reference | item cost | ratio |\n|---|---|---|---:|---:|\n";
        any = true;
      }
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %.3gx |\n", r.what.c_str(), r.item.c_str(),
                    r.reference.c_str(), human(item->cost_ns).c_str(), item->cost_ns / reference->cost_ns);
      out << line;
    }
    return out.str();
  }

  [[nodiscard]] std::string inference_table() const {
    const Measured* reference = find(inference_reference);
    std::ostringstream out;
    bool any = false;
    char line[512];
    for (const std::string& name : order_) {
      const Measured& m = measured_.at(name);
      const auto error = m.counters.find("max_error");
      if (error == m.counters.end()) continue;
      if (!any) {
        out << "\n## The diagonal fuzzy controller: one inference, same inputs, error from the exact map\n\n"
            << "| tool | setting | ns/inference | ratio to the closed form | max error | monotone |\n"
            << "|---|---|---:|---:|---:|---|\n";
        any = true;
      }
      const std::size_t bar = m.label.find('|');
      const std::string tool = bar == std::string::npos ? name : m.label.substr(0, bar);
      const std::string setting = bar == std::string::npos ? m.label : m.label.substr(bar + 1);
      const auto monotone = m.counters.find("monotone");
      std::snprintf(line, sizeof line, "| %s | %s | %.1f | %s | %.2g | %s |\n", tool.c_str(), setting.c_str(),
                    m.cost_ns, reference ? (printed(m.cost_ns / reference->cost_ns) + "x").c_str() : "-",
                    error->second,
                    monotone == m.counters.end() ? "-" : (monotone->second == 1.0 ? "yes" : "no"));
      out << line;
    }
    return out.str();
  }

  static std::string printed(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", x);
    return text;
  }

  //! ns, us, ms or s, three digits.
  static std::string human(double ns) {
    const char* unit = "ns";
    for (const char* next : {"us", "ms", "s"}) {
      if (ns < 1e3) break;
      ns /= 1e3;
      unit = next;
    }
    return printed(ns) + " " + unit;
  }

  std::map<std::string, Measured> measured_;
  std::vector<std::string> order_;  // the runs' names in the order they ran
  std::string text_;
};

//! Takes --table-out FILE (or --table-out=FILE) out of argv; InputError when FILE is missing.
std::optional<std::filesystem::path> take_table_out(int& argc, char** argv) {
  std::optional<std::filesystem::path> file;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--table-out") {
      if (i + 1 >= argc) throw InputError("--table-out: expected a file name after it");
      file = argv[++i];
    } else if (arg.starts_with("--table-out=")) {
      file = std::string(arg.substr(12));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  return file;
}

bool has_filter(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]).starts_with("--benchmark_filter")) return true;
  return false;
}

}  // namespace

int report_ratios(std::vector<Ratio> more) {
  ratios().insert(ratios().end(), more.begin(), more.end());
  return static_cast<int>(more.size());
}

int run_only_when_named(std::vector<std::string> names) {
  long_runs().insert(long_runs().end(), names.begin(), names.end());
  return static_cast<int>(names.size());
}

}  // namespace fsmc::bench

int main(int argc, char** argv) {
  using namespace fsmc;
  std::optional<std::filesystem::path> table_out;
  try {
    table_out = bench::take_table_out(argc, argv);
    if (table_out) io::check_output_file(*table_out, {}, "--table-out");
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", argv[0], error.what());
    return 2;
  }
  const bool filtered = bench::has_filter(argc, argv);  // before Initialize takes the flags out
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  if (!filtered && !bench::long_runs().empty()) {
    std::string skip = "-^(";
    for (const std::string& name : bench::long_runs()) skip += (skip.size() > 3 ? "|" : "") + name;
    benchmark::SetBenchmarkFilter(skip + ")");
  }
  bench::Report report;
  benchmark::RunSpecifiedBenchmarks(&report);
  benchmark::Shutdown();
  if (table_out) {
    try {
      io::replace_files({{*table_out, report.text()}});
    } catch (const std::exception& error) {
      std::fprintf(stderr, "%s: %s\n", argv[0], error.what());
      return 1;
    }
  }
  return 0;
}
