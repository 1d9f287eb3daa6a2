#include "bed/dem.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>

#include "bed/dem_contact.hpp"
#include "collision/energy_model.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

using contact::collision_time;
using contact::dashpot_factor;

void validate(const DemParams& p) {
  const ContactParams& c = p.contact;
  core::require_positive("kn", c.kn);
  core::require_range("kt_factor", c.kt_factor, 0.0, inf, true, true);
  core::require_range("eta_t_factor", c.eta_t_factor, 0.0, inf, false, true);
  core::require_range("friction", c.friction, 0.0, inf, false, true);
  core::require_range("restitution", c.restitution, 0.0, 1.0, true, false);
  core::require_range("wall_restitution", c.wall_restitution, 0.0, 1.0, true, false);
  core::require_range("wet_floor", c.wet_floor, 0.0, 1.0, true, false);
  core::require_positive("box.width", p.box.width);
  core::require_positive("box.height", p.box.height);
  core::require_finite("gravity", p.gravity);
  core::require_range("neighbour_skin", p.neighbour_skin, 0.0, 10.0, true, false);
}

std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

// Centres at least one radius from every wall (strict, for a new state) or merely inside the box.
void validate(const Particles& p, const Box& box, bool strict) {
  const std::size_t n = p.size();
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw core::ParameterError("particles", std::to_string(n), "fewer than 2^32 - 1");
  const std::vector<double>* arrays[] = {&p.y, &p.vx, &p.vy, &p.omega, &p.radius, &p.mass, &p.inertia, &p.efx, &p.efy};
  const char* names[] = {"y", "vx", "vy", "omega", "radius", "mass", "inertia", "efx", "efy"};
  for (std::size_t k = 0; k < std::size(arrays); ++k)
    if (arrays[k]->size() != n)
      throw core::ParameterError(names[k], std::to_string(arrays[k]->size()) + " values",
                                 "as many as x (" + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i) {
    core::require_range(indexed("radius", i), p.radius[i], 0.0, 0.5 * std::min(box.width, box.height), true, true);
    core::require_range(indexed("mass", i), p.mass[i], 0.0, inf, true, true);
    core::require_range(indexed("inertia", i), p.inertia[i], 0.0, inf, true, true);
    const double r = p.radius[i];
    const double gap = strict ? r : 0.0;
    core::require_range(indexed("x", i), p.x[i], gap, box.width - gap);
    core::require_range(indexed("y", i), p.y[i], gap, box.height - gap);
    for (const double v : {p.vx[i], p.vy[i], p.omega[i], p.efx[i], p.efy[i]})
      core::require_finite(indexed("velocity or external force of particle", i), v);
  }
}

using contact::tangential_force;

// Binary stream helpers for save/load.
template <class T>
void put(std::ostream& o, const T& v) { o.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
T get(std::istream& in) {
  T v{};
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) throw core::InputError("DEM state: truncated stream");
  return v;
}
template <class T>
void get_vec(std::istream& in, std::vector<T>& v, std::uint64_t expected) {
  const auto n = get<std::uint64_t>(in);
  if (n != expected) throw core::InputError("DEM state: array of " + std::to_string(n) + " values where " +
                                             std::to_string(expected) + " were expected");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) throw core::InputError("DEM state: truncated stream");
}

constexpr char magic[8] = {'W', 'P', 'D', 'E', 'M', '0', '0', '1'};

// Everything in DemParams that changes the dynamics, for load() to refuse a foreign state.
std::vector<double> fingerprint(const DemParams& p) {
  const ContactParams& c = p.contact;
  std::vector<double> f = {c.kn, c.kt_factor, c.eta_t_factor, c.friction, c.restitution, c.wall_restitution,
                           c.wet_floor, p.box.width, p.box.height, p.gravity, p.neighbour_skin,
                           c.wet ? 1.0 : 0.0};
  if (c.wet) {
    const auto& w = *c.wet;
    f.insert(f.end(), {w.params().restitution, w.k(), w.L0(), w.L1(), w.capillary_speed2()});
  }
  return f;
}

}  // namespace

