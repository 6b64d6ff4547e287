#include "fsmc/core/rule_base_smc.hpp"

#include <utility>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

namespace {

// Every vertex and the universe mapped by `f` (increasing, so the order is kept); infinite
// shoulder ends stay infinite.
template <typename F>
fuzzy::LinguisticVariable scaled(fuzzy::LinguisticVariable v, F f) {
  v.universe = {.min = f(v.universe.min), .max = f(v.universe.max)};
  for (fuzzy::Trapezoid& t : v.terms) t = {f(t.a), f(t.b), f(t.c), f(t.d)};
  return v;
}

}  // namespace

fuzzy::MamdaniRuleBase scaled_diagonal_rule_base(const FuzzySmcGains& gains, const std::string& field) {
  validate(gains, field);
  require_positive(gains.output_scale, field + ".output_scale");
  const fuzzy::MamdaniRuleBase unit = fuzzy::diagonal_rule_base(gains.spread_alpha);
  // mu(input_scale S) on the unit universe is mu'(S) with every vertex divided by input_scale
  // (divided, not multiplied by 1 / input_scale: one rounding, not two).
  const double in = gains.input_scale;
  const double out = gains.output_scale;
  return fuzzy::MamdaniRuleBase(scaled(unit.input(), [in](double x) { return x / in; }),
                                scaled(unit.output(), [out](double x) { return x * out; }), unit.rules());
}

RuleBaseSmc::RuleBaseSmc(ThirdOrderPlant model, FuzzySmcGains gains, std::shared_ptr<const fuzzy::MamdaniRuleBase> flc)
    : model_(model), gains_(gains), flc_(std::move(flc)) {
  validate(model_, "model");
  validate(gains_.surface, "fuzzy.surface");
  require_non_negative(gains_.k, "fuzzy.k");
  if (!flc_) throw InputError("RuleBaseSmc: no rule base given");
}

ControlOutput RuleBaseSmc::compute(const ControlInput& input) noexcept {
  const double s = gains_.surface(tracking_error(input));
  return {.u = equivalent_control(model_, gains_.surface, input) - gains_.k * s + flc_->evaluate(s), .surface = s};
}

std::unique_ptr<Controller> RuleBaseSmc::clone() const { return std::make_unique<RuleBaseSmc>(*this); }

}  // namespace fsmc
