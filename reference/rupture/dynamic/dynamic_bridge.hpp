#pragma once
// An axisymmetric two-phase Navier-Stokes model of a liquid bridge between two separating spheres
// (thesis section 4.5, which used FLUENT VOF): Cahn-Hilliard phase field (phi = +1 liquid, -1 gas)
// with wetting boundary conditions, a projection on the cell faces with the variable-density
// pressure equation and the well-balanced capillary force mu_c grad phi, on a body-fitted grid that stretches
// with the gap: r is uniform, and along each grid column z runs uniformly from the lower to the
// upper wall, so the sphere surfaces are grid lines and the grid velocity is z-stretching only.
//
// Dimensionless throughout (thesis eq. 4-2): lengths / R, velocities / v (the relative separation
// speed), time / (R / v), pressure / (sigma / R). Then
//   We rho (du/dt + u.grad u) = -grad p + Ca div(mu (grad u + grad u^T)) + mu_c grad phi + Bo rho g_hat
// (the thesis's groups 4-2; the gas's own hydrostatic pressure is carried by the outlet pressure)
// with rho, mu = 1 in the liquid and the ratios in the gas. Sphere i is below (z < 0), sphere j
// above; the spheres move apart at -speed/2 and +speed/2; Bo > 0: gravity from i toward j (+z).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rupture/bridge.hpp"

