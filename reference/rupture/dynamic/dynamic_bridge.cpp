#include "rupture/dynamic/dynamic_bridge.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "rupture/dynamic/mapped_grid.hpp"
#include "rupture/dynamic/reused_lu.hpp"

namespace wp::rupture::dynamic {

using core::pi;
using Field = std::vector<double>;

namespace thesis {
double water_ohnesorge() { return 1.002e-3 / std::sqrt(998.2 * 0.0728 * 1e-3); }
double water_weber(double ca) { return ca * ca / (water_ohnesorge() * water_ohnesorge()); }
double water_bond() { return 998.2 * 9.81 * 1e-6 / 0.0728; }
}  // namespace thesis

GridParams grid_preset(GridLevel level) {
  GridParams g;
  const int nr = level == GridLevel::coarse ? 48 : level == GridLevel::medium ? 72 : 108;  // ratio 1.5
  g.nr = nr;
  g.nz = 2 * nr / 3;
  return g;
}

void validate(const FlowParams& f) {
  core::require_range("ca", f.ca, 1e-8, 1e3);
  core::require_range("we", f.we, 1e-10, 1e4);
  core::require_range("bond", f.bond, -10.0, 10.0);
  core::require_range("density_ratio", f.density_ratio, 1e-6, 1.0);
  core::require_range("viscosity_ratio", f.viscosity_ratio, 1e-6, 1.0);
  core::require_range("speed", f.speed, 0.0, 10.0);
  core::require_range("diffusion_length", f.diffusion_length, 1e-6, 1.0);
  core::require_range("slip_length", f.slip_length, 0.0, 1.0);
}

double mobility(const FlowParams& f, const GridParams& g, double eps) {
  core::require_range("eps", eps, 1e-12, 1e3);
  const double m = f.diffusion_length * f.diffusion_length / f.ca;
  const bool layer = g.mobility_weight != MobilityWeight::constant;
  return layer && g.mobility_scaling == MobilityScaling::sharp_limit ? m * kMobilityReferenceWidth / eps : m;
}

namespace {

void validate(const Wall& w, const std::string& name) {
  core::require_range(name + ".contact_angle", w.contact_angle, 1e-6, pi - 1e-6);
}

void validate(const FlowCase& c) {
  validate(c.lower, "lower");
  validate(c.upper, "upper");
  core::require_range("gap", c.gap, 1e-3, 10.0);
  validate(c.flow);
  const auto& g = c.grid;
  core::require_range("nr", g.nr, 8, 2048);
  core::require_range("nz", g.nz, 8, 2048);
  const bool spheres = c.lower.kind == WallKind::sphere || c.upper.kind == WallKind::sphere;
  core::require_range("r_out", g.r_out, 1e-3, spheres ? 0.99 : 100.0);
  core::require_range("cahn", g.cahn, 0.5, kMaxCahn);
  core::require_range("cfl", g.cfl, 1e-3, 1.0);
  if (!c.liquid) throw core::InputError("liquid: the initial interface (a LiquidDistance) is required");
}

double clip(double phi) { return std::clamp(phi, -1.0, 1.0); }
constexpr double kSharpClip = 0.999999;  // |phi| cap before atanh in the sharp fraction
constexpr int kWettingNewtonSteps = 20;  // at most, per wall and ghost fill (fill_wall_ghosts)
constexpr double kWettingTolerance = 1e-12;  // on the ghosts' change: Newton's, quadratic, reaches it in a few steps
constexpr double kWettingStiffness = 0.75;   // the largest beta C: above the 30/30 bridges' 0.71 at 1.5 dr, below 1

}  // namespace

struct DynamicBridge::Impl {
  FlowCase c;
  MappedGrid g;
  double eps, lambda, mobility, time = 0.0, dt_last = 0.0, target_volume = 0.0;
  long steps = 0;
  Field phi, mu, ur, uz, p, rho, visc, work;
  Field phi_back;              // phi one step back (after its volume constraint): the concave part's extrapolation
  std::vector<double> Ur, Uz;  // volume fluxes through r-faces and z-faces (per radian)
  ReusedLU pressure_lu, ch_lu, visc_lu;

  explicit Impl(FlowCase fc)
      : c(std::move(fc)), g(c.lower, c.upper, c.grid.nr, c.grid.nz, c.grid.r_out) {
    eps = c.grid.cahn * g.dr();
    lambda = 3.0 * eps / (2.0 * std::sqrt(2.0));  // sigma = 2 sqrt(2) lambda / (3 eps) = 1
    mobility = dynamic::mobility(c.flow, c.grid, eps);
    const auto n = static_cast<std::size_t>(g.size());
    for (Field* f : {&phi, &mu, &ur, &uz, &p, &rho, &visc, &work}) f->assign(n, 0.0);
    Ur.assign(static_cast<std::size_t>((g.nr() + 1) * g.nz()), 0.0);
    Uz.assign(static_cast<std::size_t>(g.nr() * (g.nz() + 1)), 0.0);
    place(c.gap);
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        phi[k] = std::tanh(c.liquid(g.rc()[k], g.zc()[k]) / (std::sqrt(2.0) * eps));
      }
    target_volume = sharp_volume_and_slope().first;
    set_walls_on_fluxes();
    make_solenoidal();
    chemical_potential();
    update_properties();
  }

