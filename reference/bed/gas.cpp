#include "bed/gas.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <string>

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

namespace {

using SpMat = Eigen::SparseMatrix<double>;
enum Slot { P = 0, W = 1, E = 2, S = 3, N = 4 };

// A 5-point system a_P x_P - sum a_nb x_nb = b whose sparsity pattern is fixed once, so that
// each iteration only rewrites the values (no allocation) and reuses the symbolic factorization.
struct Stencil {
  SpMat a;
  std::vector<std::array<double*, 5>> slot;  // nullptr where the neighbour is not an unknown
  Eigen::VectorXd b, x;

  void build(const std::vector<std::array<int, 5>>& nbr) {
    const auto n = static_cast<Eigen::Index>(nbr.size());
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t r = 0; r < nbr.size(); ++r)
      for (int k = 0; k < 5; ++k)
        if (nbr[r][static_cast<std::size_t>(k)] >= 0)
          t.emplace_back(static_cast<int>(r), nbr[r][static_cast<std::size_t>(k)], k == P ? 1.0 : 0.0);
    a.resize(n, n);
    a.setFromTriplets(t.begin(), t.end());
    a.makeCompressed();
    slot.assign(nbr.size(), {nullptr, nullptr, nullptr, nullptr, nullptr});
    for (std::size_t r = 0; r < nbr.size(); ++r)
      for (std::size_t k = 0; k < 5; ++k)
        if (nbr[r][k] >= 0) slot[r][k] = &a.coeffRef(static_cast<Eigen::Index>(r), nbr[r][k]);
    b.setZero(n);
    x.setZero(n);
  }
  // Row r: a_P x_P - a_W x_W - ... = rhs; coefficients of absent neighbours are dropped.
  void set_row(std::size_t r, double ap, const std::array<double, 5>& anb, double rhs) {
    *slot[r][P] = ap;
    for (std::size_t k = 1; k < 5; ++k)
      if (slot[r][k]) *slot[r][k] = -anb[k];
    b[static_cast<Eigen::Index>(r)] = rhs;
  }
};

double pos(double x) { return x > 0.0 ? x : 0.0; }

// The same 5-point system for the momentum equations, solved by symmetric Gauss-Seidel sweeps:
// the matrices are diagonally dominant (time term, under-relaxation), so a few sweeps reach
// round-off level where a direct factorization would cost ten times more per SIMPLE iteration.
struct SweepSystem {
  std::vector<std::array<int, 5>> nbr;
  std::vector<double> ap, b;
  std::vector<std::array<double, 5>> anb;

  void build(const std::vector<std::array<int, 5>>& n) {
    nbr = n;
    ap.assign(n.size(), 1.0);
    b.assign(n.size(), 0.0);
    anb.assign(n.size(), {0.0, 0.0, 0.0, 0.0, 0.0});
  }
  void set_row(std::size_t r, double a, const std::array<double, 5>& an, double rhs) {
    ap[r] = a;
    anb[r] = an;
    for (std::size_t k = 1; k < 5; ++k)
      if (nbr[r][k] < 0) anb[r][k] = 0.0;
    b[r] = rhs;
  }
  double relax_row(std::vector<double>& x, std::size_t r) const {
    double s = b[r];
    for (std::size_t k = 1; k < 5; ++k)
      if (nbr[r][k] >= 0) s += anb[r][k] * x[static_cast<std::size_t>(nbr[r][k])];
    const double xn = s / ap[r], d = std::abs(xn - x[r]);
    x[r] = xn;
    return d;
  }
  // Sweeps forward and backward until the largest update is below tol * (max |x| + scale).
  void solve(std::vector<double>& x, double scale, double tol = 1e-12, int max_sweeps = 200) const {
    for (int s = 0; s < max_sweeps; ++s) {
      double dmax = 0.0, xmax = 0.0;
      for (std::size_t r = 0; r < x.size(); ++r) dmax = std::max(dmax, relax_row(x, r));
      for (std::size_t r = x.size(); r-- > 0;) dmax = std::max(dmax, relax_row(x, r));
      for (double v : x) xmax = std::max(xmax, std::abs(v));
      if (dmax <= tol * (xmax + scale)) return;
    }
  }
};

}  // namespace

