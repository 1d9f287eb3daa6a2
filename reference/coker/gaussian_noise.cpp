#include "coker/gaussian_noise.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace wp::coker {

double GaussianNoise::uniform_open() { return static_cast<double>((rng_() >> 11) + 1) * 0x1.0p-53; }

double GaussianNoise::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform_open()));  // Box-Muller
  const double phi = 2.0 * core::pi * uniform_open();
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

}  // namespace wp::coker
