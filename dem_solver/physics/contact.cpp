#include "dem_solver/physics/contact.hpp"

#include <algorithm>
#include <cmath>

namespace dfb::dem {

double hertz_elastic_energy(const ContactLaw& law, double r_eff, double overlap) {
  return 0.4 * law.kappa(r_eff) * overlap * overlap * std::sqrt(overlap);
}

}  // namespace dfb::dem
