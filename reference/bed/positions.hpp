#pragma once
// Initial particle centres on an offset lattice, the construction of data/settle/settle-lattice-2400.csv
// (24 x 100 centres 6 mm apart from (6 mm, 6 mm), x jittered uniformly by +-0.9 mm), generalised to
// other sizes for the N-scaling runs (wider beds at the same density). Deterministic for a seed.
#include <cstdint>
#include <vector>

namespace wp::bed {

struct Lattice {
  int columns = 24, rows = 100;
  double spacing = 6e-3;  // m
  double origin = 6e-3;   // m, first centre at (origin, origin)
  double jitter = 0.9e-3; // m, x offset uniform in [-jitter, jitter]
  std::uint64_t seed = 1;
  bool hexagonal = false;  // rows spacing sqrt(3)/2 apart, every odd row shifted by spacing/2 (close packing)
};

struct Positions {
  std::vector<double> x, y;  // m, row by row from the bottom
};

// Throws core::ParameterError on non-positive counts or spacing, or jitter outside [0, spacing/2).
Positions lattice_positions(const Lattice& l);

}  // namespace wp::bed
