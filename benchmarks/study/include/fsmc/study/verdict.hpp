// The paper's claims, each checked against the study's numbers. A claim is judged by a ratio with
// a threshold stated beside it, for the fuzzy law, and set against the other laws, so that the
// report says what is true, including where classic SMC, super-twisting or PID does better.
//   smooth      "the output is smooth, and has no obvious oscillation": fuzzy chattering / classic
//               chattering on the nominal case; smooth below 0.1
//   superposed  "the expectation and actual angular displacement curves superpose nearly": fuzzy
//               max |e| / the largest joint excursion of the motion; superposed below 1 %
//   rejection   "the anti-interference ability is strong": max |e| with the disturbance doubled /
//               nominal; a linear loop doubles it (2), an invariant one keeps it (1); strong below 1.5
//   insensitive "the change to the object's parameters is insensitive": worst max |e| with the
//               model off by +-20 % / nominal; insensitive below 1.5
#pragma once

#include <string>
#include <vector>

#include "fsmc/study/study.hpp"

namespace fsmc::study {

struct ClaimCheck {
  std::string claim;      //!< the paper's words
  std::string measure;    //!< how it is measured
  double fuzzy_ratio = 0.0;
  double threshold = 0.0;
  bool supported = false;
  //! The same ratio for every controller, in study order.
  std::vector<std::pair<std::string, double>> ratios;
  std::string finding;  //!< one paragraph: what the numbers show, and who does best
};

[[nodiscard]] std::vector<ClaimCheck> check_claims(const StudyResult& result);

}  // namespace fsmc::study
