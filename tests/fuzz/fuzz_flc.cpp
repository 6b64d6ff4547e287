// libFuzzer: the FLL and FIS readers (fuzzy_interchange.hpp) on arbitrary bytes. Each must answer
// with a rule base or an InputError. What it accepts must be a law a controller can run: at every
// input, in and beyond the input range, a finite output inside the output universe (a centroid
// of sets within it) or the no-rule-fires default.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"

namespace {

void check(const fsmc::fuzzy::MamdaniRuleBase& flc) {
  const fsmc::fuzzy::Universe in = flc.input().universe, out = flc.output().universe;
  const double width = in.max - in.min, slack = 1e-9 * (out.max - out.min);
  for (int i = -10; i <= 110; ++i) {
    const double u = flc.evaluate(in.min + 0.01 * i * width);
    if (!std::isfinite(u)) std::abort();
    // The centroid of sets clipped to the output universe lies in it; the default may lie anywhere.
    if ((u < out.min - slack || u > out.max + slack) && u != flc.default_output()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(fsmc::io::parse_fll(text, "fuzz.fll"));
  } catch (const fsmc::InputError&) {
  }
  try {
    check(fsmc::io::parse_fis(text, "fuzz.fis"));
  } catch (const fsmc::InputError&) {
  }
  return 0;
}
