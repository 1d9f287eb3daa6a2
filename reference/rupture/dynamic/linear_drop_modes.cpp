#include "rupture/dynamic/linear_drop_modes.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "rupture/dynamic/capillary_references.hpp"

namespace wp::rupture::dynamic {

void validate(const LinearDropCase& c) {
  using core::require_range;
  require_range("mode", c.mode, 2, 12);
  require_range("radius", c.radius, 0.0, 10.0, true);
  require_range("eps", c.eps, 0.0, c.radius / 2, true);
  core::require_greater("outer_radius", c.outer_radius, "radius + 8 eps", c.radius + 8 * c.eps);
  validate(c.flow);
  require_range("nodes", c.nodes, std::ceil(16 * c.outer_radius / c.eps), 1e5);
  require_range("t_end", c.t_end, 0.0, 1e3, true);
  require_range("samples", c.samples, 10, 1e5);
}

namespace {

using Vec = Eigen::VectorXd;
using Sparse = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

// Nodes r_j = j h, j = 0..N; node j's control volume between the faces r_j -+ h / 2 (clipped to
// [0, outer]), its volume / (4 pi) = (r_+^3 - r_-^3) / 3.
struct RadialGrid {
  int n;
  double h;
  Vec r, vol;
  RadialGrid(int nodes, double outer) : n(nodes), h(outer / nodes), r(nodes + 1), vol(nodes + 1) {
    for (int j = 0; j <= n; ++j) {
      r[j] = j * h;
      vol[j] = (std::pow(face_out(j), 3) - std::pow(face_in(j), 3)) / 3.0;
    }
  }
  double face_out(int j) const { return j < n ? (j + 0.5) * h : n * h; }
  double face_in(int j) const { return j > 0 ? (j - 0.5) * h : 0.0; }
  // the faces' r^2 / h: the coefficients of (r^2 q')' dr (0 beyond r = 0 and the wall)
  double conductance_in(int j) const { return j > 0 ? std::pow(face_in(j), 2) / h : 0.0; }
  double conductance_out(int j) const { return j < n ? std::pow(face_out(j), 2) / h : 0.0; }
};

// The spherical Laplacian times the control volume, (r^2 q')' dr, with no flux at r = 0 and the wall.
double flux_laplacian(const RadialGrid& g, const Vec& q, int j) {
  double s = 0.0;
  if (j < g.n) s += g.conductance_out(j) * (q[j + 1] - q[j]);
  if (j > 0) s -= g.conductance_in(j) * (q[j] - q[j - 1]);
  return s;
}

// mu_c = lambda ((phi^3 - phi) / eps^2 - lap phi) at every node.
Vec chemical_potential(const RadialGrid& g, const Vec& phi, double lambda, double eps) {
  Vec mu(g.n + 1);
  for (int j = 0; j <= g.n; ++j)
    mu[j] = lambda * ((phi[j] * phi[j] * phi[j] - phi[j]) / (eps * eps) - flux_laplacian(g, phi, j) / g.vol[j]);
  return mu;
}

// phi at r = a by linear interpolation: its node weights.
std::pair<int, double> interpolation(const RadialGrid& g, double a) {
  const int j = std::min(static_cast<int>(std::floor(a / g.h)), g.n - 1);
  return {j, a / g.h - j};
}

// The Cahn-Hilliard equilibrium: mu_c(phi) = mu0 at every node and phi(a) = 0, Newton from the tanh layer.
Vec equilibrium(const RadialGrid& g, Vec phi, double a, double lambda, double eps) {
  const auto [ja, wa] = interpolation(g, a);
  const int m = g.n + 2;  // phi_0..phi_N, mu0
  double mu0 = 0.0;
  for (int it = 0; it < 50; ++it) {
    const Vec mu = chemical_potential(g, phi, lambda, eps);
    Vec f(m);
    Triplets t;
    for (int j = 0; j <= g.n; ++j) {
      f[j] = mu[j] - mu0;
      const double in = g.conductance_in(j), out = g.conductance_out(j);
      t.emplace_back(j, j, lambda * ((3 * phi[j] * phi[j] - 1) / (eps * eps) + (in + out) / g.vol[j]));
      if (j > 0) t.emplace_back(j, j - 1, -lambda * in / g.vol[j]);
      if (j < g.n) t.emplace_back(j, j + 1, -lambda * out / g.vol[j]);
      t.emplace_back(j, g.n + 1, -1.0);
    }
    f[g.n + 1] = (1 - wa) * phi[ja] + wa * phi[ja + 1];
    t.emplace_back(g.n + 1, ja, 1 - wa);
    t.emplace_back(g.n + 1, ja + 1, wa);
    Sparse jac(m, m);
    jac.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Sparse> lu(jac);
    const Vec step = lu.solve(f);
    phi -= step.head(g.n + 1);
    mu0 -= step[g.n + 1];
    if (step.lpNorm<Eigen::Infinity>() < 1e-13) return phi;
  }
  throw core::SolverError("linear drop modes: the equilibrium's Newton iteration did not converge in 50 steps");
}

struct Operators {
  Sparse mass, damping, stiffness;  // over W_1..W_{N-1}
};

// Mass: We integral rho (A^2 + nn B^2) r^2 dr with xi_r = A P_n, xi_theta = B dP_n/dtheta (the kinetic energy
// over the angular integral of P_n^2), = (We / nn) integral rho (W'^2 + nn W^2 / r^2) dr.
// Damping: 2 Ca integral mu [A'^2 + 2 al^2 - 2 nn al be + (nn^2 - nn) be^2 + (nn / 2) ta^2] r^2 dr, the
// dissipation 2 mu e:e with al = A / r, be = B / r, ta = r (B / r)' + A / r (e_rr, e_tt + e_pp, e_rt).
// Stiffness: g^T (r^2 L) g with g = -W phi_0' / r^2 and L = lambda (f''(phi_0) / eps^2 - lap) (the free
// energy's second variation), plus -phi_0' mu_c' W^2 / r^2 (the tanh layer's non-uniform mu_c).
Operators assemble(const LinearDropCase& c, const RadialGrid& g, const Vec& phi, const Vec& mu, double lambda) {
  const double nn = c.mode * (c.mode + 1.0), a = c.radius, eps = c.eps;
  auto liquid = [&](double r, double p) {
    return c.sharp_properties ? (r < a ? 1.0 : 0.0) : 0.5 * (1.0 + std::clamp(p, -1.0, 1.0));
  };
  auto mix = [&](double gas, double r, double p) { return gas + (1 - gas) * liquid(r, p); };  // gas / liquid ratio
  auto rho = [&](double r, double p) { return mix(c.flow.density_ratio, r, p); };
  auto visc = [&](double r, double p) { return mix(c.flow.viscosity_ratio, r, p); };
  const int m = g.n - 1;  // unknown k is node k + 1
  Vec dphi = Vec::Zero(g.n + 1);  // phi_0' at the interior nodes
  for (int j = 1; j < g.n; ++j) dphi[j] = (phi[j + 1] - phi[j - 1]) / (2 * g.h);
  Triplets tm, tc, tk;
  auto add = [m](Triplets& t, int row, int col, double v) {
    if (row >= 0 && col >= 0 && row < m && col < m) t.emplace_back(row, col, v);
  };
  for (int j = 1; j < g.n; ++j) {
    const int k = j - 1;
    const double r = g.r[j], h = g.h;
    // mass: faces j +- 1/2 carry W'^2, the node W^2 / r^2
    const double ro = rho(g.face_out(j), 0.5 * (phi[j] + phi[j + 1])),
                 ri = rho(g.face_in(j), 0.5 * (phi[j] + phi[j - 1]));
    const double w = c.flow.we / nn;
    add(tm, k, k, w * ((ro + ri) / h + nn * rho(r, phi[j]) * h / (r * r)));
    add(tm, k, k + 1, -w * ro / h);
    add(tm, k, k - 1, -w * ri / h);
    // damping: (A', al, be, ta) at node j from W_{j-1}, W_j, W_{j+1}
    const double d1[3] = {-0.5 / h, 0.0, 0.5 / h}, d0[3] = {0.0, 1.0, 0.0},
                 d2[3] = {1 / (h * h), -2 / (h * h), 1 / (h * h)};
    double q[4][3];
    for (int s = 0; s < 3; ++s) {
      q[0][s] = d1[s] / (r * r) - 2 * d0[s] / (r * r * r);
      q[1][s] = d0[s] / (r * r * r);
      q[2][s] = d1[s] / (nn * r * r);
      q[3][s] = d2[s] / (nn * r) - 2 * d1[s] / (nn * r * r) + d0[s] / (r * r * r);
    }
    const double form[4][4] = {{1, 0, 0, 0}, {0, 2, -nn, 0}, {0, -nn, nn * nn - nn, 0}, {0, 0, 0, nn / 2}};
    const double wd = 2 * c.flow.ca * visc(r, phi[j]) * g.vol[j];
    for (int s = 0; s < 3; ++s)
      for (int u = 0; u < 3; ++u) {
        double v = 0.0;
        for (int x = 0; x < 4; ++x)
          for (int y = 0; y < 4; ++y) v += q[x][s] * form[x][y] * q[y][u];
        add(tc, k - 1 + s, k - 1 + u, wd * v);
      }
    // stiffness: G (r^2 L) G with G = phi_0' / r^2 at the nodes
    auto gq = [&](int i) { return dphi[i] / (g.r[i] * g.r[i]); };
    const double in = g.conductance_in(j), out = g.conductance_out(j);
    const double diag = in + out + g.vol[j] * (nn / (r * r) + (3 * phi[j] * phi[j] - 1) / (eps * eps));
    const double dmu = (mu[j + 1] - mu[j - 1]) / (2 * h);
    add(tk, k, k, lambda * diag * gq(j) * gq(j) - dphi[j] * dmu * g.vol[j] / std::pow(r, 4));
    if (j + 1 < g.n) add(tk, k, k + 1, -lambda * out * gq(j) * gq(j + 1));
    if (j > 1) add(tk, k, k - 1, -lambda * in * gq(j) * gq(j - 1));
  }
  Operators o{Sparse(m, m), Sparse(m, m), Sparse(m, m)};
  o.mass.setFromTriplets(tm.begin(), tm.end());
  o.damping.setFromTriplets(tc.begin(), tc.end());
  o.stiffness.setFromTriplets(tk.begin(), tk.end());
  return o;
}

}  // namespace

LinearDropSeries linear_drop_oscillation(const LinearDropCase& c) {
  validate(c);
  const RadialGrid g(c.nodes, c.outer_radius);
  const double lambda = 3.0 * c.eps / (2.0 * std::sqrt(2.0)), a = c.radius;
  Vec phi(g.n + 1);
  for (int j = 0; j <= g.n; ++j) phi[j] = std::tanh((a - g.r[j]) / (std::sqrt(2.0) * c.eps));
  if (c.base == DropBase::equilibrium) phi = equilibrium(g, phi, a, lambda, c.eps);
  const Operators o = assemble(c, g, phi, chemical_potential(g, phi, lambda, c.eps), lambda);

  // W = r^2 (xi_r = 1) out to 85 % of the way to the wall, then a cos^2 ramp to 0 where phi_0' < 1e-5
  const int m = g.n - 1;
  Vec x(m), v = Vec::Zero(m);
  const double ramp = a + 0.85 * (c.outer_radius - a);
  for (int k = 0; k < m; ++k) {
    const double r = g.r[k + 1], s = std::clamp((r - ramp) / (c.outer_radius - ramp), 0.0, 1.0);
    x[k] = r * r * std::pow(std::cos(0.5 * core::pi * s), 2);
  }
  // time step: 0.02 / omega_Rayleigh at most, a whole number per sample
  const double omega = drop_oscillation_frequency(c.mode, a, c.flow.we, c.flow.we * c.flow.density_ratio, 1.0);
  const int per_sample = static_cast<int>(std::ceil(c.t_end / c.samples / (0.02 / omega)));
  const double dt = c.t_end / (c.samples * per_sample);
  const auto [ja, wa] = interpolation(g, a);  // xi_r(a) = W(a) / a^2, W at node j is unknown j - 1
  auto xi_a = [&, ja = ja, wa = wa](const Vec& w) { return ((1 - wa) * w[ja - 1] + wa * w[ja]) / (a * a); };
  const double xi0 = xi_a(x);
  LinearDropSeries out{{0.0}, {1.0}};
  auto record = [&](int n) {
    if (n % per_sample != 0) return;
    out.t.push_back(n * dt);
    out.d.push_back(xi_a(x) / xi0);
  };
  // BDF2 in (W, W_t): second order and L-stable, so the stiff viscous modes of the gas are damped, not
  // carried along; its first step backward Euler.
  Eigen::SimplicialLDLT<Sparse> first(o.mass + dt * o.damping + dt * dt * o.stiffness);
  Eigen::SimplicialLDLT<Sparse> bdf2(3.0 * o.mass + 2.0 * dt * o.damping + (4.0 / 3.0) * dt * dt * o.stiffness);
  Vec x_old = x, v_old = v;
  v = first.solve(o.mass * v - dt * (o.stiffness * x));
  x += dt * v;
  record(1);
  for (int n = 2; n <= c.samples * per_sample; ++n) {
    const Vec x_pred = (4.0 * x - x_old) / 3.0;  // x_n = x_pred + (2 dt / 3) v_n
    const Vec v_new = bdf2.solve(o.mass * (4.0 * v - v_old) - 2.0 * dt * (o.stiffness * x_pred));
    x_old = x, v_old = v;
    x = x_pred + (2.0 * dt / 3.0) * v_new;
    v = v_new;
    record(n);
  }
  return out;
}

}  // namespace wp::rupture::dynamic
