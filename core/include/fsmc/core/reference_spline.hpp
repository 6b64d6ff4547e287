// A reference recorded elsewhere (t and one column per axis or task coordinate), made smooth to
// its third derivative, since the laws' equivalent control needs y_d''' (paper eq. 4):
// u_eq = (y_d''' + a2 y_d'' + a1 y_d' + a0 y_d - ...) / b0.
//
// Every column becomes a quintic B-spline f on one knot vector (degree 5, so f''' is C1 and
// f'''' exists), with de Boor's not-a-knot ends: the knots are the sample times but the second,
// third and their mirror images at the end, which gives as many B-splines as samples, so that
// any quintic polynomial is reproduced exactly (it is a spline of the space that meets every
// condition). Two ways to place f:
//
//  - Samples that are already smooth (tolerance 0): f interpolates them, B c = y. The error of
//    f''' is O(h^3) times y's sixth derivative; a quintic comes back to rounding.
//  - A quantised or noisy record (tolerance sigma > 0): interpolating a quantum q would turn it
//    into y''' noise of about q / h^3. f is the quintic smoothing spline
//        min_c  sum_k (f(t_k) - y_k)^2 + lambda * integral f'''(t)^2 dt
//    (the spline of order 3 of Reinsch and Wahba, whose minimiser is a quintic) with lambda
//    chosen by the discrepancy principle: the rms residual equals sigma, so that f stays as close
//    to the samples as their noise allows and no closer. sigma = sqrt(q^2 / 12 + noise^2): a
//    uniform rounding error of width q has variance q^2 / 12.
//
// The B-spline basis and its derivatives are Eigen's (unsupported/Eigen/Splines), the banded
// systems Eigen's sparse solvers, the penalty's integrals Gauss-Legendre (Boost.Math), exact for
// the quartic f'''^2 on each knot interval.
//
// What noise the smoothing leaves in f''' is stated, not hidden: f'''(t) = w(t)^T y is linear in
// the samples, so white noise of rms sigma on y gives f''' a noise of rms sigma |w(t)|_2
// (jerk_noise_rms), and rounding errors of at most q / 2, however correlated (a slow move's
// quantisation is a staircase, far from white), move f''' by at most (q / 2) |w(t)|_1
// (jerk_quantum_bound). Both are stated at the record's middle: near the ends the spline sees
// samples on one side only and the figures grow.
//
// Units: the columns' own (rad or m) and s; derivatives per s, s^2, s^3.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "fsmc/core/taylor.hpp"

namespace fsmc {

//! What the user states about the record's columns (each in its column's SI unit).
struct ReferenceSmoothing {
  double quantum = 0.0;    //!< the record's resolution (an encoder count, a display digit); 0: none
  double noise_rms = 0.0;  //!< rms noise on the samples beyond the quantum; 0: none

  //! sigma = sqrt(quantum^2 / 12 + noise_rms^2); 0 means the samples are smooth: interpolate.
  [[nodiscard]] double tolerance() const;
};

//! How one column was fitted.
struct ReferenceColumnFit {
  double tolerance = 0.0;       //!< sigma the column was smoothed to (0: interpolated)
  double rms_residual = 0.0;    //!< rms of f(t_k) - y_k (0 to rounding when interpolating)
  double max_residual = 0.0;    //!< largest |f(t_k) - y_k|
  double jerk_noise_rms = 0.0;  //!< rms noise of f''' from white noise of rms sigma on y, mid-record
  //! The most the quantum can move f''' mid-record: (q / 2) |w|_1, whatever the rounding errors'
  //! correlation (a slow move's quantisation is far from white).
  double jerk_quantum_bound = 0.0;
  double lambda = 0.0;          //!< the smoothing weight found (0: interpolated)
  bool at_tolerance = true;     //!< false: even the smoothest f (a parabola) stays within sigma
};

class ReferenceSpline {
public:
  //! Fits every column (each `time_s.size()` samples, time strictly increasing, all finite, at
  //! least 6 samples), column j with smoothing[j] (one entry: every column with it). Throws
  //! InputError naming `source` and the sample for data it cannot fit.
  ReferenceSpline(std::vector<double> time_s, const std::vector<std::vector<double>>& columns,
                  const std::vector<ReferenceSmoothing>& smoothing, const std::string& source);
  ReferenceSpline(std::vector<double> time_s, const std::vector<std::vector<double>>& columns,
                  const ReferenceSmoothing& smoothing, const std::string& source)
      : ReferenceSpline(std::move(time_s), columns, std::vector<ReferenceSmoothing>{smoothing}, source) {}

  [[nodiscard]] std::size_t dimension() const noexcept { return fits_.size(); }
  [[nodiscard]] std::size_t samples() const noexcept { return time_s_.size(); }
  //! t of the last sample minus t of the first: a run follows the record from its first sample.
  [[nodiscard]] double duration_s() const noexcept { return time_s_.back() - time_s_.front(); }
  //! The record's own times and values (as read, in SI units), for figures and reports.
  [[nodiscard]] const std::vector<double>& time_s() const noexcept { return time_s_; }
  [[nodiscard]] const std::vector<ReferenceColumnFit>& fits() const noexcept { return fits_; }
  //! Whether every column was interpolated (no quantum or noise stated).
  [[nodiscard]] bool interpolated() const noexcept {
    for (const ReferenceColumnFit& f : fits_)
      if (f.tolerance > 0.0) return false;
    return true;
  }

  //! Every column's f, f', f''/2, f'''/6 at t seconds after the first sample (Taylor<3>: the
  //! series coefficients), into out (dimension() long). Beyond the record the end pieces extend.
  //! Allocation-free.
  void series(double t, std::span<Taylor<3>> out) const;

private:
  std::vector<double> time_s_;
  Eigen::Array<double, 1, Eigen::Dynamic> knots_;
  Eigen::MatrixXd coefficients_;  //!< one row per B-spline, one column per reference column
  std::vector<double> offsets_;   //!< each column's middle value, which its coefficients leave out
  std::vector<ReferenceColumnFit> fits_;
};

}  // namespace fsmc