namespace wp::rupture::dynamic {

enum class WallKind {
  sphere,    // a sphere of radius 1 (R), its tip at z = -gap/2 (lower) or +gap/2 (upper); no slip, contact angle
  plate,     // the plane z = -gap/2 or +gap/2; no slip, contact angle
  symmetry,  // the same plane as a mirror: free slip, no flux (a 90 deg contact angle)
};

struct Wall {
  WallKind kind = WallKind::sphere;
  double contact_angle = 0.5235987755982988;  // theta (rad) measured in the liquid, (0, pi)
};

// The physics, in the thesis's groups (4-2).
struct FlowParams {
  double ca = 1e-2;     // Ca = mu_l v / sigma, (0, 1e3]
  double we = 7.2;      // We = rho_l v^2 R / sigma, (0, 1e4] (water, R = 1 mm at Ca 1e-2: Ca^2 / Oh^2)
  double bond = 0.0;    // Bo = rho_l g R^2 / sigma, [-10, 10]; > 0: gravity points from sphere i to j
  double density_ratio = 1.204 / 998.2;     // rho_gas / rho_liquid, (0, 1] (air over water, 20 C)
  double viscosity_ratio = 1.813e-5 / 1.002e-3;  // mu_gas / mu_liquid, (0, 1]
  double speed = 1.0;   // separation speed / v, [0, 10]: 0 holds the walls still (static tests)
  // The Cahn-Hilliard diffusion length l_d = sqrt(M mu_l) / R, (0, 1], at the interface width
  // kMobilityReferenceWidth: it moves the contact line (as a slip length does); the mobility is
  // M = l_d^2 / Ca in these units there, and MobilityScaling says how M follows eps. 0.1 is the value of the scene
  // dyn-contact-line-mobility with the smallest volume drift at Ca = 0.01 among those that bring S*
  // within 5 % of the quasi-static value at Ca = 0.001 (chosen without the volume constraint).
  double diffusion_length = 0.1;
  double slip_length = 0.0;  // Navier slip length l_s / R on spheres and plates, [0, 1]; 0: no slip
};

// Throws core::ParameterError naming the field, its value and the allowed range.
void validate(const FlowParams& f);

// The Cahn-Hilliard mobility on a face between cells P and N: M times 1, w or w^2 with
// w = (1 - phi_P^2)(1 - phi_N^2). A degenerate weight confines diffusion to the interface layer; w^2
// also stops most of the halo of dissolved liquid that spreads into the gas next to it (the
// liquid's equilibrium bulk shift), which w lets grow at low Ca, but its stiffer contact lines
// can blow up (16 x 10 cells at Ca = 0.1, We = 720; l_d = 0.02 on 48 x 32), so w is the default.
enum class MobilityWeight { constant, degenerate, degenerate_squared };

// What the mobility holds fixed as eps falls with the grid. sharp_limit: the transport coefficient of
// the model's sharp-interface limit, M for the constant weight (bulk diffusion; Yue, Zhou & Feng 2010)
// and M eps for the degenerate ones, whose flux runs in the interface layer (surface diffusion; Lee,
// Muench & Sueli 2016), so M = l_d^2 eps_ref / (Ca eps) there. fixed: M = l_d^2 / Ca at every width;
// with a degenerate weight the layer's transport then vanishes with eps, and so does the diffusion
// that moves the contact line: S* at Ca = 0.01 grew by a larger step at each refinement (dyn-grid-study).
enum class MobilityScaling { sharp_limit, fixed };
// eps_ref / R, the width at which l_d is given: 1.5 dr of the coarse preset (48 columns, r_out 0.8).
inline constexpr double kMobilityReferenceWidth = 0.025;

// The viscous term: explicit Euler, whose time step stays under the viscous limit h^2 / (4 nu), or
// implicit Euler (coupled in u_r and u_z; one more linear solve per step, 1.7 x the cost of a step on
// the coarse preset), which drops that limit. Implicit pays off where viscosity binds the step, We << Ca
// (8 x fewer steps at We = Ca = 0.01 on 16 x 10 cells). The capillary-wave limit stays: the larger
// visco-capillary step of Galusinski & Vigneaux (2008), ~ Ca mu h, grew spurious velocities with this
// explicit capillary coupling (~150 v at We = 1.4e-5, Ca = 0.01), so it is not used.
enum class ViscousScheme { explicit_euler, implicit_euler };

// The face value of phi in its advective flux. van_leer: upwind with van Leer's limiter, bounded.
// central: the mean of the two cells, no numerical diffusion but dispersive, and with the explicit
// advection stable only while the Cahn-Hilliard diffusion damps the cell-scale wiggles (it blew up at
// Ca 0.1, We 724 on 24 x 16 cells). Where eps > 4 l_d, outside the sharp-interface regime of Yue, Zhou &
// Feng (2010), the choice moves a drop's damping by up to 0.5 x Lamb's rate (dyn-oscillating-drop); at
// the default l_d it moved S* at Ca 0.01 by under 0.001 on 32 x 21 to 72 x 48 cells (probed). Velocity
// is always advected with van Leer's limiter.
enum class PhaseAdvection { van_leer, central };

// The sharp (phi > 0) volume. The Cahn-Hilliard step conserves the integral of phi but lets the
// phi > 0 region shrink into the bulk shift of the phases and a halo of dissolved liquid in the gas
// (Yue, Zhou & Feng 2007): 10-24 % of the bridge up to rupture on 32 x 21 cells with eps = 1.5 dr
// (more at low Ca and with a wider interface; dyn-slow-stretching, dyn-grid-study). interface_shift
// holds the sharp volume at its initial value by a global (Lagrange-multiplier) constraint after
// every step, phi += delta (1 - phi^2): for the tanh profile a uniform normal shift of the
// interface by sqrt(2) eps delta, which puts the lost liquid back on the interface. none: the
// Cahn-Hilliard step alone (the integral of phi conserved to round-off).
enum class VolumeConstraint { none, interface_shift };

// The widest interface in cells that GridParams accepts: a fixed eps held over four grids of ratio 1.5
// from 1.5 cells reaches 1.5 * 1.5^3 = 5.06 cells (dyn-grid-study).
constexpr double kMaxCahn = 8.0;

// The grid and the phase-field resolution.
struct GridParams {
  int nr = 96;           // cells in r, [8, 2048]
  int nz = 64;           // cells between the walls, [8, 2048]
  double r_out = 0.8;    // outer (pressure) boundary r / R, (0, 0.99] for spheres
  // Interface width eps in units of the radial cell size dr, [0.5, kMaxCahn]. 1.5: at eps = dr the discrete
  // interface's energy depends on its position in the cell (+-1e-3, discrete_interface_tension.hpp),
  // which the Laplace pressure picks up times radius / dr (-12 % on a thread 17 cells in radius);
  // at 1.5 dr that potential is 260 x weaker (scene dyn-interface-pinning).
  double cahn = 1.5;
  double cfl = 0.25;     // safety factor on every explicit time-step limit, (0, 1]
  MobilityWeight mobility_weight = MobilityWeight::degenerate;
  MobilityScaling mobility_scaling = MobilityScaling::sharp_limit;
  ViscousScheme viscous = ViscousScheme::explicit_euler;
  PhaseAdvection phase_advection = PhaseAdvection::van_leer;
  VolumeConstraint volume = VolumeConstraint::interface_shift;
};

// The Cahn-Hilliard mobility M (dimensionless, see FlowParams::diffusion_length) at the interface width eps / R.
double mobility(const FlowParams& f, const GridParams& g, double eps);

// Grid presets in the thesis's style (Table 4-3 had 5040 / 10800 / 24300 cells).
enum class GridLevel { coarse, medium, fine };
GridParams grid_preset(GridLevel level);

// The signed distance to the interface, > 0 in the liquid: the initial phase field is
// tanh(d / (sqrt(2) eps)).
using LiquidDistance = std::function<double(double r, double z)>;

struct FlowCase {
  Wall lower, upper;
  double gap = 0.5;        // initial wall separation S0 / R (tip to tip, or plane to plane), (0, 10]
  FlowParams flow;
  GridParams grid;
  LiquidDistance liquid;   // required
};

// Initial interfaces.
LiquidDistance sphere_drop(double radius, double z_center, double p2_amplitude = 0.0);   // r = a (1 + d P2(cos))
// r = a (1 + d sin(k z)): its crests lie on the planes z = +-pi / (2 k) (a gap of pi / k between
// symmetry planes holds half a wavelength).
LiquidDistance liquid_thread(double radius, double amplitude, double wavenumber);
// The meridian of an equilibrium bridge (z measured from sphere i's tip, as in Profile) placed in
// a gap of size S: the liquid is r < r_profile(z). Extended as a cylinder beyond the contact lines.
LiquidDistance bridge_meridian(const Profile& profile, double separation);

// Diagnostics at one instant.
struct FlowState {
  double time = 0.0;
  double separation = 0.0;       // current gap / R
  double liquid_volume = 0.0;    // integral of (1 + phi) / 2, / R^3 (without a volume constraint conserved to round-off until dissolved liquid reaches the outlet)
  double sharp_volume = 0.0;     // volume where phi > 0 (what a sharp interface encloses; held by VolumeConstraint::interface_shift)
  double neck_radius = 0.0;      // smallest radius of phi = 0 (parabola through three rows); 0 after rupture
  double neck_z = 0.0;           // axis position of the row with the smallest radius
  double max_speed = 0.0;        // max |u| / v
  double kinetic_energy = 0.0;   // sum of rho |u|^2 / 2 dV (dimensionless, / (rho_l v^2 R^3))
  // The bulk liquid's pressure, / (sigma / R): the mean over phi > 0.9 of p + mu_c (1 - phi). At rest, with
  // mu_c uniform, the potential form's force gives p = p_bulk - mu_c (1 - phi) in the layer, so the mean of
  // p alone over phi > 0.9 (up to commit ef6450a) read about 1 % low at eps = 0.033 R on a bridge.
  double liquid_pressure = 0.0;
  long step = 0;
};

// Fields at one instant on the cell centres (row-major: index = j * nr + i, j along z).
struct FlowSnapshot {
  int nr = 0, nz = 0;
  std::vector<double> node_r, node_z;  // (nr + 1) x (nz + 1) nodes, index j * (nr + 1) + i
  std::vector<double> r, z, phi, ur, uz, p, mu_c;
  FlowState state;
};

class DynamicBridge {
public:
  explicit DynamicBridge(FlowCase c);  // validates; builds the grid and the initial fields
  // Advance one time step (its size from the capillary, viscous, advective and Cahn-Hilliard
  // limits times cfl; never past `t_max`). Throws core::SolverError if the solution blows up.
  void step(double t_max = 1e300);
  FlowState state() const;
  FlowSnapshot snapshot() const;
  // Liquid volume on each side of z = z_cut (lower, upper).
  std::pair<double, double> split_volume(double z_cut) const;
  // The liquid column on the axis is cut (phi <= 0 on the axis between liquid below and above; a
  // symmetry wall mirrors the column, so a cut on the mirror plane counts, and liquid that does not
  // span the gap between two mirror planes reads as cut from its images).
  bool ruptured() const;
  double dt() const;  // the last step's size
  int cells() const;
  // The axial force across the grid's middle face row (j = nz / 2; level, so the plane z = 0, for walls
  // symmetric about it and an even nz), / (sigma R), > 0 pulling the
  // walls together: the flux of the diffuse interface's total stress (e - p) I - lambda grad phi grad phi,
  // whose divergence is the force -grad p + mu_c grad phi. At rest it is the force the bridge exerts on each
  // sphere (the gorge method of the quasi-static model: 2 pi r_neck - pi r_neck^2 P at a sharp neck).
  double midplane_force() const;

