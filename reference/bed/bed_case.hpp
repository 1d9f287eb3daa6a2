#pragma once
// The Chapter 5 case (Tables 5-2..5-4 on the MFIX-DEM tutorial bed, data/mfix-fluid-bed-2d.md)
// as one set of named inputs, and its translation into the DEM, gas and run settings.
#include <cstdint>
#include <optional>
#include <string>

#include "bed/bed_run.hpp"
#include "bed/coatings.hpp"
#include "bed/dem.hpp"
#include "bed/gas.hpp"
#include "bed/positions.hpp"

namespace wp::bed {

struct BedInputs {
  std::string coating = "C3";          // Table 5-3 case, used unless film is set
  std::optional<double> film;          // coating thickness h, m (overrides coating)
  double viscosity = 0.0;              // coating viscosity, Pa s (Table 5-4: 0..0.1)
  double jet_velocity = 42.0;          // m/s (42 / 46.2 / 50.4 = superficial 2.8 / 3.08 / 3.36)
  double time = 20.0;                  // s (Table 5-2)
  double average_from = 5.0;           // s (5.2.4)
  bool dry = false;                    // dry particles: r 2 mm, rho 2700, e = restitution, no film
  double restitution = 0.95;           // dry particle-particle e (Table 5-4; the MFIX tutorial: 0.9)
  bool uniform_inlet = false;          // gas enters through the whole bottom at jet_velocity
  std::uint64_t seed = 0;              // 0: MFIX's positions; else the jittered lattice of that seed
};

namespace thesis {
BedInputs table_5_2();      // C3, inviscid, 42 m/s, 20 s, averages over 5..20 s
BedInputs mfix_tutorial();  // the dry MFIX tutorial: e = 0.9
}  // namespace thesis

struct BedCase {
  DemParams dem;
  Particles particles;
  GasParams gas;
  RunParams run;
};

// The wet (or dry) particles placed at the given centres, the contact law with the wet
// restitution, the gas with the jet, the run length. Throws core::ParameterError on a bad input
// (unknown coating, negative viscosity, average_from outside [0, time), ...).
BedCase make_bed_case(const BedInputs& in, const Positions& start);

// The start positions of seed != 0: the 24 x 100 jittered lattice of positions.hpp.
Positions seeded_positions(std::uint64_t seed);

}  // namespace wp::bed
