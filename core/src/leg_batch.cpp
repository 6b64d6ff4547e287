// simulate_legs_metrics: legs that share nothing but their length and their law's class, run
// interleaved in batches of up to four, each leg exactly as simulate_leg_metrics runs it alone.
//
// A batch's width is a template argument, so that the loop over its legs unrolls and the
// processor sees up to four independent law -> command -> plant chains in one iteration. A leg
// that throws (it diverged) is recorded and stops; the others go on from the same sample, so that
// one leg's failure cannot change another's outcome. The exception is caught outside the sample
// loop, which keeps the loop itself free of handlers.
#include <algorithm>
#include <array>
#include <cstddef>
#include <exception>
#include <stdexcept>
#include <typeinfo>
#include <utility>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/leg_metrics_run.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "leg_loop.hpp"

namespace fsmc {

namespace {

constexpr std::size_t widest_batch = 4;

void record_failure(const std::exception& error, LegRunOutcome& out) {
  out.failed = true;
  out.message = error.what();
  if (const auto* diverged = dynamic_cast<const SimulationDiverged*>(&error)) {
    out.diverged = true;
    out.failed_at_s = diverged->time_s();
  }
}

//! The `width` legs of a batch, their inputs already checked and their laws all `Law`s.
template <class Law, std::size_t width>
void run_batch(std::span<const LegRun> legs, std::span<LegRunOutcome> outcomes) {
  using Loop = detail::LegLoop<Law, detail::MetricsRecord>;
  std::vector<Loop> loop;  // LegLoop has no default state; one allocation per batch, none per sample
  loop.reserve(width);
  std::array<Eigen::Vector3d, width> x;
  for (std::size_t i = 0; i < width; ++i) {
    const LegRun& leg = legs[i];
    const double h = leg.plant->sample_time_s;
    loop.emplace_back(static_cast<Law&>(*leg.controller), *leg.options, leg.plant->continuous, h, leg.leg_number,
                      detail::MetricsRecord(leg.reference.size(), h, leg.options->u_max_v), leg.noise);
    const JointReference& r = leg.reference[0];
    const Eigen::Vector3d start(r.position, r.velocity, r.acceleration);
    loop[i].start(start);
    x[i] = start + leg.options->initial_error;
  }
  const std::size_t n = legs[0].reference.size();
  std::array<bool, width> active;  // which legs are still running
  active.fill(true);
  std::size_t k = 0, i = 0;
  for (;;) {
    try {
      for (; k < n; ++k, i = 0) {
        for (; i < width; ++i) {
          if (!active[i]) continue;
          const LegRun& leg = legs[i];
          const double u = loop[i].sample(k, static_cast<double>(k) * leg.plant->sample_time_s, x[i], leg.reference[k]);
          if (k + 1 < n) x[i] = reduced_step(*leg.plant, x[i], leg.disturbance->input(k, u));
        }
      }
      break;
    } catch (const std::exception& error) {
      // Leg i failed at sample k: it stops there, the legs after it go on from the same sample.
      record_failure(error, outcomes[i]);
      active[i] = false;
      ++i;
    }
  }
  for (std::size_t j = 0; j < width; ++j)
    if (active[j]) outcomes[j].metrics = loop[j].record().finish();
}

//! run_batch for the width the batch has, at compile time.
template <class Law>
void run_batch_of(std::span<const LegRun> legs, std::span<LegRunOutcome> outcomes) {
  auto go = [&]<std::size_t width>() { run_batch<Law, width>(legs, outcomes); };
  switch (legs.size()) {
    case 1: go.template operator()<1>(); break;
    case 2: go.template operator()<2>(); break;
    case 3: go.template operator()<3>(); break;
    default: go.template operator()<widest_batch>(); break;
  }
}

//! How many legs from `first` on can run as one batch: accepted, of one length, laws of one class.
std::size_t batch_size(std::span<const LegRun> legs, std::span<const LegRunOutcome> outcomes, std::size_t first) {
  const Controller& law = *legs[first].controller;
  std::size_t size = 1;
  for (; size < widest_batch && first + size < legs.size(); ++size) {
    const LegRun& next = legs[first + size];
    if (outcomes[first + size].failed || next.reference.size() != legs[first].reference.size()) break;
    const Controller& next_law = *next.controller;
    if (typeid(next_law) != typeid(law)) break;
  }
  return size;
}

}  // namespace

void simulate_legs_metrics(std::span<const LegRun> legs, std::span<LegRunOutcome> outcomes) {
  if (outcomes.size() != legs.size()) throw std::logic_error("simulate_legs_metrics: one outcome per leg is needed");  // the caller's mistake
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegRun& leg = legs[i];
    LegRunOutcome& out = outcomes[i];
    out = {};
    try {
      if (!leg.plant || !leg.disturbance || !leg.options || !leg.controller)
        throw std::logic_error("simulation: a leg of the batch lacks its plant, disturbance, options or controller");
      detail::check_leg_inputs(*leg.plant, *leg.disturbance, leg.reference, *leg.options);
    } catch (const std::exception& error) {
      record_failure(error, out);
    }
  }
  for (std::size_t first = 0; first < legs.size();) {
    if (outcomes[first].failed) {  // refused above: it does not run
      ++first;
      continue;
    }
    const std::size_t size = batch_size(legs, outcomes, first);
    const auto batch = legs.subspan(first, size);
    const auto batch_outcomes = outcomes.subspan(first, size);
    first += size;
    detail::with_law(*batch[0].controller, [&]<class Law>(Law&) { run_batch_of<Law>(batch, batch_outcomes); });
  }
}

}  // namespace fsmc