  // The initial face fluxes: the potential flow that carries the wall motion (div U = 0), so the
  // first step already conserves the liquid.
  void make_solenoidal() {
    const int nr = g.nr(), nz = g.nz();
    Eigen::VectorXd b(nr * nz);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) b(j * nr + i) = Ur_at(i + 1, j) - Ur_at(i, j) + Uz_at(i, j + 1) - Uz_at(i, j);
    solve_pressure(b, Weight::none);
    fill_ghosts(p, Kind::pressure);
    subtract_gradient(p, 1.0, false);
    std::fill(p.begin(), p.end(), 0.0);  // that was a potential, not the pressure
  }

  // U_f -= k w_f grad(q) . S on every non-wall face (w_f = 1 / rho_f if `per_density`).
  void subtract_gradient(const Field& q, double k, bool per_density) {
    auto w = [&](std::size_t P, std::size_t N) { return per_density ? 2.0 / (rho[P] + rho[N]) : 1.0; };
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 1; i <= g.nr(); ++i)
        Ur_at(i, j) -= k * w(idx(i - 1, j), idx(i, j)) * g.grad_rface(q, i, j).r * g.sr(i, j).r;
    for (int j = 1; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) {
        const Vec2 gq = g.grad_zface(q, i, j), S = g.sz(i, j);
        Uz_at(i, j) -= k * w(idx(i, j - 1), idx(i, j)) * (gq.r * S.r + gq.z * S.z);
      }
  }

  std::size_t idx(int i, int j) const { return static_cast<std::size_t>(g.id(i, j)); }
  double w_lower() const { return -0.5 * c.flow.speed; }
  double w_upper() const { return 0.5 * c.flow.speed; }
  void place(double gap) { g.place(gap, w_lower(), w_upper()); }
  double& Ur_at(int i, int j) { return Ur[static_cast<std::size_t>(j * (g.nr() + 1) + i)]; }
  double& Uz_at(int i, int j) { return Uz[static_cast<std::size_t>(j * g.nr() + i)]; }

  // ---- boundary values (ghost cells) ----
  enum class Kind { scalar, pressure };
  void fill_ghosts(Field& f, Kind kind) const {
    const int nr = g.nr(), nz = g.nz();
    for (int i = 0; i < nr; ++i) {
      f[idx(i, -1)] = f[idx(i, 0)];
      f[idx(i, nz)] = f[idx(i, nz - 1)];
    }
    for (int j = -1; j <= nz; ++j) {
      f[idx(-1, j)] = f[idx(0, j)];
      f[idx(nr, j)] = kind == Kind::pressure ? -f[idx(nr - 1, j)] : f[idx(nr - 1, j)];  // p = 0 at the outlet
    }
  }

  // Velocity: on spheres and plates impermeable and moving with the wall, with Navier slip
  // u_t = l_s du_t/dn relative to it (l_s = 0: no slip); free slip on symmetry planes; u_r odd
  // about the axis; zero normal gradient at the outlet. `still_walls`: as if the walls did not move
  // (the linear part of the condition).
  void fill_velocity_ghosts(Field& vr, Field& vz, bool still_walls = false) const {
    const int nr = g.nr(), nz = g.nz();
    for (int side = 0; side < 2; ++side) {
      const Wall& w = side == 0 ? c.lower : c.upper;
      const int jg = side == 0 ? -1 : nz, jf = side == 0 ? 0 : nz - 1;
      const double ww = still_walls ? 0.0 : side == 0 ? w_lower() : w_upper();
      const bool mirror = w.kind == WallKind::symmetry;
      const double ls = c.flow.slip_length;
      for (int i = 0; i < nr; ++i) {
        const Vec2 S = g.sz(i, side == 0 ? 0 : nz);
        const double len = std::hypot(S.r, S.z), n_r = S.r / len, n_z = S.z / len;
        const double h = std::abs(g.zc()[idx(i, jf)] - g.zc()[idx(i, jg)]) * std::abs(n_z);
        const double dr_ = vr[idx(i, jf)], dz = vz[idx(i, jf)] - ww;     // relative to the wall
        const double un = dr_ * n_r + dz * n_z, ut = dr_ * n_z - dz * n_r;  // t = (n_z, -n_r)
        const double ut_g = mirror ? ut : ut * (2.0 * ls - h) / (2.0 * ls + h);
        vr[idx(i, jg)] = -un * n_r + ut_g * n_z;
        vz[idx(i, jg)] = ww - un * n_z - ut_g * n_r;
      }
    }
    for (int j = -1; j <= nz; ++j) {
      vr[idx(-1, j)] = -vr[idx(0, j)];
      vz[idx(-1, j)] = vz[idx(0, j)];
      vr[idx(nr, j)] = vr[idx(nr - 1, j)];
      vz[idx(nr, j)] = vz[idx(nr - 1, j)];
    }
  }

  // Phase field: the wetting condition n . grad phi = -cos(theta) (1 - phi_f^2) / (sqrt(2) eps) (n into the
  // fluid) sets the wall ghosts; symmetry planes are theta = 90 deg. phi_f is the wall face's phi, the mean of the
  // wall row's and the ghost's (nearer the wall row where the cells are too tall: fill_wall_ghosts). (The wall row's
  // phi alone, half a cell off the wall, as up to 3bd73f5, was a first-order error in dz / eps that grows with
  // cos(theta): a held 30/30 bridge at eps = 0.05 R on 36 columns had P = 1.053 / 1.035 / 1.022 / 1.016 on 16 / 24 / 36
  // / 48 rows, and its fixed-width grid series diverged.) n . grad phi is the wall face's gradient as the fluxes take
  // it (grad_zface: its along-row difference is the mean of the wall row's and the ghost row's), so on a sloped wall
  // (n_r != 0) each ghost depends on its neighbours': a tridiagonal system along the row. (Taking the wall row's
  // difference alone, as before 3293d29, applied a different angle than asked; on a plate the two are the same.)
  void fill_phi_ghosts() {
    const int nr = g.nr(), nz = g.nz();
    for (int j = 0; j < nz; ++j) {
      phi[idx(-1, j)] = phi[idx(0, j)];
      phi[idx(nr, j)] = phi[idx(nr - 1, j)];
    }
    for (int side = 0; side < 2; ++side) fill_wall_ghosts(side);
    for (int j : {-1, nz}) {
      phi[idx(-1, j)] = phi[idx(0, j)];
      phi[idx(nr, j)] = phi[idx(nr - 1, j)];
    }
  }

  static std::string wall_name(int side) { return side == 0 ? "lower wall" : "upper wall"; }

  // One wall's ghost row. phi_f depends on the ghosts, so the row is solved by Newton steps from its last
  // values: row i reads ghost_i + k (ghost_{i+1} - ghost_{i-1}) = F_i(ghost_i), F_i' = -beta C_i phi_f with
  // C_i = cos(theta) z_eta / ((n_z - n_r z_xi / dr) sqrt(2) eps) and phi_f = phi_w + beta (ghost - phi_w) / 2.
  // With beta C_i < 1 the root is unique. The face itself (beta = 1) is kept where C_i <= kWettingStiffness,
  // the wall cells resolving the interface (the 30/30 bridges reach 0.71 at 1.5 dr); taller cells take phi_f
  // nearer the wall row (beta C_i = kWettingStiffness), where at beta C_i >= 1 the gas (or liquid) beside the wall
  // had no root near its bulk value and the fixed-point sweeps of 96c6979 did not converge (a run at eps = dr blew
  // up). (Their clamp of phi_f to [-1, 1] also put a kink in F_i that Newton cycled across.)
  void fill_wall_ghosts(int side) {
    const int nr = g.nr(), nz = g.nz();
    const Wall& w = side == 0 ? c.lower : c.upper;
    const int jf = side == 0 ? 0 : nz - 1, jg = side == 0 ? -1 : nz, jface = side == 0 ? 0 : nz;
    const double cos_t = w.kind == WallKind::symmetry ? 0.0 : std::cos(w.contact_angle);
    const double sgn = side == 0 ? 1.0 : -1.0;  // the fluid lies along +j (lower wall) or -j (upper)
    // the row's geometry, fixed over the Newton steps: f_eta = (want - t) b across the face, the coupling k and C
    struct Row {
      double b, k, C, beta, t;
    };
    std::vector<Row> rows(static_cast<std::size_t>(nr));
    for (int i = 0; i < nr; ++i) {
      const Vec2 S = g.sz(i, jface);
      const double len = std::hypot(S.r, S.z), nr_ = S.r / len, nz_ = S.z / len;
      auto row_mean = [&](const Field& f, int di) { return 0.5 * (f[idx(i + di, jf)] + f[idx(i + di, jg)]); };
      const double z_xi = 0.5 * (row_mean(g.zc(), 1) - row_mean(g.zc(), -1));
      const double z_eta = g.zc()[idx(i, side == 0 ? 0 : nz)] - g.zc()[idx(i, side == 0 ? -1 : nz - 1)];
      // +j derivative = n_r (f_xi - f_eta z_xi / z_eta) / dr + n_z f_eta / z_eta, f_eta = phi(j) - phi(j - 1)
      // across the face, f_xi = (wall row + ghost row) / 4 differenced over i +- 1
      const double f_xi_wall = 0.25 * (phi[idx(i + 1, jf)] - phi[idx(i - 1, jf)]);
      const double b = z_eta / (nz_ - nr_ * z_xi / g.dr()), C = cos_t * b / (std::sqrt(2.0) * eps);
      const double beta = std::abs(C) > kWettingStiffness ? kWettingStiffness / std::abs(C) : 1.0;
      rows[static_cast<std::size_t>(i)] = {b, -sgn * nr_ / (4.0 * g.dr()) * b, C, beta, nr_ * f_xi_wall / g.dr()};
    }
    std::vector<double> lo(static_cast<std::size_t>(nr)), up(lo.size()), rhs(lo.size());
    for (int step = 0;; ++step) {
      for (int i = 0; i < nr; ++i) {
        const Row& q = rows[static_cast<std::size_t>(i)];
        const double pw = phi[idx(i, jf)], ghost = phi[idx(i, jg)], pf = pw + 0.5 * q.beta * (ghost - pw);
        // 1 - phi_f^2, continued beyond |phi_f| = 1 by its tangent (so that F_i stays monotone), and its derivative
        const double wf = std::abs(pf) <= 1.0 ? 1.0 - pf * pf : -2.0 * (std::abs(pf) - 1.0);
        const double dw = std::abs(pf) <= 1.0 ? -2.0 * pf : -2.0 * std::copysign(1.0, pf);
        const double want = sgn * -cos_t * wf / (std::sqrt(2.0) * eps);  // the +j derivative
        const double f_eta = (want - q.t) * q.b;
        const double slope = 0.5 * q.beta * q.C * dw, diag = 1.0 - slope;  // F_i' and the Jacobian's diagonal
        // the Newton step, row i divided by diag: ghost_i + (k / diag) (ghost_{i+1} - ghost_{i-1}) = rhs_i
        rhs[static_cast<std::size_t>(i)] = ((side == 0 ? pw - f_eta : pw + f_eta) - slope * ghost) / diag;
        lo[static_cast<std::size_t>(i)] = -q.k / diag, up[static_cast<std::size_t>(i)] = q.k / diag;
      }
      solve_ghost_row(lo, up, rhs);
      double change = 0.0;
      for (int i = 0; i < nr; ++i) {
        change = std::max(change, std::abs(rhs[static_cast<std::size_t>(i)] - phi[idx(i, jg)]));
        phi[idx(i, jg)] = rhs[static_cast<std::size_t>(i)];
      }
      if (change < kWettingTolerance || cos_t == 0.0) return;
      if (step == kWettingNewtonSteps)
        throw core::SolverError("dynamic bridge: the wetting condition on the " + wall_name(side) +
                                " did not converge in " + std::to_string(kWettingNewtonSteps) + " Newton steps (t = " +
                                core::format_value(time) + ", last change " + core::format_value(change) + ")");
    }
  }

  // x_i + lo_i x_{i-1} + up_i x_{i+1} = d_i with x_{-1} = x_0, x_n = x_{n-1} (Thomas, no pivoting: the rows have
  // lo_i = -up_i, so an interior pivot is 1 + up_i up_{i-1} / pivot_{i-1}, at least 1 where the up_i share a sign).
  // x is returned in d. Without coupling (a plate, a mirror) x = d exactly.
  static void solve_ghost_row(const std::vector<double>& lo, const std::vector<double>& up, std::vector<double>& d) {
    const std::size_t n = d.size();
    std::vector<double> diag(n, 1.0), upper = up;
    diag[0] += lo[0];
    diag[n - 1] += up[n - 1];
    upper[n - 1] = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
      const double m = lo[i] / diag[i - 1];
      diag[i] -= m * upper[i - 1];
      d[i] -= m * d[i - 1];
    }
    d[n - 1] /= diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) d[i] = (d[i] - upper[i] * d[i + 1]) / diag[i];
  }

  // ---- finite-volume operators ----
  // Sum over the faces of each interior cell of grad(f) . S (outward), without the wall faces
  // when `walls` is false. The result is stored per interior cell in `out`.
  // Face weights: the mobility's (see MobilityWeight) or 1 / rho_f (the pressure equation).
  enum class Weight { none, degenerate, degenerate_squared, inverse_density };
  Weight mobility_weight() const {
    switch (c.grid.mobility_weight) {
      case MobilityWeight::constant: return Weight::none;
      case MobilityWeight::degenerate: return Weight::degenerate;
      case MobilityWeight::degenerate_squared: return Weight::degenerate_squared;
    }
    return Weight::none;
  }

  void face_laplacian(const Field& f, Field& out, bool walls, bool outlet, Weight wt = Weight::none) const {
    const int nr = g.nr(), nz = g.nz();
    std::fill(out.begin(), out.end(), 0.0);
    auto weight = [&](std::size_t P, std::size_t N) {
      if (wt == Weight::inverse_density) return 2.0 / (rho[P] + rho[N]);
      if (wt == Weight::none) return 1.0;
      const double a = clip(phi[P]), b = clip(phi[N]), w = (1.0 - a * a) * (1.0 - b * b);
      return wt == Weight::degenerate ? w : w * w;
    };
    for (int j = 0; j < nz; ++j)
      for (int i = 1; i <= nr; ++i) {
        if (i == nr && !outlet) continue;
        const Vec2 gr = g.grad_rface(f, i, j);
        const double flux = gr.r * g.sr(i, j).r * weight(idx(i - 1, j), idx(i, j));
        out[idx(i - 1, j)] += flux;
        if (i < nr) out[idx(i, j)] -= flux;
      }
    for (int j = 0; j <= nz; ++j) {
      if ((j == 0 || j == nz) && !walls) continue;
      for (int i = 0; i < nr; ++i) {
        const Vec2 gz = g.grad_zface(f, i, j);
        const Vec2 S = g.sz(i, j);
        const double flux = (gz.r * S.r + gz.z * S.z) * weight(idx(i, j - 1), idx(i, j));
        if (j > 0) out[idx(i, j - 1)] += flux;
        if (j < nz) out[idx(i, j)] -= flux;
      }
    }
  }

  // mu_c = lambda ((phi^3 - phi) / eps^2 - lap phi)  (Cahn-Hilliard chemical potential, sigma = 1)
  void chemical_potential() {
    fill_phi_ghosts();
    face_laplacian(phi, work, true, true);
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        const double ph = phi[k];
        mu[k] = lambda * ((ph * ph * ph - ph) / (eps * eps) - work[k] / g.volume()[k]);
      }
    fill_ghosts(mu, Kind::scalar);
  }

  void update_properties() {
    const double rr = c.flow.density_ratio, mr = c.flow.viscosity_ratio;
    for (std::size_t k = 0; k < phi.size(); ++k) {
      const double s = 0.5 * (1.0 + clip(phi[k]));
      rho[k] = rr + s * (1.0 - rr);
      visc[k] = mr + s * (1.0 - mr);
    }
  }

  void set_walls_on_fluxes() {
    for (int i = 0; i < g.nr(); ++i) {
      Uz_at(i, 0) = w_lower() * g.sz(i, 0).z;
      Uz_at(i, g.nz()) = w_upper() * g.sz(i, g.nz()).z;
    }
  }

  // Face value along the grid line (uu, u, d: far upwind, upwind, downwind cell values): upwind with
  // van Leer's limiter, or central (PhaseAdvection).
  static double face_value(double uu, double u, double d, bool central) {
    if (central) return 0.5 * (u + d);
    const double du = d - u, dl = u - uu;
    if (du * dl <= 0.0) return u;
    const double r = dl / du;
    return u + 0.5 * du * (2.0 * r / (1.0 + r));
  }

  // Advective fluxes (U - G) f_face of a cell field through every face, accumulated as
  // out[cell] += sum over faces of outward flux times (f_face - f_cell * subtract). Gas entering
  // at the outlet carries `inflow` (else the ghost value).
  void advect(const Field& f, Field& out, bool subtract, std::optional<double> inflow, bool central = false) const {
    const int nr = g.nr(), nz = g.nz();
    std::fill(out.begin(), out.end(), 0.0);
    auto add = [&](std::size_t P, std::size_t N, bool hasN, double F, double fface) {
      out[P] += F * (fface - (subtract ? f[P] : 0.0));
      if (hasN) out[N] -= F * (fface - (subtract ? f[N] : 0.0));
    };
    for (int j = 0; j < nz; ++j)
      for (int i = 1; i <= nr; ++i) {
        const double F = Ur[static_cast<std::size_t>(j * (nr + 1) + i)];
        if (F == 0.0) continue;
        // the outlet face: upwind from the last cell, or the inflow value (or its ghost)
        const double ff = i == nr   ? (F > 0.0 ? f[idx(nr - 1, j)] : inflow.value_or(f[idx(nr, j)]))
                          : F > 0.0 ? face_value(f[idx(i - 2, j)], f[idx(i - 1, j)], f[idx(i, j)], central)
                                    : face_value(f[idx(i + 1, j)], f[idx(i, j)], f[idx(i - 1, j)], central);
        add(idx(i - 1, j), idx(i, j), i < nr, F, ff);
      }
    for (int j = 1; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const double F = Uz[static_cast<std::size_t>(j * nr + i)] - g.grid_flux(i, j);
        if (F == 0.0) continue;
        const double ff = F > 0.0 ? face_value(f[idx(i, j - 2)], f[idx(i, j - 1)], f[idx(i, j)], central)
                                  : face_value(f[idx(i, j + 1)], f[idx(i, j)], f[idx(i, j - 1)], central);
        add(idx(i, j - 1), idx(i, j), true, F, ff);
      }
  }

  // ---- time step ----
  double stable_dt() const {
    const auto& f = c.flow;
    const double h = g.min_spacing();
    double umax = 0.0;
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) umax = std::max(umax, std::hypot(ur[idx(i, j)], uz[idx(i, j)]));
    umax = std::max(umax, 0.5 * f.speed);
    const double rho_avg = 0.5 * (1.0 + f.density_ratio);
    const double nu_max = f.ca / f.we * std::max(1.0, f.viscosity_ratio / f.density_ratio);
    double dt = std::sqrt(f.we * rho_avg * h * h * h / (2.0 * pi));     // capillary waves (Brackbill et al.)
    if (c.grid.viscous == ViscousScheme::explicit_euler) dt = std::min(dt, h * h / (4.0 * nu_max));  // explicit viscosity
    if (umax > 0.0) dt = std::min(dt, h / umax);
    return c.grid.cfl * dt;
  }

  void step(double t_max) {
    const double dt = std::min(stable_dt(), t_max - time);
    if (!(dt > 0.0)) throw core::SolverError("dynamic bridge: no time left to step (t = " + core::format_value(time) + ")");
    // explicit parts on the old grid: advection of phi, the wetting part of lap phi, momentum
    fill_phi_ghosts();
    Field adv(phi.size()), wet(phi.size()), plain(phi.size());
    advect(phi, adv, false, -1.0, c.grid.phase_advection == PhaseAdvection::central);
    face_laplacian(phi, wet, true, true);
    Field copy = phi;
    fill_ghosts(copy, Kind::scalar);
    face_laplacian(copy, plain, true, true);
    for (std::size_t k = 0; k < wet.size(); ++k) wet[k] -= plain[k];
    Field vr = ur, vz = uz;
    momentum_predictor(dt, vr, vz);
    const Field vol_old = g.volume();
    time += dt;
    place(c.gap + c.flow.speed * time);
    Field phi_now = phi;
    cahn_hilliard(dt, vol_old, adv, wet);
    if (c.grid.volume == VolumeConstraint::interface_shift) hold_sharp_volume();
    phi_back = std::move(phi_now);
    update_properties();
    project(dt, vr, vz);
    dt_last = dt;
    ++steps;
    check_finite();
  }

  // Linearly implicit Cahn-Hilliard step, on the new grid:
  //   V' phi' - dt M sum w_f grad(mu') . S = V phi - dt sum (U - G) phi_f          (conservative ALE)
  //   mu' = lambda [(f'(phi) + s (phi' - phi) + (f''(phi) - s) (phi - phi_b) dt / dt_b) / eps^2 - lap phi']
  // with f'(phi) = phi^3 - phi, s = max(f''(phi), 0) and phi_b the phi of one step back (dt_b before):
  // f' linearized implicitly where the double well is convex, and where it is concave its linearization
  // extrapolated from the last step, so that the error of f'(phi') is (f'' - s)(phi' - 2 phi + phi_b),
  // O(dt^2). Left explicit (f'(phi) alone) the concave part is an O(dt / eps^2) interfacial drag: 1.57 x
  // Lamb's damping of a drop on n = 32 at cfl 0.25, and S* +1.8 % at Ca = 0.01 on 32 x 21;
  // fully implicit (s = f'') the step is not robust. The wetting part of lap phi (`wet`) is explicit;
  // the face weights w_f from the old phi.
  // The phi rows are solved divided by V': left times V' (cells of 1e-4..1e-6 R^3), their residual sat
  // under the tolerance set by the O(1) mu rows, and a small update (near equilibrium) went unapplied.
  void cahn_hilliard(double dt, const Field& vol_old, const Field& adv, const Field& wet) {
    const int nr = g.nr(), nz = g.nz(), N = nr * nz;
    const double e2 = eps * eps;
    const auto lap_mu = probe([&](Field& x, Field& y) {
      fill_ghosts(x, Kind::scalar);
      face_laplacian(x, y, false, false, mobility_weight());
    });
    const auto lap_phi = probe([&](Field& x, Field& y) {
      fill_ghosts(x, Kind::scalar);
      face_laplacian(x, y, true, true);
    });
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(2 * (lap_mu.size() + lap_phi.size()) + 4 * static_cast<std::size_t>(N));
    // unknowns interleaved (phi_k, mu_k) at 2k, 2k + 1: the matrix is banded
    Eigen::VectorXd b(2 * N);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const int row = j * nr + i;
        const auto k = idx(i, j);
        const double V = g.volume()[k], ph = phi[k], f2 = 3.0 * ph * ph - 1.0, s = std::max(f2, 0.0);
        const double back = phi_back.empty() ? 0.0 : (ph - phi_back[k]) * dt / dt_last;  // first step: explicit
        t.emplace_back(2 * row, 2 * row, 1.0);
        t.emplace_back(2 * row + 1, 2 * row + 1, 1.0);
        t.emplace_back(2 * row + 1, 2 * row, -lambda * s / e2);
        b(2 * row) = (vol_old[k] * ph - dt * adv[k]) / V;
        b(2 * row + 1) = lambda / e2 * (ph * ph * ph - ph - s * ph + (f2 - s) * back) - lambda * wet[k] / V;
      }
    auto volume_of_row = [&](int row) { return g.volume()[idx(row % nr, row / nr)]; };
    for (const auto& e : lap_mu)
      t.emplace_back(2 * e.row(), 2 * e.col() + 1, -dt * mobility * e.value() / volume_of_row(e.row()));
    for (const auto& e : lap_phi)
      t.emplace_back(2 * e.row() + 1, 2 * e.col(), lambda * e.value() / volume_of_row(e.row()));
    Eigen::SparseMatrix<double> A(2 * N, 2 * N);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::VectorXd x(2 * N);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) x(2 * (j * nr + i)) = phi[idx(i, j)], x(2 * (j * nr + i) + 1) = mu[idx(i, j)];
    ch_lu.solve(A, b, x, 1e-12);  // tight: the global sum of the phi rows is the conserved liquid
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        phi[idx(i, j)] = x(2 * (j * nr + i));
        mu[idx(i, j)] = x(2 * (j * nr + i) + 1);
      }
    fill_ghosts(mu, Kind::scalar);
  }

  // The sharp volume (/ R^3) and its derivative d/d delta under phi += delta (1 - phi^2).
  std::pair<double, double> sharp_volume_and_slope() const {
    double v = 0.0, slope = 0.0;
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        const double f = sharp_fraction(k), V = 2.0 * pi * g.volume()[k];
        v += V * f;
        if (f > 0.0 && f < 1.0 && std::abs(phi[k]) < kSharpClip) slope += V * std::sqrt(2.0) * eps / std::sqrt(g.area()[k]);
      }
    return {v, slope};
  }

  // VolumeConstraint::interface_shift: Newton steps on delta (delta ~ 1e-5 per time step) until the
  // sharp volume is the initial one to round-off, at most four (cells entering or leaving the
  // interface, as at pinch-off, change the slope; a remainder is taken up by the next time step).
  void hold_sharp_volume() {
    for (int it = 0; it < 4; ++it) {
      const auto [v, slope] = sharp_volume_and_slope();
      if (!(slope > 0.0) || std::abs(target_volume - v) <= 1e-13 * target_volume) return;  // no interface, or held
      const double delta = (target_volume - v) / slope;
      for (int j = 0; j < g.nz(); ++j)
        for (int i = 0; i < g.nr(); ++i) {
          const double ph = clip(phi[idx(i, j)]);
          phi[idx(i, j)] += delta * (1.0 - ph * ph);
        }
    }
  }

  // A linear cell operator y = F(x) with a 3 x 3 stencil, probed with 9 colourings into triplets
  // (row, column = j * nr + i). F fills the ghosts of x itself.
  template <typename Apply>
  std::vector<Eigen::Triplet<double>> probe(const Apply& apply) const {
    return probe_components(1, [&](std::vector<Field>& x, std::vector<Field>& y) { apply(x[0], y[0]); });
  }

  // The same for an operator on `comps` cell fields, unknowns interleaved: row = comps (j nr + i) + c.
  template <typename Apply>
  std::vector<Eigen::Triplet<double>> probe_components(int comps, const Apply& apply) const {
    const int nr = g.nr(), nz = g.nz();
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(static_cast<std::size_t>(9 * comps * comps * nr * nz));
    std::vector<Field> x(static_cast<std::size_t>(comps), Field(phi.size())), y = x;
    for (int cin = 0; cin < comps; ++cin)
      for (int ci = 0; ci < 3; ++ci)
        for (int cj = 0; cj < 3; ++cj) {
          for (auto& f : x) std::fill(f.begin(), f.end(), 0.0);
          for (int j = cj; j < nz; j += 3)
            for (int i = ci; i < nr; i += 3) x[static_cast<std::size_t>(cin)][idx(i, j)] = 1.0;
          apply(x, y);
          for (int cout = 0; cout < comps; ++cout)
            for (int j = 0; j < nz; ++j)
              for (int i = 0; i < nr; ++i) {
                const double v = y[static_cast<std::size_t>(cout)][idx(i, j)];  // zeros kept: the pattern is the same every step
                // the column: the cell of this colour in the 3 x 3 block around (i, j)
                const int qi = i - 1 + ((ci - (i - 1)) % 3 + 3) % 3, qj = j - 1 + ((cj - (j - 1)) % 3 + 3) % 3;
                if (qi < 0 || qi >= nr || qj < 0 || qj >= nz) continue;
                trip.emplace_back(comps * (j * nr + i) + cout, comps * (qj * nr + qi) + cin, v);
              }
        }
    return trip;
  }

  // u* = u^n + dt [-(u . grad) u + Ca / (We rho) div tau]  (non-conservative ALE form), with tau
  // of u^n (explicit Euler) or of u* (implicit Euler, solved coupled in u_r and u_z).
  void momentum_predictor(double dt, Field& vr, Field& vz) {
    fill_velocity_ghosts(ur, uz);
    Field ar(phi.size()), az(phi.size());
    advect(ur, ar, true, std::nullopt);
    advect(uz, az, true, std::nullopt);
    if (c.grid.viscous == ViscousScheme::implicit_euler) return implicit_viscous(dt, ar, az, vr, vz);
    Field tr(phi.size(), 0.0), tz(phi.size(), 0.0);
    viscous(ur, uz, tr, tz);
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        const double V = g.volume()[k], coef = viscous_coefficient(k);
        vr[k] = ur[k] + dt * (-ar[k] / V + coef * tr[k] / V);
        vz[k] = uz[k] + dt * (-az[k] / V + coef * tz[k] / V);
      }
  }

  double viscous_coefficient(std::size_t k) const { return c.flow.ca / (c.flow.we * rho[k]); }

  // V u* - dt Ca / (We rho) T(u*) = V u^n - dt (advection), T = sum over faces of tau . S less the
  // hoop stress. T is affine (the walls move): its linear part is probed, its constant part is T(0).
  void implicit_viscous(double dt, const Field& ar, const Field& az, Field& vr, Field& vz) {
    const int nr = g.nr(), nz = g.nz(), N = nr * nz;
    Field zr(phi.size(), 0.0), zz(phi.size(), 0.0), t0r(phi.size(), 0.0), t0z(phi.size(), 0.0);
    fill_velocity_ghosts(zr, zz);
    viscous(zr, zz, t0r, t0z);
    const auto lin = probe_components(2, [&](std::vector<Field>& x, std::vector<Field>& y) {
      fill_velocity_ghosts(x[0], x[1], true);
      std::fill(y[0].begin(), y[0].end(), 0.0);
      std::fill(y[1].begin(), y[1].end(), 0.0);
      viscous(x[0], x[1], y[0], y[1]);
    });
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(lin.size() + 2 * static_cast<std::size_t>(N));
    Eigen::VectorXd b(2 * N), x(2 * N);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const int row = j * nr + i;
        const auto k = idx(i, j);
        const double V = g.volume()[k], a = dt * viscous_coefficient(k);
        t.emplace_back(2 * row, 2 * row, V);
        t.emplace_back(2 * row + 1, 2 * row + 1, V);
        b(2 * row) = V * ur[k] - dt * ar[k] + a * t0r[k];
        b(2 * row + 1) = V * uz[k] - dt * az[k] + a * t0z[k];
        x(2 * row) = ur[k], x(2 * row + 1) = uz[k];
      }
    for (const auto& e : lin) {
      const int cell = e.row() / 2;
      t.emplace_back(e.row(), e.col(), -dt * viscous_coefficient(idx(cell % nr, cell / nr)) * e.value());
    }
    Eigen::SparseMatrix<double> A(2 * N, 2 * N);
    A.setFromTriplets(t.begin(), t.end());
    visc_lu.solve(A, b, x, 1e-12);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) vr[idx(i, j)] = x(2 * (j * nr + i)), vz[idx(i, j)] = x(2 * (j * nr + i) + 1);
  }

  // Sum over faces of tau . S with tau = mu (grad u + grad u^T), and the hoop stress -2 mu u_r / r
  // (axisymmetric (div tau)_r), per cell (times its volume).
  void viscous(const Field& vr, const Field& vz, Field& tr, Field& tz) const {
    const int nr = g.nr(), nz = g.nz();
    auto face = [&](const Vec2& gr, const Vec2& gz, double m, const Vec2& S, double& fr, double& fz) {
      const double trr = 2.0 * m * gr.r, tzz = 2.0 * m * gz.z, trz = m * (gr.z + gz.r);
      fr = trr * S.r + trz * S.z;
      fz = trz * S.r + tzz * S.z;
    };
    for (int j = 0; j < nz; ++j)
      for (int i = 1; i <= nr; ++i) {
        const auto P = idx(i - 1, j), N = idx(i, j);
        double fr, fz;
        face(g.grad_rface(vr, i, j), g.grad_rface(vz, i, j), 0.5 * (visc[P] + visc[N]), g.sr(i, j), fr, fz);
        tr[P] += fr, tz[P] += fz;
        if (i < nr) tr[N] -= fr, tz[N] -= fz;
      }
    for (int j = 0; j <= nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const auto P = idx(i, j - 1), N = idx(i, j);
        const bool wall = j == 0 || j == nz;  // on a mirror plane the ghosts give zero shear, the normal stress stays
        const double m = wall ? visc[j == 0 ? N : P] : 0.5 * (visc[P] + visc[N]);
        double fr, fz;
        face(g.grad_zface(vr, i, j), g.grad_zface(vz, i, j), m, g.sz(i, j), fr, fz);
        if (j > 0) tr[P] += fr, tz[P] += fz;
        if (j < nz) tr[N] -= fr, tz[N] -= fz;
      }
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const auto k = idx(i, j);
        tr[k] -= 2.0 * visc[k] * vr[k] / g.rc()[k] * g.area()[k];
      }
  }

  // ---- projection: div((dt / (We rho)) grad p) = div u*, on faces ----
  void project(double dt, Field& vr, Field& vz) {
    const auto& f = c.flow;
    const int nr = g.nr(), nz = g.nz();
    fill_ghosts(rho, Kind::scalar);
    fill_velocity_ghosts(vr, vz);
    fill_phi_ghosts();
    const double grav = f.bond / f.we, rho0 = f.density_ratio;
    // face accelerations a . S: capillary mu_c grad phi / (We rho) and gravity (less the gas's
    // hydrostatic part, which the outlet pressure carries)
    auto face_force = [&](std::size_t P, std::size_t N, const Vec2& gphi, const Vec2& S) {
      const double rf = 0.5 * (rho[P] + rho[N]), mf = 0.5 * (mu[P] + mu[N]);
      return mf * (gphi.r * S.r + gphi.z * S.z) / (f.we * rf) + grav * (1.0 - rho0 / rf) * S.z;
    };
    for (int j = 0; j < nz; ++j)
      for (int i = 1; i <= nr; ++i) {
        const auto P = idx(i - 1, j), N = idx(i, j);
        const Vec2 S = g.sr(i, j);
        Ur_at(i, j) = 0.5 * (vr[P] + vr[N]) * S.r + dt * face_force(P, N, g.grad_rface(phi, i, j), S);
      }
    for (int j = 1; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const auto P = idx(i, j - 1), N = idx(i, j);
        const Vec2 S = g.sz(i, j);
        Uz_at(i, j) = 0.5 * (vr[P] + vr[N]) * S.r + 0.5 * (vz[P] + vz[N]) * S.z +
                      dt * face_force(P, N, g.grad_zface(phi, i, j), S);
      }
    set_walls_on_fluxes();
    Eigen::VectorXd b(nr * nz);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i)
        b(j * nr + i) = (Ur_at(i + 1, j) - Ur_at(i, j) + Uz_at(i, j + 1) - Uz_at(i, j)) * f.we / dt;
    solve_pressure(b, Weight::inverse_density);
    fill_ghosts(p, Kind::pressure);
    subtract_gradient(p, dt / f.we, true);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        const auto q = idx(i, j);
        const Vec2 gphi = g.grad_cell(phi, i, j), gp = g.grad_cell(p, i, j);
        const double a = dt / (f.we * rho[q]);
        ur[q] = vr[q] + a * (mu[q] * gphi.r - gp.r);
        uz[q] = vz[q] + a * (mu[q] * gphi.z - gp.z) + dt * grav * (1.0 - rho0 / rho[q]);
      }
  }

  // The operator q -> sum over non-wall faces of w_f grad q . S (q = 0 at the outlet).
  Eigen::SparseMatrix<double> pressure_matrix(Weight wt) const {
    const int N = g.nr() * g.nz();
    const auto trip = probe([&](Field& x, Field& y) {
      fill_ghosts(x, Kind::pressure);
      face_laplacian(x, y, false, true, wt);
    });
    Eigen::SparseMatrix<double> A(N, N);
    A.setFromTriplets(trip.begin(), trip.end());
    return A;
  }

  // p: the solution of A p = b (the matrix changes with the density every step).
  void solve_pressure(const Eigen::VectorXd& b, Weight wt) {
    const int nr = g.nr(), nz = g.nz();
    Eigen::VectorXd x(nr * nz);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) x(j * nr + i) = p[idx(i, j)];
    if (wt == Weight::none) {
      ReusedLU once;
      once.solve(pressure_matrix(wt), b, x, 1e-12);
    } else {
      pressure_lu.solve(pressure_matrix(wt), b, x, 1e-10);
    }
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) p[idx(i, j)] = x(j * nr + i);
  }

  void check_finite() const {
    for (int j = 0; j < g.nz(); ++j)
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        if (!std::isfinite(phi[k]) || !std::isfinite(ur[k]) || !std::isfinite(uz[k]) || std::abs(ur[k]) > 1e8)
          throw core::SolverError("dynamic bridge: the solution blew up at step " + std::to_string(steps) +
                                  " (t = " + core::format_value(time) + ", cell " + std::to_string(i) + ", " +
                                  std::to_string(j) + ")");
      }
  }

  // ---- diagnostics ----
  // Along grid row j, the radius where phi first crosses zero going out from the axis (0 if the
  // axis cell is gas; r_out if the row is liquid throughout).
  double row_interface(int j) const {
    if (phi[idx(0, j)] <= 0.0) return 0.0;
    for (int i = 1; i < g.nr(); ++i) {
      const double a = phi[idx(i - 1, j)], b = phi[idx(i, j)];
      if (b <= 0.0) return g.rc()[idx(i - 1, j)] + g.dr() * a / (a - b);
    }
    return g.r_out();
  }

  // The neck: the smallest radius of phi = 0, from the parabola through the radii of the row where it is
  // smallest and its two neighbours (the rows sample the meridian dz apart; the smallest row alone
  // misses the minimum by up to r'' dz^2 / 8), and the axial position of that row's centre.
  std::pair<double, double> neck() const {
    int m = 0;
    double radius = row_interface(0);
    for (int j = 1; j < g.nz(); ++j)
      if (const double rj = row_interface(j); rj < radius) radius = rj, m = j;
    if (m > 0 && m + 1 < g.nz() && radius > 0.0) {
      const double lo = row_interface(m - 1), hi = row_interface(m + 1), curvature = lo - 2.0 * radius + hi;
      if (curvature > 0.0) radius = std::max(radius - (hi - lo) * (hi - lo) / (8.0 * curvature), 0.0);
    }
    return {radius, g.zc()[idx(0, m)]};
  }

  // The part of a cell on the liquid side of phi = 0: the signed distance of its centre from the
  // interface read off the tanh profile, d = sqrt(2) eps atanh(phi), over the cell size.
  double sharp_fraction(std::size_t k) const {
    const double d = std::sqrt(2.0) * eps * std::atanh(std::clamp(phi[k], -kSharpClip, kSharpClip));
    return std::clamp(0.5 + d / std::sqrt(g.area()[k]), 0.0, 1.0);
  }

  // e = lambda (f(phi) / eps^2 + |grad phi|^2 / 2), f = (phi^2 - 1)^2 / 4, split as the discrete energy
  // is: f at the cells and the r-gradient on the r-faces of the two rows either side (compact
  // differences: a central one over two cells misses some 5 % of the gradient energy of a 1.5-cell
  // interface), the z-gradient across the face. The face row is taken as level (the plane z = 0 for
  // walls symmetric about it and an even nz). Per radian, times 2 pi; the sign makes a pull positive.
  double midplane_force() const {
    const int jf = g.nz() / 2, nr = g.nr();
    auto f = [&](double ph) { return 0.25 * (ph * ph - 1.0) * (ph * ph - 1.0) / (eps * eps); };
    double force = 0.0;
    for (int i = 0; i < nr; ++i) {
      const auto P = idx(i, jf - 1), N = idx(i, jf);
      const double gz = (phi[N] - phi[P]) / (g.zc()[N] - g.zc()[P]);
      const double szz = lambda * (0.5 * (f(phi[P]) + f(phi[N])) - 0.5 * gz * gz) - 0.5 * (p[P] + p[N]);
      force += szz * g.sz(i, jf).z;
      if (i + 1 < nr) {
        const double lo = (phi[idx(i + 1, jf - 1)] - phi[P]) / g.dr(), up = (phi[idx(i + 1, jf)] - phi[N]) / g.dr();
        // the mean of the two rows' lambda phi_r^2 / 2 on the r-face
        force += 0.25 * lambda * (lo * lo + up * up) * g.node_r(i + 1) * g.dr();
      }
    }
    return 2.0 * pi * force;
  }

  FlowState state() const {
    FlowState s;
    s.time = time;
    s.separation = g.gap();
    s.step = steps;
    std::tie(s.neck_radius, s.neck_z) = neck();
    double bulk = 0.0;
    for (int j = 0; j < g.nz(); ++j) {
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        const double V = 2.0 * pi * g.volume()[k];
        s.liquid_volume += V * 0.5 * (1.0 + phi[k]);
        s.sharp_volume += V * sharp_fraction(k);
        const double u2 = ur[k] * ur[k] + uz[k] * uz[k];
        s.max_speed = std::max(s.max_speed, std::sqrt(u2));
        s.kinetic_energy += 0.5 * rho[k] * u2 * V;
        if (phi[k] > 0.9) s.liquid_pressure += V * (p[k] + mu[k] * (1.0 - phi[k])), bulk += V;  // p at phi = 1
      }
    }
    if (bulk > 0.0) s.liquid_pressure /= bulk;
    return s;
  }

  std::pair<double, double> split_volume(double z_cut) const {
    double lo = 0.0, hi = 0.0;
    for (int j = 0; j < g.nz(); ++j) {
      for (int i = 0; i < g.nr(); ++i) {
        const auto k = idx(i, j);
        const double v = 2.0 * pi * g.volume()[k] * sharp_fraction(k);
        (g.zc()[k] < z_cut ? lo : hi) += v;
      }
    }
    return {lo, hi};
  }
};

