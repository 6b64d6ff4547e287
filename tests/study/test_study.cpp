#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsmc/study/study.hpp"

namespace fsmc::study {
namespace {

TEST(RunStudy, GainsGivenForNoControllerOfTheStudyAreADefectFoundBeforeAnythingRuns) {
  bool progressed = false;
  StudyOptions options{.quick = true};
  options.given_gains = std::map<std::string, GivenGains>{{"fuzzy_papr", {.gains = {}, .source = "file x"}}};
  options.progress = [&](const std::string&) { progressed = true; };
  EXPECT_THAT([&] { (void)run_study(Scenario::paper(), options); },
              ::testing::ThrowsMessage<std::logic_error>(::testing::HasSubstr("'fuzzy_papr'")));
  EXPECT_FALSE(progressed) << "nothing ran";
}

TEST(StudyControllers, AreEveryKindAndTheFuzzyLawAsThePaperMeansIt) {
  std::vector<std::string> names;
  for (const auto& [kind, name] : study_controllers()) names.push_back(name);
  EXPECT_THAT(names, ::testing::Contains("fuzzy_paper"));
  EXPECT_EQ(names.size(), all_controller_kinds.size() + 1);
}

}  // namespace
}  // namespace fsmc::study
