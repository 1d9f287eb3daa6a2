#pragma once
// Soft-sphere DEM of the Chapter 5 bed as MFIX-DEM defines it (section 5.2.2, 5.2.3; the case in
// data/mfix-fluid-bed-2d.md): linear spring-dashpot normal force with the dashpot from the
// restitution (5-10), tangential spring with Coulomb friction (Cundall & Strack), four walls,
// symplectic Euler, contact history and cell-list neighbour search.
//
// "Collision velocity" (the thesis does not define it): the normal relative velocity
// v_n = (v_i - v_j) . n_ij of the two particles at the first step at which they overlap; it is
// stored with the contact and fixes that contact's restitution e' = max(floor, e'(u0 = v_n / 2))
// (Chapter 2, u0 = each particle's approach speed in the centre-of-mass frame) and hence its
// dashpot eta_n for the whole contact. Walls stay dry (thesis 5.2.3).
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <vector>

#include "bed/particles.hpp"
#include "collision/parameters.hpp"

namespace wp::bed {

struct ContactParams {
  double kn = 1000.0;                // k_n, N/m, particles and walls
  double kt_factor = 2.0 / 7.0;      // k_t / k_n
  double eta_t_factor = 0.5;         // eta_t / eta_n
  double friction = 0.1;             // Coulomb mu, particles and walls
  double restitution = 0.95;         // dry particle-particle e
  double wall_restitution = 1.0;     // walls stay dry
  std::optional<collision::Collision> wet;  // if set: per contact e' = max(wet_floor, wet_restitution(u0 = v_n/2))
  double wet_floor = 0.001;
};

struct Box {
  double width = 0.15, height = 0.9;  // m; walls at x = 0, width and y = 0, height
};

struct DemParams {
  ContactParams contact;
  Box box;
  double gravity = 9.81;        // m/s^2, along -y
  // Pairs kept while |x_i - x_j| < (1 + skin)(r_i + r_j) (MFIX: 1.2, skin 0.2). Results are bitwise
  // independent of it (dem.cpp); 0.4 halves the rebuilds of a fast bed for a few cheap pair tests more.
  double neighbour_skin = 0.4;
};

// Over the new particle-particle contacts since the last reset (walls not counted).
struct ImpactStats {
  long impacts = 0;                 // contacts begun
  double sum_restitution = 0.0;     // sum of e' of those contacts (e when dry)
  double sum_normal_velocity = 0.0; // sum of their collision velocities v_n, m/s
};

class Dem {
public:
  // Validates p (core::ParameterError naming field, value and range) and the particles
  // (inside the box, positive radius/mass/inertia, consistent array lengths).
  Dem(const DemParams& p, Particles particles);

  // One symplectic-Euler step with the current efx/efy: v += dt (F/m + g); x += dt v; omega += dt T/I.
  // Throws core::ParameterError if dt is outside (0, max_time_step()], core::SolverError naming
  // the step, time and particle on a non-finite state or an overlap beyond a radius.
  void step(double dt);

  Particles& particles() { return p_; }  // state and efx/efy may be changed; properties may not
  const Particles& particles() const { return p_; }
  const DemParams& params() const { return params_; }
  double time() const { return time_; }
  long steps() const { return steps_; }

  const ImpactStats& impact_stats() const { return stats_; }
  void reset_impact_stats() { stats_ = ImpactStats{}; }

  // t_coll / 50 as MFIX, t_coll = pi / sqrt(k_n/m_eff - eta_n^2/(4 m_eff^2)), smallest over
  // particle-particle (dry e) and particle-wall contacts.
  double stable_time_step() const;
  // The stability limit of the integrator (see dem.cpp); step() refuses a larger dt.
  double max_time_step() const;

  double kinetic_energy() const;      // translational + rotational, J
  double potential_energy() const;    // gravitational m g y, J
  double spring_energy() const;       // normal + tangential springs of the current contacts, J
  long contacts() const;              // current particle-particle contacts
  long wall_contacts() const;         // current particle-wall contacts
  long neighbour_builds() const { return builds_; }  // neighbour-list builds so far (not saved)

  void save(std::ostream& out) const;  // binary: the whole state incl. contact history
  void load(std::istream& in);         // core::InputError if the stream is not a matching save

private:
  void derive();  // validated-parameter constants, inverse masses, cells
  void build_neighbours();
  [[gnu::noinline, gnu::cold]] void begin_contact(std::uint32_t k, std::size_t i, std::size_t j, double vn);
  void pair_forces(double dt);
  void walls_and_integrate(double dt);
  [[noreturn]] void fail(const char* what, std::size_t particle) const;

  DemParams params_;
  Particles p_;
  // derived, fixed
  std::vector<double> inv_mass_, inv_inertia_, wall_eta_;
  double dry_eta_factor_ = 0.0, eta_t_factor_ = 0.0, kt_ = 0.0, cutoff_factor_ = 0.0;
  double rebuild_distance2_ = 0.0;  // rebuild when a particle has moved this far (squared) since the last build
  double max_dt_ = 0.0, stable_dt_ = 0.0;
  // per-step work arrays
  std::vector<double> fx_, fy_, torque_;
  // neighbour pairs (i < j) in CSR form sorted by (i, j), with the contact history
  std::vector<std::uint32_t> pair_start_, pair_j_;
  std::vector<double> pair_xi_;    // tangential spring along t = z x n, m
  std::vector<double> pair_eta_;   // eta_n of the current contact; 0 when not in contact
  std::vector<double> pair_vn_;    // collision velocity of the current contact, m/s
  std::vector<std::uint8_t> pair_on_;  // 1 while in contact
  // scratch of the rebuild
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_, new_start_, new_j_;
  std::vector<double> new_xi_, new_eta_, new_vn_;
  std::vector<std::uint8_t> new_on_;
  int cells_x_ = 0, cells_y_ = 0;
  double cell_size_ = 0.0;
  // walls: 0 left, 1 right, 2 bottom, 3 top; tangential spring per particle and wall
  std::vector<double> wall_xi_[4];
  std::vector<std::uint8_t> wall_on_;  // touched a wall at the last step
  std::vector<double> x_ref_, y_ref_;  // positions at the last build
  double max_displacement2_ = 0.0;     // largest squared displacement since then
  double time_ = 0.0;
  long steps_ = 0;
  long builds_ = 0;
  ImpactStats stats_;
};

}  // namespace wp::bed