Dem::Dem(const DemParams& p, Particles particles) : params_(p), p_(std::move(particles)) {
  validate(params_);
  const std::size_t n = p_.size();
  if (p_.efx.empty()) p_.efx.assign(n, 0.0);
  if (p_.efy.empty()) p_.efy.assign(n, 0.0);
  validate(p_, params_.box, true);
  derive();
  for (auto& w : wall_xi_) w.assign(n, 0.0);
  wall_on_.assign(n, 1);
  pair_start_.assign(n + 1, 0);
  build_neighbours();
}

void Dem::derive() {
  const ContactParams& c = params_.contact;
  const std::size_t n = p_.size();
  inv_mass_.resize(n);
  inv_inertia_.resize(n);
  wall_eta_.resize(n);
  fx_.assign(n, 0.0);
  fy_.assign(n, 0.0);
  torque_.assign(n, 0.0);
  const double wall_c = dashpot_factor(c.wall_restitution);
  double m_min = inf, r_min = inf, r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    inv_mass_[i] = 1.0 / p_.mass[i];
    inv_inertia_[i] = 1.0 / p_.inertia[i];
    wall_eta_[i] = wall_c * std::sqrt(p_.mass[i] * c.kn);  // 5-10 with m_eff = m at a wall
    m_min = std::min(m_min, p_.mass[i]);
    r_min = std::min(r_min, p_.radius[i]);
    r_max = std::max(r_max, p_.radius[i]);
  }
  dry_eta_factor_ = dashpot_factor(c.restitution);
  kt_ = c.kt_factor * c.kn;
  cutoff_factor_ = 1.0 + params_.neighbour_skin;
  // A pair outside the list is farther apart than (1 + skin)(r_i + r_j) >= (r_i + r_j) + 2 skin r_min;
  // it cannot touch before the two have moved a total of 2 skin r_min, i.e. before the largest
  // displacement of any particle since the rebuild reaches skin r_min (Verlet's criterion).
  const double rebuild_distance = params_.neighbour_skin * (n ? r_min : 0.0);
  rebuild_distance2_ = rebuild_distance * rebuild_distance;
  if (n == 0) {
    stable_dt_ = max_dt_ = inf;
  } else {
    // MFIX: dt = min t_coll / 50 over the contact types; the lightest pair has m_eff >= m_min / 2.
    stable_dt_ = std::min(collision_time(c.kn, 0.5 * m_min, c.restitution),
                          collision_time(c.kn, m_min, c.wall_restitution)) / 50.0;
    // Stability of symplectic Euler on a damped oscillator x'' = -w^2 x - 2 zeta w x':
    // the step matrix has det 1 - 2 zeta w dt and trace 2 - (w dt)^2 - 2 zeta w dt, stable (Jury) iff
    // (w dt)^2 + 4 zeta w dt < 4, i.e. w dt < 2 (sqrt(1 + zeta^2) - zeta). The stiffest mode of a 2D
    // close packing (6 contacts, normal and tangential springs with rotation) is bounded by
    // Gershgorin's circles at w^2 <= 12 k_n / m_min (the pair alone: 2 k_n / m_min). A strongly
    // polydisperse packing (more than 6 contacts on a light particle) could need a smaller step.
    double e_min = std::min(c.restitution, c.wall_restitution);
    if (c.wet) e_min = std::min(e_min, c.wet_floor);
    const double zeta = 0.5 * dashpot_factor(e_min);
    const double w = std::sqrt(12.0 * c.kn / m_min);
    max_dt_ = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;
  }
  // Cells at least as wide as the largest cut-off: every listed pair lies in adjacent cells. In a
  // box far larger than the particles the cells grow so that there are at most about 4 N of them.
  cell_size_ = std::max(cutoff_factor_ * 2.0 * r_max, 1e-300);
  const double area_cells = params_.box.width * params_.box.height / (cell_size_ * cell_size_);
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  if (area_cells > max_cells) cell_size_ *= std::sqrt(area_cells / max_cells);
  cells_x_ = std::max(1, static_cast<int>(params_.box.width / cell_size_));
  cells_y_ = std::max(1, static_cast<int>(params_.box.height / cell_size_));
  cell_start_.assign(static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_) + 1, 0);
  cell_items_.assign(n, 0);
  cell_of_.assign(n, 0);
}

double Dem::stable_time_step() const { return stable_dt_; }
double Dem::max_time_step() const { return max_dt_; }

