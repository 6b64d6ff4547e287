// Internal to fsmc::identification: what the resolution of a record's clock does to a fit. An
// event-driven log (a row each time an encoder count changes) stamps each event with a clock
// of finite resolution: at the next tick, the last one, or the nearest. The stamps then lag (or
// lead) the events by up to one tick, half a tick on average for the first two: a delay that
// the record cannot tell from the coefficients (it trades against a2 / a1), and that the
// standard errors, which describe the noise, do not cover.
#pragma once

#include <span>
#include <string>

#include "fit_engine.hpp"
#include "fsmc/identification/identify.hpp"

namespace fsmc::identification::detail {

//! The clock's tick: the largest power of ten from 1 s down to 1 ns of which every time is a
//! whole multiple, when it is finer than the mean step; 0 when there is none (or the times are
//! regular, whose stamps are the sampler's, not an event's).
[[nodiscard]] double timestamp_tick_s(std::span<const double> t, double mean_step_s);

//! For a record whose stamps have a tick (and no delay was given or estimated): how half a tick
//! of lag moves each estimated coefficient, by refitting at the fit's delay plus half a tick from
//! `fit` (one solve), in words, when any coefficient moves by more than one of its standard
//! errors; empty otherwise.
[[nodiscard]] std::string timestamp_lag_warning(const SampledRecord& data, const IdentificationResult& result,
                                                Fitter& fitter, const Fit& fit);

}  // namespace fsmc::identification::detail
