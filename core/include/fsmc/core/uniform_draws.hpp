// Uniform draws from a std::mt19937_64's top 53 bits. std::uniform_real_distribution (and the
// normal distributions built on it) are not specified bit for bit and differ between standard
// libraries; these are, so a seed gives the same numbers on every toolchain. Every random draw of
// the project (disturbances, sensor noise, excitation signals, the tuner's restarts, the study's
// drawn robots) starts from one of these two.
#pragma once

#include <random>

namespace fsmc {

//! Uniform in [0, 1): k / 2^53 for the generator's top 53 bits k.
[[nodiscard]] inline double uniform_01(std::mt19937_64& generator) {
  return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

//! Uniform in (0, 1]: (k + 1) / 2^53, never 0, so that a logarithm of it is finite (Box-Muller).
[[nodiscard]] inline double uniform_01_never_zero(std::mt19937_64& generator) {
  return (static_cast<double>(generator() >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace fsmc
