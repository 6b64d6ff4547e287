// How a running search reports itself on stderr: one line with the stage, evaluations done of
// the budget, the best cost so far, the time elapsed and an estimate of the time left. On a
// terminal it is a bar redrawn in place ("\r"); elsewhere (a log, a pipe) a plain line each time.
#pragma once

#include <cstdio>
#include <string>

#include "fsmc/tuning/search.hpp"

namespace fsmc::tuning {

//! The line, without "\r" or "\n". With `bar`, a bar of `bar_width` cells shows the share of the
//! evaluation budget used, e.g.
//!   global [##########..........]  300/600  best 0.11234  2.1 s, ~2.0 s left
//! and without:
//!   tune: global 300/600 evaluations, best 0.11234, 2.1 s elapsed, ~2.0 s left
//! An infeasible best is marked "(misses a goal)".
[[nodiscard]] std::string format_progress(const SearchProgress& progress, bool bar, int bar_width = 24);

//! A progress callback writing format_progress() lines to `stream`: redrawn in place when
//! `terminal`, one per report otherwise; the final report ends the line.
class ProgressPrinter final : public ProgressCallback {
public:
  ProgressPrinter(std::FILE* stream, bool terminal) : stream_(stream), terminal_(terminal) {}
  void operator()(const SearchProgress& progress) override;

private:
  std::FILE* stream_;
  bool terminal_;
};

}  // namespace fsmc::tuning
