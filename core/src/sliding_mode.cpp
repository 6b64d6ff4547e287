#include "fsmc/core/sliding_mode.hpp"

#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

ClassicSmc::ClassicSmc(ThirdOrderPlant model, ClassicSmcGains gains) : model_(model), gains_(gains) {
  validate(model_, "model");
  validate(gains_);
}

std::unique_ptr<Controller> ClassicSmc::clone() const { return std::make_unique<ClassicSmc>(*this); }

BoundaryLayerSmc::BoundaryLayerSmc(ThirdOrderPlant model, BoundaryLayerSmcGains gains)
    : model_(model), gains_(gains) {
  validate(model_, "model");
  validate(gains_);
}

std::unique_ptr<Controller> BoundaryLayerSmc::clone() const {
  return std::make_unique<BoundaryLayerSmc>(*this);
}

FuzzySmc::FuzzySmc(ThirdOrderPlant model, FuzzySmcGains gains)
    : model_(model), gains_(gains), flc_(gains.spread_alpha) {
  validate(model_, "model");
  validate(gains_);
}

std::unique_ptr<Controller> FuzzySmc::clone() const { return std::make_unique<FuzzySmc>(*this); }

}  // namespace fsmc
