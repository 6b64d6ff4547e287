// Our FIS file in GNU Octave's fuzzy-logic-toolkit (Debian: octave-fuzzy-logic-toolkit), whose
// readfis and evalfis follow MATLAB's: the file must load there as MATLAB's format and give the
// diagonal controller's switching term (FuzzySmc's closed form, the reference) within the
// sampling error of evalfis' centroid (1001 points over the output range, dx = range / 1000).
// Skipped when octave-cli or the toolkit is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "fsmc/core/sliding_mode.hpp"

namespace fsmc {
namespace {

TEST(FisInOctave, ReadfisAndEvalfisGiveTheDiagonalLaw) {
  const test::ScratchFolder scratch("fis-octave");
  if (std::system("octave-cli --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "octave-cli not found";
  const auto fis = scratch / "fuzzy.fis";
  const auto r = test::run_fuzzysmc("export --gains tests/cli/golden/gains.yaml --controller fuzzy --format fis --out " +
                                    fis.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Over the whole input range (the toolkit's evalfis refuses inputs beyond it), at 101 points:
  // the toolkit is interpreted, about 50 ms a point.
  std::ofstream(scratch / "check_fis.m") << "pkg load fuzzy-logic-toolkit\n"
                                            "fis = readfis('fuzzy.fis');\n"
                                            "s = linspace(fis.input(1).range(1), fis.input(1).range(2), 101)';\n"
                                            "dlmwrite('out.txt', [s evalfis(s, fis, 1001)], 'precision', '%.17g');\n";
  const std::string command = "cd '" + scratch.string() + "' && octave-cli -q --no-gui check_fis.m >octave.txt 2>&1";
  if (std::system(command.c_str()) != 0) {
    const std::string log = test::slurp(scratch / "octave.txt");
    if (log.find("package") != std::string::npos && log.find("fuzzy-logic-toolkit") != std::string::npos &&
        log.find("not installed") != std::string::npos)
      GTEST_SKIP() << "octave's fuzzy-logic-toolkit is not installed";
    FAIL() << "octave failed:\n" << log;
  }
  const FuzzySmcGains g{.surface = {.c0 = 12345.678, .c1 = 201.5}, .k = 0.05, .input_scale = 0.37,
                        .output_scale = 0.52, .spread_alpha = 1.3};  // as in tests/cli/golden/gains.yaml
  const FuzzySmc law(ThirdOrderPlant{.b0 = 3007.48}, g);
  std::ifstream in(scratch / "out.txt");
  double s = 0.0, u = 0.0, worst = 0.0;
  char comma = 0;
  int points = 0;
  while (in >> s >> comma >> u) {
    worst = std::max(worst, std::abs(u - law.fuzzy_term(s)));
    ++points;
  }
  ASSERT_EQ(points, 101);
  const double dx = 2.0 * 3.0 * g.output_scale / 1000.0;
  EXPECT_LE(worst, dx * dx);
  std::printf("Octave readfis/evalfis (1001 points): max |u - FuzzySmc| = %.3g V (dx^2 = %.3g)\n", worst, dx * dx);
}

}  // namespace
}  // namespace fsmc