struct Gas::Solver {
  SweepSystem mu, mv;
  Stencil mp;
  std::vector<double> xu, xv;      // momentum unknowns
  Eigen::SimplicialLDLT<SpMat> ldlt;
  std::vector<double> du, dv;      // SIMPLE velocity-correction coefficients per face
  std::vector<double> un, vn;      // velocities at the start of the step (implicit Euler)
  std::vector<double> mres;        // continuity residual per cell
};

namespace {
void validate(const GasParams& p) {
  core::require_range("nx", p.grid.nx, 3, 4096);
  core::require_range("ny", p.grid.ny, 3, 4096);
  core::require_positive("width", p.grid.width);
  core::require_positive("height", p.grid.height);
  core::require_positive("depth", p.grid.depth);
  core::require_positive("gas_density", p.density);
  core::require_positive("gas_viscosity", p.viscosity);
  core::require_non_negative("gravity", p.gravity);
  core::require_positive("fluid_dt", p.dt);
  core::require_non_negative("jet_velocity", p.jet_velocity);
  core::require_finite("jet_velocity", p.jet_velocity);
  core::require_range("jet_x0", p.jet_x0, 0.0, p.grid.width);
  core::require_range("jet_x1", p.jet_x1, p.jet_x0, p.grid.width, true, false);
  core::require_finite("initial_velocity", p.initial_velocity);
  core::require_range("relax_pressure", p.relax_pressure, 0.0, 1.0, true, false);
  core::require_range("relax_velocity", p.relax_velocity, 0.0, 1.0, true, false);
  core::require_positive("tolerance", p.tolerance);
  core::require_range("max_iterations", p.max_iterations, 1, 10000);
}
}  // namespace

Gas::Gas(const GasParams& p) : p_(p), solver_(std::make_unique<Solver>()) {
  validate(p_);
  const int nx = p_.grid.nx, ny = p_.grid.ny;
  const double dx = p_.grid.dx();
  u_.assign(static_cast<std::size_t>((nx + 1) * ny), 0.0);
  v_.assign(static_cast<std::size_t>(nx * (ny + 1)), p_.initial_velocity);
  pr_.assign(static_cast<std::size_t>(nx * ny), 0.0);
  eps_.assign(pr_.size(), 1.0);
  eps_old_ = eps_;
  // Bottom faces: the jet where the cell centre lies in [jet_x0, jet_x1], a wall elsewhere.
  vin_.assign(static_cast<std::size_t>(nx), 0.0);
  for (int i = 0; i < nx; ++i) {
    const double xc = (i + 0.5) * dx;
    if (xc >= p_.jet_x0 && xc <= p_.jet_x1) vin_[static_cast<std::size_t>(i)] = p_.jet_velocity;
  }
  for (int i = 0; i < nx; ++i) v_[static_cast<std::size_t>(i)] = vin_[static_cast<std::size_t>(i)];

  // Unknowns: u for i = 1..nx-1; v for j = 1..ny; p' for every cell.
  auto uid = [&](int i, int j) { return (i >= 1 && i <= nx - 1 && j >= 0 && j < ny) ? (i - 1) + (nx - 1) * j : -1; };
  auto vid = [&](int i, int j) { return (i >= 0 && i < nx && j >= 1 && j <= ny) ? i + nx * (j - 1) : -1; };
  auto pid = [&](int i, int j) { return (i >= 0 && i < nx && j >= 0 && j < ny) ? i + nx * j : -1; };
  std::vector<std::array<int, 5>> nu, nv, np;
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i <= nx - 1; ++i) nu.push_back({uid(i, j), uid(i - 1, j), uid(i + 1, j), uid(i, j - 1), uid(i, j + 1)});
  for (int j = 1; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) nv.push_back({vid(i, j), vid(i - 1, j), vid(i + 1, j), vid(i, j - 1), vid(i, j + 1)});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) np.push_back({pid(i, j), pid(i - 1, j), pid(i + 1, j), pid(i, j - 1), pid(i, j + 1)});
  auto& s = *solver_;
  s.mu.build(nu);
  s.mv.build(nv);
  s.mp.build(np);
  s.xu.assign(nu.size(), 0.0);
  s.xv.assign(nv.size(), 0.0);
  s.ldlt.analyzePattern(s.mp.a);
  s.du.assign(u_.size(), 0.0);
  s.dv.assign(v_.size(), 0.0);
  s.mres.assign(pr_.size(), 0.0);
  update_centre_fields();
}

