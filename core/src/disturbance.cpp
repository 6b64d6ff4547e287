#include "fsmc/core/disturbance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <utility>

#include "fsmc/core/validation.hpp"
#include "fsmc/core/uniform_draws.hpp"

namespace fsmc {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr int max_random_components = 4096;


//! Lane count of sample_continuous (Disturbance::sample_lanes).
constexpr std::size_t lanes = 8;

//! Eight phasors of one term, for eight consecutive samples.
struct Phasors {
  std::array<double, lanes> re;
  std::array<double, lanes> im;
};

//! sample_continuous's inner loop, for one term over count (a multiple of 8) samples: adds the
//! phasors' imaginary parts to out and rotates each by (rc, rs), the stride of 8 samples. On
//! return `z` holds the phasors of the samples after the last. Compiled twice, for AVX2 and
//! for the baseline, and chosen when the program loads (2x on AVX2 machines); the two do the
//! same IEEE operations in the same order (no FMA: AVX2 alone does not enable it), so every
//! machine gets the same bits.
using Quad = double __attribute__((vector_size(4 * sizeof(double))));  // one AVX2 register, two SSE2

__attribute__((target_clones("avx2", "default"))) void rotate_and_add(double* out, std::size_t count, Phasors& z,
                                                                      double rc, double rs) {
  static_assert(lanes == 8);
  std::array<Quad, 2> re, im;
  std::memcpy(re.data(), z.re.data(), sizeof re);
  std::memcpy(im.data(), z.im.data(), sizeof im);
  for (std::size_t j = 0; j < count; j += lanes) {
    for (std::size_t q = 0; q < 2; ++q) {
      Quad o;
      std::memcpy(&o, out + j + 4 * q, sizeof o);
      o += im[q];
      std::memcpy(out + j + 4 * q, &o, sizeof o);
      const Quad next_re = re[q] * rc - im[q] * rs;
      im[q] = re[q] * rs + im[q] * rc;
      re[q] = next_re;
    }
  }
  std::memcpy(z.re.data(), re.data(), sizeof re);
  std::memcpy(z.im.data(), im.data(), sizeof im);
}

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

void validate(const DisturbanceComponent& component, const std::string& field) {
  std::visit(Overloaded{
                 [&](const ConstantDisturbance& c) { require_finite(c.value, field + ".value"); },
                 [&](const StepDisturbance& s) {
                   require_finite(s.amplitude, field + ".amplitude");
                   require_finite(s.time_s, field + ".time_s");
                 },
                 [&](const SinusoidDisturbance& s) {
                   require_non_negative(s.amplitude, field + ".amplitude");
                   require_non_negative(s.frequency_hz, field + ".frequency_hz");
                   require_finite(s.phase_rad, field + ".phase_rad");
                 },
                 [&](const BandLimitedRandomDisturbance& r) {
                   require_non_negative(r.amplitude, field + ".amplitude");
                   require_positive(r.max_frequency_hz, field + ".max_frequency_hz");
                   if (r.components < 1 || r.components > max_random_components)
                     reject(field + ".components", "an integer in [1, 4096]", r.components);
                 },
             },
             component);
}

double bound(const DisturbanceComponent& component) noexcept {
  return std::visit(Overloaded{
                        [](const ConstantDisturbance& c) { return std::abs(c.value); },
                        [](const StepDisturbance& s) { return std::abs(s.amplitude); },
                        [](const SinusoidDisturbance& s) { return s.amplitude; },
                        [](const BandLimitedRandomDisturbance& r) { return r.amplitude; },
                    },
                    component);
}

Disturbance::Disturbance(std::vector<DisturbanceComponent> components, const std::string& field)
    : components_(std::move(components)) {
  for (std::size_t k = 0; k < components_.size(); ++k)
    validate(components_[k], field + ".components[" + std::to_string(k) + "]");

  for (const DisturbanceComponent& component : components_) {
    bound_ += fsmc::bound(component);
    std::visit(Overloaded{
                   [&](const ConstantDisturbance& c) { offset_ += c.value; },
                   [&](const StepDisturbance& s) {
                     steps_.push_back({s.amplitude, s.time_s});
                   },
                   [&](const SinusoidDisturbance& s) {
                     sinusoids_.push_back({s.amplitude, two_pi * s.frequency_hz, s.phase_rad});
                   },
                   [&](const BandLimitedRandomDisturbance& r) {
                     // Draw every number of the component from its own generator, in a fixed order,
                     // so that the component's signal depends on its seed alone.
                     std::mt19937_64 generator(r.seed);
                     const auto n = static_cast<std::size_t>(r.components);
                     const std::size_t first = sinusoids_.size();
                     double weight_sum = 0.0;
                     for (std::size_t j = 0; j < n; ++j) {
                       // 1 - U is in (0, 1]: no zero frequency, so no term is a hidden offset.
                       const double frequency_hz = r.max_frequency_hz * (1.0 - uniform_01(generator));
                       const double phase = two_pi * uniform_01(generator);
                       // Weights in [0.5, 1.5): no term negligible, none dominant.
                       const double weight = 0.5 + uniform_01(generator);
                       weight_sum += weight;
                       sinusoids_.push_back({weight, two_pi * frequency_hz, phase});
                     }
                     for (std::size_t j = first; j < sinusoids_.size(); ++j)
                       sinusoids_[j].amplitude *= r.amplitude / weight_sum;
                   },
               },
               component);
  }
}

double Disturbance::operator()(double t) const noexcept {
  double d = continuous(t);
  for (const Step& s : steps_)
    if (t >= s.time_s) d += s.amplitude;
  return d;
}

double Disturbance::continuous(double t) const noexcept {
  double d = offset_;
  for (const Sinusoid& s : sinusoids_) d += s.amplitude * std::sin(s.angular_frequency * t + s.phase);
  return d;
}

// sample_continuous: for each term a sin(theta_j), theta_j = omega j h + phase, the phasor
// z_j = exp(i theta_j) is advanced by multiplication. Within a block of K samples starting at j0,
// lane l (0 <= l < L) starts at z_j0 exp(i omega l h) and steps by exp(i omega L h), so sample
// j = j0 + l + s L is reached after at most K / L complex multiplications, and the L lanes are
// independent chains the processor overlaps. z_j0 is cos and sin of fl(fl(omega fl(j0 h)) + phase),
// the very argument continuous() rounds, the amplitude multiplies them as it multiplies the sine
// in continuous(), and the terms are added in continuous()'s order, so an
// anchor's value is continuous()'s bit for bit. (So long as neither is contracted into an FMA:
// GCC contracts C++ by default where the target has FMA, which the x86-64 baseline and the AVX2
// clone below do not; a -march=native build may round the two differently at the anchors.)
// Drift bound (first order in u = 2^-53, |complex product error| <= sqrt(5) u |z||w| without FMA,
// sin and cos within u of the true value): continuous()'s argument is within
// A_j = u (3.01 omega |t_j| + |phase|) of theta_j; the phasor after m <= K / L products is within
// u (3.66 (m + 1) + 2.01 omega |t_j - t_j0|) + A_j0 of exp(i theta_j), the factors' angles being
// rounded to 2.01 u omega L h and their moduli to sqrt(2) u. So each term differs from
// continuous()'s by a (A_j0 + A_j + u (3.66 (K/L + 1) + 2.01 omega K h + 3.02)), and the two
// same-order sums of n terms add 2.01 n u (|offset| + sum a) at most; with sum a <= D,
// A_j0 <= A_j, this is the bound stated in the header, rounded up.
void Disturbance::sample_continuous(double step_s, std::span<double> values) const {
  // Tested before any field name is built: the std::string would be the call's one allocation.
  if (!std::isfinite(step_s)) reject("sample_continuous.step_s", "a finite number", step_s);
  constexpr std::size_t K = sample_anchor_period;
  constexpr std::size_t L = sample_lanes;
  static_assert(K % L == 0 && L == lanes);
  // Terms outer, so that every value sums them in continuous()'s order: the offset, then each term.
  std::fill(values.begin(), values.end(), offset_);
  double* const out = values.data();
  const std::size_t n = values.size();
  for (const Sinusoid& term : sinusoids_) {
    const double w = term.angular_frequency;
    const double a = term.amplitude;
    // exp(i w l h) for the lanes' offsets and exp(i w L h) for their stride, once per term.
    Phasors lane;
    for (std::size_t l = 0; l < L; ++l) {
      const double angle = w * (static_cast<double>(l) * step_s);
      lane.re[l] = std::cos(angle);
      lane.im[l] = std::sin(angle);
    }
    const double stride = w * (static_cast<double>(L) * step_s);
    const double rc = std::cos(stride), rs = std::sin(stride);
    for (std::size_t j0 = 0; j0 < n; j0 += K) {
      // The phasors carry the amplitude: lane 0's a sin is continuous()'s product, to the bit.
      const double anchor = w * (static_cast<double>(j0) * step_s) + term.phase;
      const double c = a * std::cos(anchor), s = a * std::sin(anchor);
      Phasors z;
      z.re[0] = c;
      z.im[0] = s;
      for (std::size_t l = 1; l < L; ++l) {
        z.re[l] = c * lane.re[l] - s * lane.im[l];
        z.im[l] = c * lane.im[l] + s * lane.re[l];
      }
      const std::size_t count = std::min(K, n - j0);
      const std::size_t whole = count - count % L;
      rotate_and_add(out + j0, whole, z, rc, rs);
      for (std::size_t l = 0; l < count - whole; ++l) out[j0 + whole + l] += z.im[l];
    }
  }
}

Disturbance Disturbance::paper_default() {
  // The paper says only that "some" disturbance acts on every leg. What makes one a real test:
  // d enters beside b0 u (eq. 2), so d / b0 is its size in volts of command; the paper's servo has
  // b0 ~ 3007 rad/s^3 per V. D = 2000 rad/s^3 is then ~0.67 V, comparable to the command that moves
  // a leg (a1 y' / b0 ~ 40 V per rad/s of joint speed), and it is what the classic law must pay as
  // D / b0 in its switching term.
  // - A 1 Hz sinusoid of 1000 rad/s^3: a periodic load (the other legs' coupling as the platform
  //   moves), slow enough to be inside the loop's bandwidth, so it tests rejection, not filtering.
  // - A step of 600 rad/s^3 at t = 1 s: a load picked up mid-motion; unrejected it would leave a
  //   speed error of d / a1 ~ 5e-3 rad/s on the shaft.
  // - A band-limited random part of 400 rad/s^3 up to 10 Hz: unmodelled friction and ripple,
  //   reproducible through its seed.
  return Disturbance({
      SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0, .phase_rad = 0.0},
      StepDisturbance{.amplitude = 600.0, .time_s = 1.0},
      BandLimitedRandomDisturbance{
          .amplitude = 400.0, .max_frequency_hz = 10.0, .seed = 2024, .components = 32},
  });
}

}  // namespace fsmc
