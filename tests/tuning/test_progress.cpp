#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fsmc/tuning/progress.hpp"

namespace fsmc::tuning {
namespace {

const SearchProgress midway{.stage = "global",
                            .evaluations = 300,
                            .max_evaluations = 600,
                            .best_cost = 0.112345,
                            .elapsed_s = 2.14,
                            .remaining_s = 1.96};

TEST(FormatProgress, DrawsABarOfTheBudgetUsedOnATerminal) {
  EXPECT_EQ(format_progress(midway, true, 10), "global [#####.....]  300/600  best 0.112345  2.1 s, ~2.0 s left");
  SearchProgress done = midway;
  done.evaluations = 600;
  done.best_feasible = false;
  EXPECT_EQ(format_progress(done, true, 4), "global [####]  600/600  best 0.112345 (misses a goal)  2.1 s, ~2.0 s left");
}

TEST(FormatProgress, WritesPlainLinesElsewhere) {
  EXPECT_EQ(format_progress(midway, false),
            "tune: global 300/600 evaluations, best 0.112345, 2.1 s elapsed, ~2.0 s left");
}

std::string printed(bool terminal) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* stream = open_memstream(&buffer, &size);
  ProgressPrinter printer(stream, terminal);
  printer(midway);
  SearchProgress last = midway;
  last.finished = true;
  last.stage = "done";
  printer(last);
  std::fclose(stream);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(ProgressPrinter, RedrawsOneLineOnATerminalAndEndsIt) {
  const std::string text = printed(true);
  EXPECT_EQ(text.rfind('\r', 0), 0u) << "each report starts by returning to the line's start";
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\033[K"), std::string::npos) << "the rest of a longer old line is cleared";
}

TEST(ProgressPrinter, WritesOneLinePerReportElsewhere) {
  const std::string text = printed(false);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\033'), std::string::npos);
}

}  // namespace
}  // namespace fsmc::tuning