Gas::~Gas() = default;
Gas::Gas(Gas&&) noexcept = default;
Gas& Gas::operator=(Gas&&) noexcept = default;

GasStepInfo Gas::step(const std::vector<double>& eps_g, const GasSources& src) {
  const int nx = p_.grid.nx, ny = p_.grid.ny;
  const double dx = p_.grid.dx(), dy = p_.grid.dy(), dt = p_.dt;
  const double rho = p_.density, mu = p_.viscosity, vol = dx * dy;  // per unit depth
  const double au = p_.relax_velocity;
  const auto ncell = static_cast<std::size_t>(nx * ny);
  if (eps_g.size() != ncell || src.k.size() != ncell || src.kvx.size() != ncell || src.kvy.size() != ncell)
    throw core::SolverError("gas step: voidage or source array does not have nx*ny = " + std::to_string(ncell) +
                            " entries");
  for (std::size_t c = 0; c < ncell; ++c)
    if (!(eps_g[c] > 0.0 && eps_g[c] <= 1.0))
      throw core::SolverError("gas step: voidage " + core::format_value(eps_g[c]) + " in cell " + std::to_string(c) +
                              " is outside (0, 1]");
  eps_old_ = has_eps_ ? eps_ : eps_g;
  eps_ = eps_g;
  has_eps_ = true;
  auto& s = *solver_;
  s.un = u_;
  s.vn = v_;

  auto E = [&](int i, int j) { return eps_[static_cast<std::size_t>(i + nx * j)]; };
  auto Eo = [&](int i, int j) { return eps_old_[static_cast<std::size_t>(i + nx * j)]; };
  auto K = [&](const std::vector<double>& f, int i, int j) { return f[static_cast<std::size_t>(i + nx * j)]; };
  auto U = [&](int i, int j) -> double& { return u_[static_cast<std::size_t>(i + (nx + 1) * j)]; };
  auto V = [&](int i, int j) -> double& { return v_[static_cast<std::size_t>(i + nx * j)]; };
  auto Pp = [&](int i, int j) { return j >= ny ? 0.0 : pr_[static_cast<std::size_t>(i + nx * j)]; };


  GasStepInfo info;
  for (int it = 1; it <= p_.max_iterations; ++it) {
    // ---- u momentum, faces i = 1..nx-1 ----
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i <= nx - 1; ++i) {
        const double ef = 0.5 * (E(i - 1, j) + E(i, j)), efo = 0.5 * (Eo(i - 1, j) + Eo(i, j));
        const double Fe = rho * E(i, j) * 0.5 * (U(i, j) + U(i + 1, j)) * dy;
        const double Fw = rho * E(i - 1, j) * 0.5 * (U(i - 1, j) + U(i, j)) * dy;
        const double De = mu * E(i, j) * dy / dx, Dw = mu * E(i - 1, j) * dy / dx;
        const double es = 0.5 * (E(i - 1, j) + E(i, j));
        const double Fs = rho * es * 0.5 * (V(i - 1, j) + V(i, j)) * dx;
        const double Ds = j == 0 ? mu * es * dx / (0.5 * dy) : mu * 0.25 * (E(i - 1, j) + E(i, j) + E(i - 1, j - 1) + E(i, j - 1)) * dx / dy;
        double aN = 0.0;
        if (j < ny - 1) {
          const double en = 0.25 * (E(i - 1, j) + E(i, j) + E(i - 1, j + 1) + E(i, j + 1));
          const double Fn = rho * en * 0.5 * (V(i - 1, j + 1) + V(i, j + 1)) * dx;
          aN = mu * en * dx / dy + pos(-Fn);
        }
        const double aE = De + pos(-Fe), aW = Dw + pos(Fw), aS = Ds + pos(Fs);  // wall / inlet: u_S = 0
        const double a0 = rho * efo * vol / dt;
        const double kf = 0.5 * (K(src.k, i - 1, j) + K(src.k, i, j));
        const double kvf = 0.5 * (K(src.kvx, i - 1, j) + K(src.kvx, i, j));
        const double ap = (aE + aW + aS + aN + a0 + kf * vol) / au;
        const double b = a0 * s.un[static_cast<std::size_t>(i + (nx + 1) * j)] + ef * (Pp(i - 1, j) - Pp(i, j)) * dy +
                         kvf * vol + (1.0 - au) * ap * U(i, j);
        s.mu.set_row(static_cast<std::size_t>((i - 1) + (nx - 1) * j), ap, {0.0, aW, aE, aS, aN}, b);
        s.du[static_cast<std::size_t>(i + (nx + 1) * j)] = ef * dy / ap;
      }
    // ---- v momentum, faces j = 1..ny ----
    for (int j = 1; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const bool top = j == ny;
        const double ef = top ? E(i, ny - 1) : 0.5 * (E(i, j - 1) + E(i, j));
        const double efo = top ? Eo(i, ny - 1) : 0.5 * (Eo(i, j - 1) + Eo(i, j));
        const double Fs = rho * E(i, j - 1) * 0.5 * (V(i, j - 1) + V(i, j)) * dx;
        const double Ds = mu * E(i, j - 1) * dx / dy;
        double aN = 0.0;
        if (!top) aN = mu * E(i, j) * dx / dy + pos(-rho * E(i, j) * 0.5 * (V(i, j) + V(i, j + 1)) * dx);
        const int jt = top ? ny - 1 : j;  // zero-gradient of u above the top row
        auto side = [&](int iface) {  // (diffusion, mass flux) through the face x = iface dx
          if (iface == 0 || iface == nx) {
            const int ic = iface == 0 ? 0 : nx - 1;
            const double e = top ? E(ic, ny - 1) : 0.5 * (E(ic, j - 1) + E(ic, j));
            return std::pair{mu * e * dy / (0.5 * dx), 0.0};  // no-slip wall, ghost v = -v
          }
          const double e = top ? 0.5 * (E(iface - 1, ny - 1) + E(iface, ny - 1))
                               : 0.25 * (E(iface - 1, j - 1) + E(iface, j - 1) + E(iface - 1, j) + E(iface, j));
          const double F = rho * e * 0.5 * (U(iface, j - 1) + U(iface, jt)) * dy;
          return std::pair{mu * e * dy / dx, F};
        };
        const auto [De, Fe] = side(i + 1);
        const auto [Dw, Fw] = side(i);
        const double aE = De + pos(-Fe), aW = Dw + pos(Fw), aS = Ds + pos(Fs);
        const double a0 = rho * efo * vol / dt;
        const double kf = top ? 0.5 * K(src.k, i, ny - 1) : 0.5 * (K(src.k, i, j - 1) + K(src.k, i, j));
        const double kvf = top ? 0.5 * K(src.kvy, i, ny - 1) : 0.5 * (K(src.kvy, i, j - 1) + K(src.kvy, i, j));
        const double ap = (aE + aW + aS + aN + a0 + kf * vol) / au;
        double b = a0 * s.vn[static_cast<std::size_t>(i + nx * j)] + ef * (Pp(i, j - 1) - Pp(i, j)) * dx -
                   ef * rho * p_.gravity * vol + kvf * vol + (1.0 - au) * ap * V(i, j);
        if (j == 1) b += aS * vin_[static_cast<std::size_t>(i)];
        s.mv.set_row(static_cast<std::size_t>(i + nx * (j - 1)), ap, {0.0, aW, aE, aS, aN}, b);
        s.dv[static_cast<std::size_t>(i + nx * j)] = ef * dx / ap;
      }
    // Start the sweeps from the current iterate.
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i <= nx - 1; ++i) s.xu[static_cast<std::size_t>((i - 1) + (nx - 1) * j)] = U(i, j);
    for (int j = 1; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) s.xv[static_cast<std::size_t>(i + nx * (j - 1))] = V(i, j);
    const double vscale = std::max(p_.jet_velocity, std::abs(p_.initial_velocity)) + 1e-3;
    s.mu.solve(s.xu, vscale);
    s.mv.solve(s.xv, vscale);
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i <= nx - 1; ++i) U(i, j) = s.xu[static_cast<std::size_t>((i - 1) + (nx - 1) * j)];
    for (int j = 1; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) V(i, j) = s.xv[static_cast<std::size_t>(i + nx * (j - 1))];

    // ---- pressure correction: sum_f rho eps_up d A (p'_P - p'_nb) = -(mass imbalance) ----
    double res = 0.0, scale = 0.0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double me = rho * face_voidage_u(i + 1, j) * U(i + 1, j) * dy, mw = rho * face_voidage_u(i, j) * U(i, j) * dy;
        const double mn = rho * face_voidage_v(i, j + 1) * V(i, j + 1) * dx, ms = rho * face_voidage_v(i, j) * V(i, j) * dx;
        const double accum = rho * (E(i, j) - Eo(i, j)) * vol / dt;
        const double r = accum + me - mw + mn - ms;
        scale += std::abs(accum) + std::abs(me) + std::abs(mw) + std::abs(mn) + std::abs(ms);
        res += std::abs(r);
        const double cE = i + 1 < nx ? rho * face_voidage_u(i + 1, j) * s.du[static_cast<std::size_t>(i + 1 + (nx + 1) * j)] * dy : 0.0;
        const double cW = i > 0 ? rho * face_voidage_u(i, j) * s.du[static_cast<std::size_t>(i + (nx + 1) * j)] * dy : 0.0;
        const double cN = rho * face_voidage_v(i, j + 1) * s.dv[static_cast<std::size_t>(i + nx * (j + 1))] * dx;  // top: p' = 0 above
        const double cS = j > 0 ? rho * face_voidage_v(i, j) * s.dv[static_cast<std::size_t>(i + nx * j)] * dx : 0.0;
        s.mp.set_row(static_cast<std::size_t>(i + nx * j), cE + cW + cN + cS, {0.0, cW, cE, cS, j + 1 < ny ? cN : 0.0}, -r);
      }
    info.iterations = it;
    info.residual = scale > 0.0 ? res / scale : 0.0;
    s.ldlt.factorize(s.mp.a);
    if (s.ldlt.info() != Eigen::Success) throw core::SolverError("gas step: pressure-correction factorization failed");
    s.mp.x = s.ldlt.solve(s.mp.b);  // into the preallocated vector (same size: no allocation)
    auto pc = [&](int i, int j) { return j >= ny ? 0.0 : s.mp.x[i + nx * j]; };
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i <= nx - 1; ++i)
        U(i, j) += s.du[static_cast<std::size_t>(i + (nx + 1) * j)] * (pc(i - 1, j) - pc(i, j));
    for (int j = 1; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) V(i, j) += s.dv[static_cast<std::size_t>(i + nx * j)] * (pc(i, j - 1) - pc(i, j));
    for (std::size_t c = 0; c < ncell; ++c) pr_[c] += p_.relax_pressure * s.mp.x[static_cast<Eigen::Index>(c)];
    if (info.residual < p_.tolerance) {
      info.converged = true;
      break;
    }
  }
  for (double x : u_)
    if (!std::isfinite(x)) throw core::SolverError("gas step: non-finite gas velocity");
  for (double x : v_)
    if (!std::isfinite(x)) throw core::SolverError("gas step: non-finite gas velocity");
  update_centre_fields();
  return info;
}

