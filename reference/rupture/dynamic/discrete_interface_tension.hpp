#pragma once
// The surface tension that the dynamic bridge solver's discretization gives a planar interface
// aligned with its grid lines: the minimum of the discrete Cahn-Hilliard free energy
//   E = lambda sum_i h [(phi_i^2 - 1)^2 / (4 eps^2) + ((phi_(i+1) - phi_i) / h)^2 / 2],
// lambda = 3 eps / (2 sqrt 2) (sigma = 1 in the continuum), over the profiles of a fixed liquid
// volume, whose first variation is the solver's chemical potential lambda ((phi^3 - phi) / eps^2 -
// lap_h phi). With only a few cells across the interface, this minimum depends on where the
// interface sits between two cell centres (a lattice, or Peierls-Nabarro, potential). A curved
// interface's Laplace pressure is dE / dV, so the energy's slope in that position adds to the
// pressure a term that grows with radius / h (scene dyn-interface-pinning).

namespace wp::rupture::dynamic {

struct DiscreteInterfaceTension {
  double sigma = 0.0;  // the discrete energy per unit area / sigma (1 for a resolved interface)
  double slope = 0.0;  // d sigma / d offset (per cell)
};

// cahn = eps / h in [0.5, 4]; offset = the interface's position past a cell centre, in cells (any
// real number; the result has period 1 and is even in it); window = the half-width / eps of the
// cells that relax, [4, 50], beyond which phi is held at the tanh tail. The window matters: at a
// fixed volume the bulk takes up part of the interface's move, and it can only where the mobility
// reaches (the solver's degenerate weight freezes the bulk); at eps = h the slope moves by some 6 %
// from a window of 12 eps to one of 20. Throws core::ParameterError for an argument out of range and
// core::SolverError if the constrained Newton iteration does not converge.
DiscreteInterfaceTension discrete_interface_tension(double cahn, double offset, double window = 12.0);

// Half the range of sigma over the offset (the lattice potential's amplitude), relative to its
// mean, sampled at `samples` offsets in [0, 1/2] (>= 2).
struct LatticePotential {
  double mean = 0.0, half_amplitude = 0.0;
};
LatticePotential lattice_potential(double cahn, int samples = 9);

}  // namespace wp::rupture::dynamic
