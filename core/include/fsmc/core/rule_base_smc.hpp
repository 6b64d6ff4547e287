// The fuzzy sliding-mode law with a rule base given from outside (`--flc FILE`, a user's FLL or
// FIS file) in place of the paper's diagonal one:
//   u = u_eq - K S + flc(S)
// where flc is any one-input Mamdani rule base (min implication, max aggregation, exact
// centroid: fuzzy_rule_base.hpp) whose input is S itself, in rad/s^2, and whose output is in V.
// The scalings input_scale and output_scale of FuzzySmc have no place here: a file states its
// universes in the units it means, which is also how `fuzzysmc export --format fll|fis` writes
// the diagonal controller (scaled_diagonal_rule_base below), so that exporting and importing
// gives back the same law.
#pragma once

#include <memory>

#include "fsmc/core/controller.hpp"
#include "fsmc/core/fuzzy_rule_base.hpp"
#include "fsmc/core/sliding_mode.hpp"

namespace fsmc {

//! FuzzySmc's switching term output_scale * DiagonalMap(input_scale * S) as a rule base on S
//! (rad/s^2) and u (V): the diagonal terms with the input vertices and universe divided by
//! input_scale and the output ones multiplied by output_scale (the centroid commutes with a
//! scaling of the output axis). Variables "S" and "U", terms as diagonal_rule_base(). Throws
//! InputError naming `field` unless the gains are valid and output_scale > 0 (a zero output
//! scale collapses the output universe to a point, which no FIS or FLL file can hold).
[[nodiscard]] fuzzy::MamdaniRuleBase scaled_diagonal_rule_base(const FuzzySmcGains& gains,
                                                              const std::string& field = "fuzzy");

class RuleBaseSmc final : public Controller {
public:
  //! Uses gains.surface and gains.k; the scalings and the spread belong to the diagonal rule base
  //! and are not used. Validates the model and the gains.
  RuleBaseSmc(ThirdOrderPlant model, FuzzySmcGains gains, std::shared_ptr<const fuzzy::MamdaniRuleBase> flc);
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override;
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "fuzzy"; }
  [[nodiscard]] const fuzzy::MamdaniRuleBase& rule_base() const noexcept { return *flc_; }

private:
  ThirdOrderPlant model_;
  FuzzySmcGains gains_;
  std::shared_ptr<const fuzzy::MamdaniRuleBase> flc_;  // immutable, so clones share it
};

}  // namespace fsmc