void Dem::fail(const char* what, std::size_t i) const {
  std::ostringstream s;
  s.precision(17);
  s << "DEM step " << steps_ + 1 << " (t = " << time_ << " s): " << what << " at particle " << i << " (x = "
    << p_.x[i] << " m, y = " << p_.y[i] << " m, r = " << p_.radius[i] << " m)";
  throw core::SolverError(s.str());
}

void Dem::build_neighbours() {
  const std::size_t n = p_.size();
  const double inv_wx = cells_x_ / params_.box.width, inv_wy = cells_y_ / params_.box.height;
  // Counting sort of the particles into row-major cells.
  std::fill(cell_start_.begin(), cell_start_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p_.x[i] + p_.y[i])) fail("non-finite position", i);
    const int cx = std::clamp(static_cast<int>(p_.x[i] * inv_wx), 0, cells_x_ - 1);
    const int cy = std::clamp(static_cast<int>(p_.y[i] * inv_wy), 0, cells_y_ - 1);
    cell_of_[i] = static_cast<std::uint32_t>(cy * cells_x_ + cx);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  new_start_.assign(cell_start_.begin(), cell_start_.end() - 1);  // fill cursors (reused below)
  for (std::size_t i = 0; i < n; ++i) cell_items_[new_start_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  // Pairs i < j within the cut-off, each i's partners sorted by j: the force sums then run in one
  // order whatever the skin or the rebuild times, so these never change a result.
  new_start_.resize(n + 1);
  new_j_.clear();
  const double* x = p_.x.data();
  const double* y = p_.y.data();
  const double* rad = p_.radius.data();
  for (std::size_t i = 0; i < n; ++i) {
    const auto first = static_cast<std::uint32_t>(new_j_.size());
    new_start_[i] = first;
    const int cx = static_cast<int>(cell_of_[i]) % cells_x_, cy = static_cast<int>(cell_of_[i]) / cells_x_;
    const double xi = x[i], yi = y[i], ri = rad[i];
    const int gx0 = std::max(0, cx - 1), gx1 = std::min(cells_x_ - 1, cx + 1);
    for (int gy = std::max(0, cy - 1); gy <= std::min(cells_y_ - 1, cy + 1); ++gy) {
      // the three cells of a row are contiguous in cell_items_
      const std::uint32_t k0 = cell_start_[gy * cells_x_ + gx0], k1 = cell_start_[gy * cells_x_ + gx1 + 1];
      for (std::uint32_t k = k0; k < k1; ++k) {
        const std::uint32_t j = cell_items_[k];
        if (j <= i) continue;
        const double dx = x[j] - xi, dy = y[j] - yi, cut = cutoff_factor_ * (ri + rad[j]);
        if (dx * dx + dy * dy < cut * cut) new_j_.push_back(j);
      }
    }
    for (std::uint32_t a = first + 1; a < new_j_.size(); ++a)  // insertion sort: a handful of partners
      for (std::uint32_t b = a; b > first && new_j_[b - 1] > new_j_[b]; --b) std::swap(new_j_[b - 1], new_j_[b]);
  }
  new_start_[n] = static_cast<std::uint32_t>(new_j_.size());
  // Carry the contact history over (both lists sorted by j within each i).
  const std::size_t m = new_j_.size();
  new_xi_.assign(m, 0.0);
  new_eta_.assign(m, 0.0);
  new_vn_.assign(m, 0.0);
  new_on_.assign(m, 0);
  if (!pair_j_.empty())
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t q = new_start_[i];
      const std::uint32_t q_end = new_start_[i + 1];
      for (std::uint32_t k = pair_start_[i]; k < pair_start_[i + 1]; ++k) {
        if (!pair_on_[k]) continue;
        while (q < q_end && new_j_[q] < pair_j_[k]) ++q;
        if (q == q_end) break;
        if (new_j_[q] == pair_j_[k]) {
          new_xi_[q] = pair_xi_[k];
          new_eta_[q] = pair_eta_[k];
          new_vn_[q] = pair_vn_[k];
          new_on_[q] = 1;
        }
      }
    }
  pair_start_.swap(new_start_);
  pair_j_.swap(new_j_);
  pair_xi_.swap(new_xi_);
  pair_eta_.swap(new_eta_);
  pair_vn_.swap(new_vn_);
  pair_on_.swap(new_on_);
  x_ref_ = p_.x;  // capacity kept: no allocation after the first build
  y_ref_ = p_.y;
  max_displacement2_ = 0.0;
  ++builds_;
}

