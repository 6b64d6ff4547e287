// Truncated Taylor arithmetic: a value and its first N derivatives carried through a computation
// exactly (up to rounding), with no finite differences.
//
// Taylor<N> stores c[0..N], the coefficients of f(t0 + tau) = sum_k c_k tau^k, so that
// f^(k)(t0) = k! c_k. Start from `variable(t0)` (c = {t0, 1, 0, ...}) and every operation returns
// the series of the result truncated at order N. The non-linear functions use the classic
// recurrences of automatic differentiation (Griewank & Walther, "Evaluating Derivatives", ch. 13):
// each solves the linear ODE the function satisfies (e.g. s' = a'/(2 s) for s = sqrt(a)) order by
// order, O(N^2) operations and no allocation. Units are those of the quantity being expanded.
//
// Domain: like their double counterparts, but derivatives blow up where the function is not
// smooth: sqrt needs a0 > 0, acos |a0| < 1, atan2 (y0, x0) != (0, 0), division b0 != 0. There the
// result contains inf or NaN; callers that can meet such points check them first (kinematics does).
//
// Inside namespace fsmc, call std::sqrt etc. for doubles: these overloads hide the global ones
// from unqualified lookup.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "fsmc/core/errors.hpp"

namespace fsmc {

//! Truncated Taylor series of order N: f(t0 + tau) = sum_{k=0}^{N} c_k tau^k.
template <int N>
struct Taylor {
  static_assert(N >= 0, "Taylor order must be non-negative");
  static constexpr int order = N;

  std::array<double, N + 1> c{};

  //! The constant v: c = {v, 0, ..., 0}.
  [[nodiscard]] static constexpr Taylor constant(double v) {
    Taylor r;
    r.c[0] = v;
    return r;
  }
  //! The independent variable at t0: c = {t0, 1, 0, ..., 0}.
  [[nodiscard]] static constexpr Taylor variable(double t0) {
    Taylor r;
    r.c[0] = t0;
    if constexpr (N >= 1) r.c[1] = 1.0;
    return r;
  }

  //! f(t0) = c_0.
  [[nodiscard]] constexpr double value() const { return c[0]; }
  //! f^(k)(t0) = k! c_k, for 0 <= k <= N.
  [[nodiscard]] constexpr double derivative(int k) const {
    if (k < 0 || k > N) {
      throw InputError("Taylor::derivative: k = " + std::to_string(k) + " is outside 0.." +
                       std::to_string(N));
    }
    double factorial = 1.0;
    for (int j = 2; j <= k; ++j) factorial *= j;
    return factorial * c[static_cast<std::size_t>(k)];
  }

