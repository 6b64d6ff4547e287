// Internal: the output-error residuals of a record as one Ceres residual block with its exact
// Jacobian (record_simulator.hpp through the ParameterMap's chain rule).
//
// A robust loss is applied here, sample by sample, rather than by Ceres: Ceres applies a loss to
// the squared norm of a whole block, and splitting the record into n blocks would simulate it n
// times. Each residual is replaced by r~ = sign(r) sqrt(rho(r^2)), so that sum r~^2 = sum rho(r^2)
// is exactly the robust cost, with dr~/dr = rho'(r^2) r / r~ (-> sqrt(rho'(0)) at r = 0).
#pragma once

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>

#include <memory>
#include <vector>

#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/model_structure.hpp"
#include "fsmc/identification/record_simulator.hpp"

namespace fsmc::identification::detail {

class OutputErrorCost final : public ceres::CostFunction {
public:
  //! `data` and `simulator` (built for the record's times and the fit's delay) must outlive the
  //! cost. Residuals are (y_sim - y) / output_scale; `loss` may be null.
 OutputErrorCost(const SampledRecord& data, const ParameterMap& map, RecordSimulator& simulator, double output_scale,
                 std::shared_ptr<const ceres::LossFunction> loss);

 bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 //! The simulated output (rad) of the last Evaluate.
 [[nodiscard]] const std::vector<double>& simulated() const noexcept { return y_; }

private:
 const SampledRecord& data_;
 ParameterMap map_;
 RecordSimulator* simulator_;
 double scale_;
 std::shared_ptr<const ceres::LossFunction> loss_;
 // Work space of Evaluate, sized once: the hot loop allocates nothing.
 mutable std::vector<double> y_;
 mutable std::vector<double> factors_;
};

}  // namespace fsmc::identification::detail
