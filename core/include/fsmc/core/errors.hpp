// The ways a computation refuses to go on.
//
// InputError: the caller asked for something impossible or malformed (a negative link, c0 <= 0,
// an unreachable point). The message names the field or the leg and says what was expected, so
// the CLI can print it as the one line the user sees.
// SimulationDiverged: the inputs were valid but the closed loop blew up; it records when and
// where, because that is what the user needs to find the bad gain.
// SolverFailed: an optimiser (identification, tuning) ended without an answer to trust.
#pragma once

#include <stdexcept>
#include <string>

namespace fsmc {

class InputError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

class SimulationDiverged : public std::runtime_error {
public:
  SimulationDiverged(const std::string& message, double time_s, int leg)
      : std::runtime_error(message), time_s_(time_s), leg_(leg) {}
  [[nodiscard]] double time_s() const noexcept { return time_s_; }
  //! 1-based leg number as the paper counts them (A1, A2, A3); 0 for a single-leg run, or when
  //! no one leg is to blame (the legs no longer meet at one end point).
  [[nodiscard]] int leg() const noexcept { return leg_; }

private:
  double time_s_;
  int leg_;
};

//! A solver (identification, tuning) that ended without a usable answer: it did not converge
//! within its iterations, or could not proceed. The message carries the solver's own words. The
//! CLI turns it into one line on stderr and exit code 3, and writes nothing.
class SolverFailed : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace fsmc
