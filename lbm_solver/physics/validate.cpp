#include "lbm_solver/physics/validate.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dfb::lbm {

void require_in_range(const std::string& name, double value, double lo, double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  std::ostringstream os;
  os << "parameter '" << name << "' = " << value << " is outside the allowed range [" << lo << ", "
     << hi << "]";
  throw std::invalid_argument(os.str());
}

void require_above(const std::string& name, double value, double lo) {
  if (std::isfinite(value) && value > lo) return;
  std::ostringstream os;
  os << "parameter '" << name << "' = " << value << " must be finite and greater than " << lo;
  throw std::invalid_argument(os.str());
}

}  // namespace dfb::lbm