void Gas::update_centre_fields() {
  const int nx = p_.grid.nx, ny = p_.grid.ny;
  const double dx = p_.grid.dx(), dy = p_.grid.dy();
  const auto n = static_cast<std::size_t>(nx * ny);
  uc_.resize(n);
  vc_.resize(n);
  gx_.resize(n);
  gy_.resize(n);
  auto Pp = [&](int i, int j) { return j >= ny ? 0.0 : pressure(i, j); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto c = static_cast<std::size_t>(i + nx * j);
      uc_[c] = 0.5 * (u(i, j) + u(i + 1, j));
      vc_[c] = 0.5 * (v(i, j) + v(i, j + 1));
      if (i == 0) gx_[c] = (Pp(1, j) - Pp(0, j)) / dx;
      else if (i == nx - 1) gx_[c] = (Pp(nx - 1, j) - Pp(nx - 2, j)) / dx;
      else gx_[c] = (Pp(i + 1, j) - Pp(i - 1, j)) / (2.0 * dx);
      gy_[c] = j == 0 ? (Pp(i, 1) - Pp(i, 0)) / dy : (Pp(i, j + 1) - Pp(i, j - 1)) / (2.0 * dy);
    }
}

double Gas::inflow() const {
  double m = 0.0;
  for (int i = 0; i < p_.grid.nx; ++i) m += p_.density * v(i, 0) * p_.grid.dx();
  return m;
}