// First touch of pair k = (i, j): the collision velocity v_n fixes this contact's e' and eta_n
// for its whole duration; the impact is counted.
void Dem::begin_contact(std::uint32_t k, std::size_t i, std::size_t j, double vn) {
  const ContactParams& c = params_.contact;
  const double m_eff = contact::effective_mass(p_.mass[i], p_.mass[j]);
  double e_factor = dry_eta_factor_;
  double e = c.restitution;
  if (c.wet) {
    const double u0 = 0.5 * vn;  // each particle's approach speed in the centre-of-mass frame
    e = u0 > 0.0 ? std::max(c.wet_floor, collision::wet_restitution(*c.wet, u0)) : c.wet_floor;
    e_factor = dashpot_factor(e);
  }
  pair_on_[k] = 1;
  pair_eta_[k] = e_factor * std::sqrt(m_eff * c.kn);  // 5-10
  pair_vn_[k] = vn;
  pair_xi_[k] = 0.0;
  ++stats_.impacts;
  stats_.sum_restitution += e;
  stats_.sum_normal_velocity += vn;
}

void Dem::pair_forces(double dt) {
  const ContactParams& c = params_.contact;
  const std::size_t n = p_.size();
  std::copy(p_.efx.begin(), p_.efx.end(), fx_.begin());  // external forces first, then the contacts
  std::copy(p_.efy.begin(), p_.efy.end(), fy_.begin());
  std::fill(torque_.begin(), torque_.end(), 0.0);
  const double* x = p_.x.data();
  const double* y = p_.y.data();
  const double* vx = p_.vx.data();
  const double* vy = p_.vy.data();
  const double* om = p_.omega.data();
  const double* rad = p_.radius.data();
  double* fx = fx_.data();
  double* fy = fy_.data();
  double* tq = torque_.data();
  const double kn = c.kn, kt = kt_, inv_kt = 1.0 / kt_, mu = c.friction, eta_t_factor = c.eta_t_factor;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], ri = rad[i], vxi = vx[i], vyi = vy[i], omi = om[i];
    double fxi = 0.0, fyi = 0.0, tqi = 0.0;
    for (std::uint32_t k = pair_start_[i]; k < pair_start_[i + 1]; ++k) {
      const std::uint32_t j = pair_j_[k];
      const double dx = x[j] - xi, dy = y[j] - yi, rs = ri + rad[j];
      const double d2 = dx * dx + dy * dy;
      if (!(d2 < rs * rs)) {  // apart: the contact, if any, has ended and its history goes
        if (pair_on_[k]) {
          pair_on_[k] = 0;
          pair_xi_[k] = 0.0;
          pair_eta_[k] = 0.0;
          pair_vn_[k] = 0.0;
        }
        continue;
      }
      const double d = std::sqrt(d2), inv_d = 1.0 / d;
      const double nx = dx * inv_d, ny = dy * inv_d;  // unit normal from i to j
      const double delta = rs - d;                    // overlap
      if (delta > std::min(ri, rad[j])) fail("overlap beyond a radius with a neighbour", i);
      const double rvx = vxi - vx[j], rvy = vyi - vy[j];
      const double vn = rvx * nx + rvy * ny;  // > 0 while approaching
      // Lever arms from each centre to the plane of the contact circle (MFIX's DIST_CL, DIST_CI).
      const double li = 0.5 * (d + (ri * ri - rad[j] * rad[j]) * inv_d), lj = d - li;
      // Tangential relative velocity of the contact points along t = z x n = (-ny, nx).
      const double vt = -rvx * ny + rvy * nx + omi * li + om[j] * lj;
      if (!pair_on_[k]) begin_contact(k, i, j, vn);  // first touch
      const double eta = pair_eta_[k];
      const double fn = contact::normal_force(kn, delta, eta, vn);
      const double ft = tangential_force(pair_xi_[k], vt, fn, kt, inv_kt, eta_t_factor * eta, mu, dt);
      const double fxk = -fn * nx - ft * ny, fyk = -fn * ny + ft * nx;  // on i: -f_n n + f_t t
      fxi += fxk;
      fyi += fyk;
      fx[j] -= fxk;
      fy[j] -= fyk;
      tqi += li * ft;     // (l_i n) x (f_t t)
      tq[j] += lj * ft;   // (-l_j n) x (-f_t t)
    }
    fx[i] += fxi;
    fy[i] += fyi;
    tq[i] += tqi;
  }
}