  constexpr Taylor& operator+=(const Taylor& b) {
    for (std::size_t k = 0; k <= N; ++k) c[k] += b.c[k];
    return *this;
  }
  constexpr Taylor& operator-=(const Taylor& b) {
    for (std::size_t k = 0; k <= N; ++k) c[k] -= b.c[k];
    return *this;
  }
  constexpr Taylor& operator+=(double b) {
    c[0] += b;
    return *this;
  }
  constexpr Taylor& operator-=(double b) {
    c[0] -= b;
    return *this;
  }
  constexpr Taylor& operator*=(double b) {
    for (double& ck : c) ck *= b;
    return *this;
  }
  constexpr Taylor& operator/=(double b) {
    for (double& ck : c) ck /= b;
    return *this;
  }
};

// ---- linear operations --------------------------------------------------------------------------

template <int N>
[[nodiscard]] constexpr Taylor<N> operator-(Taylor<N> a) {
  for (double& ck : a.c) ck = -ck;
  return a;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator+(Taylor<N> a, const Taylor<N>& b) {
  return a += b;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator-(Taylor<N> a, const Taylor<N>& b) {
  return a -= b;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator+(Taylor<N> a, double b) {
  return a += b;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator+(double a, Taylor<N> b) {
  return b += a;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator-(Taylor<N> a, double b) {
  return a -= b;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator-(double a, const Taylor<N>& b) {
  return -b + a;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator*(Taylor<N> a, double b) {
  return a *= b;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator*(double a, Taylor<N> b) {
  return b *= a;
}
template <int N>
[[nodiscard]] constexpr Taylor<N> operator/(Taylor<N> a, double b) {
  return a /= b;
}

// ---- products and quotients ---------------------------------------------------------------------

//! Cauchy product: (ab)_k = sum_{j=0}^{k} a_j b_{k-j}.
template <int N>
[[nodiscard]] constexpr Taylor<N> operator*(const Taylor<N>& a, const Taylor<N>& b) {
  Taylor<N> r;
  for (int k = 0; k <= N; ++k) {
    double sum = 0.0;
    for (int j = 0; j <= k; ++j) sum += a.c[j] * b.c[k - j];
    r.c[k] = sum;
  }
  return r;
}

//! q = a/b from q b = a: q_k = (a_k - sum_{j=1}^{k} b_j q_{k-j}) / b_0.
template <int N>
[[nodiscard]] constexpr Taylor<N> operator/(const Taylor<N>& a, const Taylor<N>& b) {
  Taylor<N> q;
  for (int k = 0; k <= N; ++k) {
    double sum = a.c[k];
    for (int j = 1; j <= k; ++j) sum -= b.c[j] * q.c[k - j];
    q.c[k] = sum / b.c[0];
  }
  return q;
}

//! a/b for a double numerator.
template <int N>
[[nodiscard]] constexpr Taylor<N> operator/(double a, const Taylor<N>& b) {
  return Taylor<N>::constant(a) / b;
}

// ---- elementary functions -----------------------------------------------------------------------

//! s = sqrt(a) from s^2 = a: s_k = (a_k - sum_{j=1}^{k-1} s_j s_{k-j}) / (2 s_0).
template <int N>
[[nodiscard]] Taylor<N> sqrt(const Taylor<N>& a) {
  Taylor<N> s;
  s.c[0] = std::sqrt(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    double sum = a.c[k];
    for (int j = 1; j < k; ++j) sum -= s.c[j] * s.c[k - j];
    s.c[k] = sum / (2.0 * s.c[0]);
  }
  return s;
}

//! (sin a, cos a) together, from s' = a' c and c' = -a' s:
//! k s_k = sum_{j=1}^{k} j a_j c_{k-j},  k c_k = -sum_{j=1}^{k} j a_j s_{k-j}.
template <int N>
[[nodiscard]] std::pair<Taylor<N>, Taylor<N>> sin_cos(const Taylor<N>& a) {
  Taylor<N> s;
  Taylor<N> co;
  s.c[0] = std::sin(a.c[0]);
  co.c[0] = std::cos(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    double sum_s = 0.0;
    double sum_c = 0.0;
    for (int j = 1; j <= k; ++j) {
      sum_s += j * a.c[j] * co.c[k - j];
      sum_c -= j * a.c[j] * s.c[k - j];
    }
    s.c[k] = sum_s / k;
    co.c[k] = sum_c / k;
  }
  return {s, co};
}

//! sin a (computed with cos a, which its recurrence needs).
template <int N>
[[nodiscard]] Taylor<N> sin(const Taylor<N>& a) {
  return sin_cos(a).first;
}
//! cos a (computed with sin a, which its recurrence needs).
template <int N>
[[nodiscard]] Taylor<N> cos(const Taylor<N>& a) {
  return sin_cos(a).second;
}

//! theta = atan2(y, x), value in (-pi, pi] as std::atan2, from r theta' = x y' - y x' with
//! r = x^2 + y^2: k r_0 theta_k = (x y' - y x')_{k-1} - sum_{j=1}^{k-1} (k-j) r_j theta_{k-j}.
template <int N>
[[nodiscard]] Taylor<N> atan2(const Taylor<N>& y, const Taylor<N>& x) {
  const Taylor<N> r = x * x + y * y;
  Taylor<N> theta;
  theta.c[0] = std::atan2(y.c[0], x.c[0]);
  for (int k = 1; k <= N; ++k) {
    // Coefficient k-1 of x y' - y x', where (y')_m = (m+1) y_{m+1}.
    double sum = 0.0;
    for (int j = 0; j < k; ++j) sum += (k - j) * (x.c[j] * y.c[k - j] - y.c[j] * x.c[k - j]);
    for (int j = 1; j < k; ++j) sum -= (k - j) * r.c[j] * theta.c[k - j];
    theta.c[k] = sum / (k * r.c[0]);
  }
  return theta;
}

//! theta = acos(a), from sqrt(1 - a^2) theta' = -a' with w = sqrt(1 - a^2):
//! k w_0 theta_k = -k a_k - sum_{j=1}^{k-1} (k-j) w_j theta_{k-j}.
template <int N>
[[nodiscard]] Taylor<N> acos(const Taylor<N>& a) {
  const Taylor<N> w = sqrt(1.0 - a * a);
  Taylor<N> theta;
  theta.c[0] = std::acos(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    double sum = -k * a.c[k];
    for (int j = 1; j < k; ++j) sum -= (k - j) * w.c[j] * theta.c[k - j];
    theta.c[k] = sum / (k * w.c[0]);
  }
  return theta;
}

}  // namespace fsmc