double Gas::outflow() const {
  const int ny = p_.grid.ny;
  double m = 0.0;
  for (int i = 0; i < p_.grid.nx; ++i) {
    const double vt = v(i, ny);
    const double e = vt >= 0.0 ? eps_[static_cast<std::size_t>(i + p_.grid.nx * (ny - 1))] : 1.0;
    m += p_.density * e * vt * p_.grid.dx();
  }
  return m;
}

double Gas::face_voidage_u(int i, int j) const {
  const int nx = p_.grid.nx;
  const int cell = u(i, j) >= 0.0 ? std::max(i - 1, 0) : std::min(i, nx - 1);
  return eps_[static_cast<std::size_t>(cell + nx * j)];
}

double Gas::face_voidage_v(int i, int j) const {
  const int nx = p_.grid.nx, ny = p_.grid.ny;
  if (v(i, j) >= 0.0) return j == 0 ? 1.0 : eps_[static_cast<std::size_t>(i + nx * (j - 1))];
  return j == ny ? 1.0 : eps_[static_cast<std::size_t>(i + nx * j)];
}

std::vector<double> Gas::continuity_residual() const {
  const int nx = p_.grid.nx, ny = p_.grid.ny;
  const double dx = p_.grid.dx(), dy = p_.grid.dy(), rho = p_.density;
  std::vector<double> r(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto c = static_cast<std::size_t>(i + nx * j);
      r[c] = rho * (eps_[c] - eps_old_[c]) * dx * dy / p_.dt + rho * (face_voidage_u(i + 1, j) * u(i + 1, j) - face_voidage_u(i, j) * u(i, j)) * dy +
             rho * (face_voidage_v(i, j + 1) * v(i, j + 1) - face_voidage_v(i, j) * v(i, j)) * dx;
    }
  return r;
}

namespace {
void write_vec(std::ostream& out, const std::vector<double>& v) {
  const auto n = static_cast<std::uint64_t>(v.size());
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
}
void read_vec(std::istream& in, std::vector<double>& v) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n != v.size()) throw core::InputError("gas checkpoint: array size does not match the grid");
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
  if (!in) throw core::InputError("gas checkpoint: truncated");
}
}  // namespace

void Gas::save(std::ostream& out) const {
  write_vec(out, u_);
  write_vec(out, v_);
  write_vec(out, pr_);
  write_vec(out, eps_);
  write_vec(out, eps_old_);
  const char flag = has_eps_ ? 1 : 0;
  out.write(&flag, 1);
}

void Gas::load(std::istream& in) {
  read_vec(in, u_);
  read_vec(in, v_);
  read_vec(in, pr_);
  read_vec(in, eps_);
  read_vec(in, eps_old_);
  char flag = 0;
  in.read(&flag, 1);
  if (!in) throw core::InputError("gas checkpoint: truncated");
  has_eps_ = flag != 0;
  update_centre_fields();
}

}  // namespace wp::bed