  ~DynamicBridge();
  DynamicBridge(DynamicBridge&&) noexcept;
  DynamicBridge& operator=(DynamicBridge&&) noexcept;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Stretching a bridge to rupture.
struct RuptureOptions {
  double max_separation = 3.0;             // give up (SolverError) past this gap / R
  std::vector<double> snapshot_separations; // record snapshots when the gap first reaches these
  std::function<void(const FlowState&)> progress;  // called at the start and every `progress_every` steps
  int progress_every = 200;
};

struct DynamicRupture {
  double rupture_distance = 0.0;   // S* / R: the gap when the neck first closes (phi < 0 on the axis)
  double transfer_fraction = 0.0;  // liquid on sphere i's (lower) side of the neck / total, at rupture
  double volume_drift = 0.0;       // |V(rupture) / V(0) - 1| of the sharp (phi > 0) volume
  // The same for the integral of (1 + phi) / 2: round-off without a volume constraint; with one,
  // the liquid it put back (what the Cahn-Hilliard step moved out of phi > 0).
  double integral_drift = 0.0;
  double neck_z = 0.0;
  long steps = 0;
  int cells = 0;
  std::vector<FlowState> history;      // every `progress_every` steps
  std::vector<FlowSnapshot> snapshots; // at the requested separations, and the last one before rupture
};

DynamicRupture stretch_to_rupture(FlowCase c, const RuptureOptions& opt = {});

// A bridge of volume V between the spheres with angles theta_i, theta_j (rad), starting from the
// exact Young-Laplace equilibrium at separation s0 (the Bond number of `flow` included).
FlowCase sphere_bridge_case(double volume, double theta_i, double theta_j, double s0, const FlowParams& flow,
                            const GridParams& grid);

namespace thesis {
// Table 4-1's liquid and size: water (20 C: mu 1.002e-3 Pa s, rho 998.2 kg/m^3, sigma 0.0728 N/m)
// on spheres of R = 1 mm. Its Ohnesorge number Oh = mu / sqrt(rho sigma R), and the Weber number
// We = Ca^2 / Oh^2 of that liquid stretched at the speed that gives Ca.
double water_ohnesorge();
double water_weber(double ca);
// Its Bond number rho g R^2 / sigma (4-2) with g = 9.81 m/s^2: 0.1345.
double water_bond();
}  // namespace thesis

}  // namespace wp::rupture::dynamic
