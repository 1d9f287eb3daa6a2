#pragma once
// Deterministic standard normal numbers for synthetic fit data: std::mt19937_64 (its output is
// fixed by the standard) and our own Box-Muller (std::normal_distribution is implementation-defined).
#include <cstdint>
#include <random>

namespace wp::coker {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : rng_(seed) {}
  double next();  // N(0, 1)

 private:
  double uniform_open();  // in (0, 1], 53 random bits
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace wp::coker
