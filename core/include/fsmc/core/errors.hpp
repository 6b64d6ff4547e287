// The ways a computation refuses to go on, each by whose doing it is (the CLI maps them to exit
// codes: input 2, solver 3, output 1; a logic error is ours, never the user's fault).
//
// InputError: the caller asked for something impossible or malformed (a negative link, c0 <= 0,
// an unreachable point). The message names the field or the leg and says what was expected, so
// the CLI can print it as the one line the user sees; place() carries the same place as data
// (file, line, column, key or flag), so that a reader can point into its file and the Python
// module can raise with attributes, without reading the message.
// OutputError: a result could not be written where it was asked for (a folder that is not ours,
// a full disk, a file in the way); the message says where and what is kept.
// SimulationDiverged: the inputs were valid but the closed loop blew up; it records when and
// where, because that is what the user needs to find the bad gain.
// SolverFailed: an optimiser (identification, tuning) ended without an answer to trust.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace fsmc {

//! Where a bad input is, as far as the thrower knows it; empty members are unknown.
struct InputPlace {
  std::string file;        //!< as the user named it
  std::size_t line = 0;    //!< 1-based; 0: unknown
  std::size_t column = 0;  //!< 1-based; 0: unknown
  //! What the user wrote, in their words: a YAML path ("controllers.fuzzy.c0"), a flag
  //! ("--weights"), a column ("data.y[3]").
  std::string key;
};

class InputError : public std::invalid_argument {
public:
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}
  //! `key`: the field or flag the message is about (place().key).
  InputError(const std::string& message, std::string key) : std::invalid_argument(message) {
    place_.key = std::move(key);
  }
  InputError(const std::string& message, InputPlace place)
      : std::invalid_argument(message), place_(std::move(place)) {}
  [[nodiscard]] const InputPlace& place() const noexcept { return place_; }

private:
  InputPlace place_;
};

class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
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
