// Internal to fsmc::identification: order statistics of residuals and records.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace fsmc::identification::detail {

//! The upper median (the middle element; of an even count, the higher of the two); NaN when empty.
inline double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace fsmc::identification::detail
