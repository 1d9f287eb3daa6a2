#pragma once
// The volume-averaged incompressible gas of MFIX model A on a staggered (MAC) grid (5.2.1):
//   d(eps rho)/dt + div(eps rho u) = 0                                              (5-1)
//   d(eps rho u)/dt + div(eps rho u u) = -eps grad P + div(eps mu grad u) + eps rho g + f_p   (5-2)
// f_p = -sum_p K_p (u - v_p) / V_cell is the particles' drag reaction (coupling.hpp).
// Reading: 5-1..5-4 are lost in the extracted text; this is MFIX's model A as documented by MFIX
// (-eps_g grad P in the gas, the particles see -V_p grad P). The viscous stress is taken as
// div(eps mu grad u): MFIX's full 2 mu D - 2/3 mu tr(D) adds the transpose term, of order
// mu |grad u|, negligible here (cell Reynolds number ~ 10^3..10^4).
// Discretization as MFIX's tutorial: first-order upwind, implicit Euler, SIMPLE pressure correction
// with under-relaxation (P 0.8, U/V 0.5), normalized continuity residual 1e-3, at most 50
// iterations per step; momentum by symmetric Gauss-Seidel sweeps to round-off, the pressure correction
// by a sparse LDL^T factorization (Eigen).
// Boundaries: bottom = wall with a jet (mass inlet, gas only) on [jet_x0, jet_x1]; side walls and
// the rest of the bottom no-slip; top = pressure outlet, P = 0 in the ghost cell above the top
// row, zero normal gradient of both velocity components there.
#include <iosfwd>
#include <memory>
#include <vector>

namespace wp::bed {

struct GasGrid {
  int nx = 15, ny = 45;       // cells (Table 5-2)
  double width = 0.15;        // m
  double height = 0.90;       // m
  double depth = 0.004;       // slab depth dz, m (one particle diameter)
  double dx() const { return width / nx; }
  double dy() const { return height / ny; }
  double cell_volume() const { return dx() * dy() * depth; }
};

struct GasParams {
  GasGrid grid;
  double density = 1.205;          // rho_g, kg/m^3
  double viscosity = 1.8e-5;       // mu_g, Pa s
  double gravity = 9.81;           // m/s^2, acting in -y
  double dt = 5e-4;                // fluid time step, s (Table 5-2)
  double jet_velocity = 42.0;      // inlet gas velocity, m/s
  double jet_x0 = 0.07;            // inlet spans jet_x0 <= x <= jet_x1 (cells whose centre lies in it)
  double jet_x1 = 0.08;
  double initial_velocity = 2.8;   // initial vertical gas velocity everywhere, m/s
  double relax_pressure = 0.8;     // SIMPLE under-relaxation of P
  double relax_velocity = 0.5;     // and of U, V
  double tolerance = 1e-3;         // continuity residual sum|r| / sum of |flux terms| (MFIX's normalization)
  int max_iterations = 50;         // SIMPLE iterations per step
};

// The particles' effect on the gas in each cell (index i + nx j), per unit cell volume:
// k = sum K_p / V_cell (kg m^-3 s^-1) and kvx, kvy = sum K_p v_p / V_cell, with K_p = beta V_p / eps_s.
struct GasSources {
  std::vector<double> k, kvx, kvy;
};

struct GasStepInfo {
  int iterations = 0;
  double residual = 0.0;  // sum |mass imbalance| / sum |flux terms| of the last momentum prediction
  bool converged = false;
};

class Gas {
public:
  explicit Gas(const GasParams& p);  // validates p; u = 0, v = initial_velocity, P = 0
  ~Gas();
  Gas(Gas&&) noexcept;
  Gas& operator=(Gas&&) noexcept;

  const GasParams& params() const { return p_; }
  const GasGrid& grid() const { return p_.grid; }
  int cells() const { return p_.grid.nx * p_.grid.ny; }

  // One implicit fluid step of length params().dt with the gas voidage eps_g per cell (each in
  // (0, 1]) and the particle sources; the previous step's voidage enters d(eps)/dt (the first
  // step takes eps_old = eps_g).
  GasStepInfo step(const std::vector<double>& eps_g, const GasSources& sources);

  // Face velocities: u(i, j) on x = i dx (i = 0..nx), v(i, j) on y = j dy (j = 0..ny); P at centres.
  double u(int i, int j) const { return u_[static_cast<std::size_t>(i + (p_.grid.nx + 1) * j)]; }
  double v(int i, int j) const { return v_[static_cast<std::size_t>(i + p_.grid.nx * j)]; }
  double pressure(int i, int j) const { return pr_[static_cast<std::size_t>(i + p_.grid.nx * j)]; }
  const std::vector<double>& pressure() const { return pr_; }
  // Cell-centre gas velocity (average of the two faces) and pressure gradient (central
  // differences; one-sided at the walls; the outlet ghost P = 0 above the top row).
  const std::vector<double>& centre_u() const { return uc_; }
  const std::vector<double>& centre_v() const { return vc_; }
  const std::vector<double>& grad_px() const { return gx_; }
  const std::vector<double>& grad_py() const { return gy_; }
  // Gas mass flow per unit depth (kg/s/m) through the bottom inlet and the top outlet.
  double inflow() const;
  double outflow() const;
  // Net mass imbalance of each cell, rho (eps - eps_old) V/dt + sum of outflows (kg/s/m).
  std::vector<double> continuity_residual() const;

  void save(std::ostream& out) const;  // bitwise state (binary)
  void load(std::istream& in);

private:
  // Upwind voidage of the mass flux through u face (i, j) and v face (i, j); wall faces carry no
  // flux (their upwind cell is clamped into the grid), the inlet and the outlet ghost carry gas only.
  double face_voidage_u(int i, int j) const;
  double face_voidage_v(int i, int j) const;
  struct Solver;
  GasParams p_;
  std::vector<double> u_, v_, pr_, eps_, eps_old_, vin_;
  std::vector<double> uc_, vc_, gx_, gy_;
  bool has_eps_ = false;
  std::unique_ptr<Solver> solver_;
  void update_centre_fields();
};

}  // namespace wp::bed