DynamicBridge::DynamicBridge(FlowCase c) {
  validate(c);
  impl_ = std::make_unique<Impl>(std::move(c));
}
DynamicBridge::~DynamicBridge() = default;
DynamicBridge::DynamicBridge(DynamicBridge&&) noexcept = default;
DynamicBridge& DynamicBridge::operator=(DynamicBridge&&) noexcept = default;

void DynamicBridge::step(double t_max) { impl_->step(t_max); }
FlowState DynamicBridge::state() const { return impl_->state(); }
double DynamicBridge::dt() const { return impl_->dt_last; }
double DynamicBridge::midplane_force() const { return impl_->midplane_force(); }
int DynamicBridge::cells() const { return impl_->g.nr() * impl_->g.nz(); }
// Liquid, then gas, then liquid again up the axis; a mirror plane reflects the column, so a cut on
// the plane itself (gas there, liquid beyond it) counts too.
bool DynamicBridge::ruptured() const {
  const auto& m = *impl_;
  const int nz = m.g.nz();
  std::vector<bool> axis;  // liquid in the axis cells, with the mirror images
  auto add = [&](int j) { axis.push_back(m.phi[m.idx(0, j)] > 0.0); };
  if (m.c.lower.kind == WallKind::symmetry)
    for (int j = nz - 1; j >= 0; --j) add(j);
  for (int j = 0; j < nz; ++j) add(j);
  if (m.c.upper.kind == WallKind::symmetry)
    for (int j = nz - 1; j >= 0; --j) add(j);
  bool liquid_below = false, gas_between = false;
  for (bool liquid : axis) {
    if (liquid && gas_between) return true;
    if (liquid) liquid_below = true;
    if (!liquid && liquid_below) gas_between = true;
  }
  return false;
}
std::pair<double, double> DynamicBridge::split_volume(double z_cut) const { return impl_->split_volume(z_cut); }

FlowSnapshot DynamicBridge::snapshot() const {
  const auto& m = *impl_;
  FlowSnapshot s;
  s.nr = m.g.nr();
  s.nz = m.g.nz();
  for (int j = 0; j <= s.nz; ++j)
    for (int i = 0; i <= s.nr; ++i) {
      s.node_r.push_back(m.g.node_r(i));
      s.node_z.push_back(m.g.node_z(i, j));
    }
  for (int j = 0; j < s.nz; ++j)
    for (int i = 0; i < s.nr; ++i) {
      const auto k = m.idx(i, j);
      s.r.push_back(m.g.rc()[k]);
      s.z.push_back(m.g.zc()[k]);
      s.phi.push_back(m.phi[k]);
      s.ur.push_back(m.ur[k]);
      s.uz.push_back(m.uz[k]);
      s.p.push_back(m.p[k]);
      s.mu_c.push_back(m.mu[k]);
    }
  s.state = state();
  return s;
}

}  // namespace wp::rupture::dynamic