void Dem::walls_and_integrate(double dt) {
  const ContactParams& c = params_.contact;
  const std::size_t n = p_.size();
  const double W = params_.box.width, H = params_.box.height, g = params_.gravity;
  const double kn = c.kn, kt = kt_, inv_kt = 1.0 / kt_, mu = c.friction, eta_t_factor = c.eta_t_factor;
  double* x = p_.x.data();
  double* y = p_.y.data();
  double* vx = p_.vx.data();
  double* vy = p_.vy.data();
  double* om = p_.omega.data();
  double d2_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p_.radius[i];
    double fxi = fx_[i], fyi = fy_[i], tqi = torque_[i];
    // Wall k with outward normal (nx, ny) (from the centre to the wall) and overlap delta;
    // the same law as a pair with m_eff = m and the wall at rest.
    auto wall = [&](int k, double delta, double nx, double ny) {
      double& xi_w = wall_xi_[k][i];
      if (!(delta > 0.0)) {
        xi_w = 0.0;
        return;
      }
      if (delta > r) fail("overlap beyond its radius with a wall", i);
      const double l = r - delta;
      const double vn = vx[i] * nx + vy[i] * ny;
      const double vt = -vx[i] * ny + vy[i] * nx + om[i] * l;
      const double eta = wall_eta_[i];
      const double fn = contact::normal_force(kn, delta, eta, vn);
      const double ft = tangential_force(xi_w, vt, fn, kt, inv_kt, eta_t_factor * eta, mu, dt);
      fxi += -fn * nx - ft * ny;
      fyi += -fn * ny + ft * nx;
      tqi += l * ft;
    };
    // wall_on_[i]: the particle touched a wall last step, so its wall springs may need a reset
    if (wall_on_[i] || x[i] < r || x[i] > W - r || y[i] < r || y[i] > H - r) {
      wall(0, r - x[i], -1.0, 0.0);
      wall(1, x[i] + r - W, 1.0, 0.0);
      wall(2, r - y[i], 0.0, -1.0);
      wall(3, y[i] + r - H, 0.0, 1.0);
      wall_on_[i] = (x[i] < r) | (x[i] > W - r) | (y[i] < r) | (y[i] > H - r);
    }
    // Symplectic Euler exactly as MFIX: v += dt (F/m + g); x += dt v; omega += dt T/I  (5-5..5-7)
    vx[i] += dt * (fxi * inv_mass_[i]);
    vy[i] += dt * (fyi * inv_mass_[i] - g);
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    om[i] += dt * (tqi * inv_inertia_[i]);
    // One test for all five (a sum of finite numbers of DEM size is finite; NaN and inf propagate).
    if (!std::isfinite(x[i] + y[i] + om[i] + vx[i] + vy[i])) fail("non-finite state", i);
    const double ddx = x[i] - x_ref_[i], ddy = y[i] - y_ref_[i];
    d2_max = std::max(d2_max, ddx * ddx + ddy * ddy);
  }
  max_displacement2_ = std::max(max_displacement2_, d2_max);
}

void Dem::step(double dt) {
  if (!(dt > 0.0 && dt <= max_dt_))
    throw core::ParameterError("dt", core::format_value(dt),
                               "(0, " + core::format_value(max_dt_) + "] (the stability limit)");
  if (max_displacement2_ >= rebuild_distance2_) build_neighbours();
  pair_forces(dt);
  walls_and_integrate(dt);
  time_ += dt;
  ++steps_;
}

double Dem::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * (p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]) + p_.inertia[i] * p_.omega[i] * p_.omega[i]);
  return e;
}

double Dem::potential_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e += p_.mass[i] * params_.gravity * p_.y[i];
  return e;
}

