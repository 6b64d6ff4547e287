// What IdentificationResult derives from the model it holds, so that each fact is stored once.
#include <cmath>

#include "fsmc/identification/identify.hpp"

namespace fsmc::identification {

std::size_t IdentificationResult::delay_samples() const {
  if (!(sample_time_s > 0.0)) return 0;  // no record: lround(nan) has no value
  return static_cast<std::size_t>(std::lround(model.delay_s / sample_time_s));
}

double IdentificationResult::lift_pole_rad_s() const {
  return model.order == ModelOrder::third ? 0.0 : default_lift_pole_rad_s(model);
}

ThirdOrderPlant IdentificationResult::plant() const { return model.third_order_plant(lift_pole_rad_s()); }

}  // namespace fsmc::identification
