// A servo's plant b0 / (s^3 + a2 s^2 + a1 s) identified from a measured record (fsmc::io reads the
// CSV, fsmc::identification fits it by output error):
//   identify_plant RECORD.csv
// The record has the columns t_s, u_v, y_rad (see fsmc/io/record_csv.hpp for other names and
// units), e.g. the repository's scenarios/servo-step.csv, a step of the paper's motor, or a PRBS
// record of it from `fuzzysmc identify --make-sample prbs.csv --input prbs`. A step determines
// b0/a1 and a2/a1; b0, a1 and a2 apart need an input that shows the transient (a PRBS).
#include <cstdio>
#include <exception>

#include "fsmc/core/errors.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/io/record_csv.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: identify_plant RECORD.csv\n");
    return 2;
  }
  try {
    const fsmc::SampledRecord record = fsmc::io::load_record_csv(argv[1]);
    // The third order, the plant at rest before t_0: every option at its default.
    const fsmc::identification::IdentificationResult fit = fsmc::identification::identify(record);
    std::printf("%s\n", fit.brief_report().c_str());
    if (!fit.converged()) {
      std::fprintf(stderr, "identify_plant: the fit did not converge: %s\n", fit.message.c_str());
      return 3;
    }
    for (const fsmc::identification::CoefficientEstimate& c : fit.coefficients)
      if (c.estimated) std::printf("%s = %.9g +- %.3g\n", c.name.c_str(), c.value, c.standard_error);
    // What a step determines best: the speed per volt the ramp settles to.
    const fsmc::ThirdOrderPlant plant = fit.plant();
    std::printf("velocity gain b0/a1 = %.9g rad/s per V\n", plant.b0 / plant.a1);
    std::printf("fit = %.4f %%\n", fit.fit_percent);
  } catch (const fsmc::InputError& e) {  // a bad record: one line naming the file, line and column
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "identify_plant: %s\n", e.what());
    return 1;
  }
}