double Dem::spring_energy() const {
  const double kn = params_.contact.kn;
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t k = pair_start_[i]; k < pair_start_[i + 1]; ++k) {
      if (!pair_on_[k]) continue;
      const std::uint32_t j = pair_j_[k];
      const double d = std::hypot(p_.x[j] - p_.x[i], p_.y[j] - p_.y[i]);
      const double delta = std::max(0.0, p_.radius[i] + p_.radius[j] - d);
      e += 0.5 * kn * delta * delta + 0.5 * kt_ * pair_xi_[k] * pair_xi_[k];
    }
    const double r = p_.radius[i];
    const double deltas[4] = {r - p_.x[i], p_.x[i] + r - params_.box.width, r - p_.y[i],
                              p_.y[i] + r - params_.box.height};
    for (int w = 0; w < 4; ++w)
      if (deltas[w] > 0.0) e += 0.5 * kn * deltas[w] * deltas[w] + 0.5 * kt_ * wall_xi_[w][i] * wall_xi_[w][i];
  }
  return e;
}

long Dem::contacts() const { return static_cast<long>(std::count(pair_on_.begin(), pair_on_.end(), 1)); }

long Dem::wall_contacts() const {
  long count = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double r = p_.radius[i];
    count += (p_.x[i] < r) + (p_.x[i] + r > params_.box.width) + (p_.y[i] < r) + (p_.y[i] + r > params_.box.height);
  }
  return count;
}

void Dem::save(std::ostream& out) const {
  out.write(magic, sizeof magic);
  put_vec(out, fingerprint(params_));
  const std::uint64_t n = p_.size();
  put(out, n);
  put(out, time_);
  put(out, steps_);
  put(out, max_displacement2_);
  put(out, stats_.impacts);
  put(out, stats_.sum_restitution);
  put(out, stats_.sum_normal_velocity);
  for (const auto* v : {&p_.x, &p_.y, &p_.vx, &p_.vy, &p_.omega, &p_.radius, &p_.mass, &p_.inertia, &p_.efx, &p_.efy})
    put_vec(out, *v);
  for (const auto& w : wall_xi_) put_vec(out, w);
  put_vec(out, wall_on_);
  put_vec(out, x_ref_);
  put_vec(out, y_ref_);
  put_vec(out, pair_start_);
  put_vec(out, pair_j_);
  put_vec(out, pair_xi_);
  put_vec(out, pair_eta_);
  put_vec(out, pair_vn_);
  put_vec(out, pair_on_);
  if (!out) throw core::SolverError("DEM state: write failed");
}

void Dem::load(std::istream& in) {
  char m[sizeof magic];
  in.read(m, sizeof m);
  if (!in || std::memcmp(m, magic, sizeof m) != 0) throw core::InputError("DEM state: not a wetparticles DEM save");
  const std::vector<double> f = fingerprint(params_);
  std::vector<double> saved;
  get_vec(in, saved, f.size());
  if (std::memcmp(saved.data(), f.data(), f.size() * sizeof(double)) != 0)
    throw core::InputError("DEM state: saved with different contact, box or gravity parameters");
  const auto n = get<std::uint64_t>(in);
  Dem d = *this;
  d.time_ = get<double>(in);
  d.steps_ = get<long>(in);
  d.max_displacement2_ = get<double>(in);
  d.stats_.impacts = get<long>(in);
  d.stats_.sum_restitution = get<double>(in);
  d.stats_.sum_normal_velocity = get<double>(in);
  for (auto* v : {&d.p_.x, &d.p_.y, &d.p_.vx, &d.p_.vy, &d.p_.omega, &d.p_.radius, &d.p_.mass, &d.p_.inertia,
                  &d.p_.efx, &d.p_.efy})
    get_vec(in, *v, n);
  for (auto& w : d.wall_xi_) get_vec(in, w, n);
  get_vec(in, d.wall_on_, n);
  get_vec(in, d.x_ref_, n);
  get_vec(in, d.y_ref_, n);
  get_vec(in, d.pair_start_, n + 1);
  const std::uint64_t pairs = d.pair_start_.back();
  get_vec(in, d.pair_j_, pairs);
  get_vec(in, d.pair_xi_, pairs);
  get_vec(in, d.pair_eta_, pairs);
  get_vec(in, d.pair_vn_, pairs);
  get_vec(in, d.pair_on_, pairs);
  for (std::uint64_t i = 0; i < n; ++i)
    if (d.pair_start_[i] > d.pair_start_[i + 1]) throw core::InputError("DEM state: corrupt neighbour list");
  for (const auto j : d.pair_j_)
    if (j >= n) throw core::InputError("DEM state: corrupt neighbour list");
  validate(d.p_, d.params_.box, false);
  d.derive();
  *this = std::move(d);
}

}  // namespace wp::bed
