#pragma once
// Parameter checks that throw std::invalid_argument naming the parameter, its value and the
// allowed range, so a driver can forward the message to the user unchanged.

#include <string>

namespace dfb::lbm {

// Throws unless lo <= value <= hi (and value is finite).
void require_in_range(const std::string& name, double value, double lo, double hi);
// Throws unless value > lo (and finite).
void require_above(const std::string& name, double value, double lo);

}  // namespace dfb::lbm
