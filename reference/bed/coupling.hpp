#pragma once
// Gas-particle coupling of the Chapter 5 bed as MFIX-DEM does it (data/mfix-fluid-bed-2d.md):
// voidage per fluid cell from the particles whose centre lies in it, Gidaspow drag with the hard
// switch at eps_g = 0.8, and on each particle the force (beta V_p / eps_s)(u_g - v_p) - V_p grad P
// with u_g and grad P at the centre of its cell (no interpolation); the gas gets the reaction.
#include <vector>

#include "bed/gas.hpp"
#include "bed/particles.hpp"

namespace wp::bed {

// Gidaspow's inter-phase momentum coefficient divided by the solids fraction, beta / eps_s
// (kg m^-3 s^-1), at gas voidage eps_g, slip speed |u_g - v_p| (m/s), particle diameter d (m):
//   eps_g <= 0.8: 150 eps_s mu / (eps_g d^2) + 1.75 rho |u| / d                  (Ergun)
//   eps_g >  0.8: 0.75 C_d eps_g rho |u| eps_g^-2.65 / d,                          (Wen & Yu)
//   C_d = 24/Re (1 + 0.15 Re^0.687) (Re <= 1000) else 0.44, Re = eps_g rho d |u| / mu.
// At Re -> 0 the Wen-Yu branch tends to 18 mu eps_g^-2.65 / d^2 (Stokes); slip = 0 is allowed.
double gidaspow_beta_over_eps_s(double eps_g, double slip, double d, double rho_g, double mu_g);

class Coupling {
public:
  // For particles of the given radii on the gas grid (validated there).
  Coupling(const GasParams& gas, const std::vector<double>& radius);

  // Bin each particle to the cell holding its centre (clamped into the grid) and form
  // eps_g = 1 - sum(4/3 pi r^3) / (dx dy dz) per cell. core::SolverError if a cell is overfull
  // (eps_g <= 0), naming the cell.
  void update_voidage(const Particles& p);
  const std::vector<double>& voidage() const { return eps_g_; }
  const std::vector<int>& cell_of() const { return cell_; }

  // With the voidage of the last update_voidage and the frozen gas: set p.efx, p.efy to the
  // drag + pressure-gradient force of each particle; if sources is given, also fill it with the
  // drag reaction the gas momentum sees (per unit cell volume, gas.hpp).
  void particle_forces(const Gas& gas, Particles& p, GasSources* sources = nullptr);

  // Both, in order: what the driver calls at every DEM sub-step.
  void update(const Gas& gas, Particles& p, GasSources* sources = nullptr) {
    update_voidage(p);
    particle_forces(gas, p, sources);
  }

private:
  GasGrid grid_;
  double rho_g_, mu_g_, inv_cell_volume_;
  std::vector<double> vp_;          // particle volumes
  std::vector<int> cell_;           // cell of each particle
  std::vector<double> solid_, eps_g_, wen_yu_factor_;  // per cell: sum V_p, eps_g, eps_g^-2.65
};

}  // namespace wp::bed
