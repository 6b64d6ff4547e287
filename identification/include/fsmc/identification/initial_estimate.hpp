// A first guess of the plant from the data alone, so that nobody has to know the answer before
// the fit: the state-variable-filter (SVF) least squares of continuous-time identification (Young;
// what MATLAB's tfest calls the "svf" initialisation).
//
// Filtering both sides of y''' + a2 y'' + a1 y' + a0 y = b0 u with F(s) = 1/(s + lambda)^3 gives
//   (s^3 F y) + a2 (s^2 F y) + a1 (s F y) + a0 (F y) = b0 (F u)    (+ the filter's free response
// to the initial conditions, sum_j c_j s^j F(s), when the plant does not start at rest),
// an equation linear in the coefficients whose regressors are outputs of one third-order filter:
// no derivative of the noisy data is ever taken. The filter is discretised exactly for the
// zero-order-held u and for y interpolated linearly between samples. The estimate depends on
// the bandwidth lambda (too low: the fast poles drown; too high: the noise does), so it is made for
// a ladder of lambdas from 0.5/h down, and the one whose plant best reproduces the record by
// simulation (with b0 and the initial state refitted linearly, as they enter y linearly) wins.
// The same for the second order, with F(s) = 1/(s + lambda)^2.
//
// Records as they come: the filter needs one sample time, so an irregular record is first
// resampled to its mean step (u held, y interpolated linearly), and a speed record is integrated
// (trapezoids) into the angle the model describes. Only the start is made on that working
// record; the fit itself is exact on the original times.
//
// Other starts, for when the fit from the first one fails (identify.hpp's restart): every usable
// candidate of a finer ladder of lambdas, ranked by their simulation error, and an ARX estimate
// (discrete-time least squares y_k + sum alpha_i y_k-i = sum beta_i u_k-i, its poles mapped to
// continuous time by s = ln(z)/h; on the increments y_k - y_k-1 for an integrating model).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/model_structure.hpp"
#include "fsmc/identification/servo_model.hpp"

namespace fsmc::identification {

struct InitialEstimate {
  ThirdOrderPlant plant;  //!< the third-order form (model's lift below third order)
  ServoModel model;       //!< the estimate in the structure's order
  Eigen::Vector3d initial_state = Eigen::Vector3d::Zero();  //!< SI; zero unless estimated
  double filter_bandwidth_rad_s = 0.0;                       //!< lambda of the winning candidate
  double output_error_rms = 0.0;                             //!< rad, of its simulation
  std::size_t candidates = 0;                                //!< lambdas that gave a usable plant
  std::string method;                                        //!< "state-variable filter" or "ARX"
};

//! The SVF estimate for a valid record (see fsmc::find_issue) with the input delayed by
//! `delay_samples`. The plant has a1, a2 > 0 (the ParameterMap's domain): a candidate outside it
//! is dropped, and when every one is, the fallback is the plant with the candidates' median
//! |a1|, |a2| and the b0 that fits best (candidates = 0 then).
[[nodiscard]] InitialEstimate estimate_initial_plant(const SampledRecord& data, const ModelStructure& structure,
                                                     std::size_t delay_samples = 0);

//! The starts to try when the fit from estimate_initial_plant fails, best first (at most
//! `count`): the SVF candidates of a ladder three times as fine, then ARX. Each has a1 (and a2) > 0.
[[nodiscard]] std::vector<InitialEstimate> alternative_starts(const SampledRecord& data,
                                                              const ModelStructure& structure,
                                                              std::size_t delay_samples, std::size_t count = 6);

//! The record the estimates work on: uniform at the mean step (resampled when it is not: u held,
//! y linear between samples), and the angle (a speed record integrated by trapezoids from 0).
[[nodiscard]] SampledRecord working_record(const SampledRecord& data, OutputKind output);

}  // namespace fsmc::identification
