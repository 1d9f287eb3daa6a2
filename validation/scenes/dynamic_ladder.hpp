#pragma once
// Shared pieces of the dynamic-bridge scenes (issue 6): cases between two mirror planes, interface
// positions read off a snapshot, the fits of the measured series, and a bridge stretched to rupture.
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"

namespace wp::validation::ladder {

using rupture::dynamic::FlowCase;
using rupture::dynamic::FlowSnapshot;
using rupture::dynamic::LiquidDistance;
using rupture::dynamic::WallKind;

// A box of height `gap` between two still mirror planes (z = -gap/2, +gap/2), r in [0, r_out].
inline FlowCase mirror_box(double gap, double r_out, int nr, int nz, LiquidDistance liquid) {
  FlowCase c;
  c.lower = {WallKind::symmetry, core::pi / 2};
  c.upper = {WallKind::symmetry, core::pi / 2};
  c.gap = gap;
  c.flow.speed = 0.0;
  c.grid.nr = nr;
  c.grid.nz = nz;
  c.grid.r_out = r_out;
  c.liquid = std::move(liquid);
  return c;
}

// The point (r, z) where phi first crosses 0 going outward along cell row j (linear interpolation;
// rows of the mapped grid are not level), if it does.
inline std::optional<std::pair<double, double>> row_crossing_point(const FlowSnapshot& s, int j) {
  for (int i = 1; i < s.nr; ++i) {
    const auto a = static_cast<std::size_t>(j * s.nr + i - 1), b = a + 1;
    if (s.phi[a] > 0.0 && s.phi[b] <= 0.0)
      return std::pair{s.r[a] + (s.r[b] - s.r[a]) * s.phi[a] / (s.phi[a] - s.phi[b]),
                       s.z[a] + (s.z[b] - s.z[a]) * s.phi[a] / (s.phi[a] - s.phi[b])};
  }
  return std::nullopt;
}
// Where phi crosses 0 going outward along cell row j (r), or up along cell column i (z); 0 if it
// does not.
inline double row_crossing(const FlowSnapshot& s, int j) {
  const auto p = row_crossing_point(s, j);
  return p ? p->first : 0.0;
}
inline double column_crossing(const FlowSnapshot& s, int i) {
  for (int j = 1; j < s.nz; ++j) {
    const auto a = static_cast<std::size_t>((j - 1) * s.nr + i), b = static_cast<std::size_t>(j * s.nr + i);
    if (s.phi[a] > 0.0 && s.phi[b] <= 0.0) return s.z[a] + (s.z[b] - s.z[a]) * s.phi[a] / (s.phi[a] - s.phi[b]);
  }
  return 0.0;
}

// Least squares d(t) = c + exp(-gamma t) (A cos(omega t) + B sin(omega t)) by Levenberg-Marquardt
// from (omega0, gamma0).
struct DampedOscillation {
  double omega = 0.0, gamma = 0.0, offset = 0.0, amplitude = 0.0, rms = 0.0;
};
inline DampedOscillation fit_damped_oscillation(const std::vector<double>& t, const std::vector<double>& d, double omega0,
                                                double gamma0) {
  const auto m = static_cast<Eigen::Index>(t.size());
  auto residual = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.resize(m);
    if (J) J->resize(m, 5);
    for (Eigen::Index k = 0; k < m; ++k) {
      const double tk = t[static_cast<std::size_t>(k)], e = std::exp(-p(1) * tk);
      const double c = std::cos(p(0) * tk), s = std::sin(p(0) * tk), osc = p(3) * c + p(4) * s;
      r(k) = p(2) + e * osc - d[static_cast<std::size_t>(k)];
      if (J) {
        (*J)(k, 0) = e * tk * (p(4) * c - p(3) * s);
        (*J)(k, 1) = -tk * e * osc;
        (*J)(k, 2) = 1.0;
        (*J)(k, 3) = e * c;
        (*J)(k, 4) = e * s;
      }
    }
  };
  Eigen::VectorXd x(5), r, rn;
  x << omega0, gamma0, 0.0, d.front(), 0.0;
  Eigen::MatrixXd J;
  residual(x, r, &J);
  double f = r.squaredNorm(), lambda = 1e-3;
  for (int it = 0; it < 300 && lambda < 1e12; ++it) {
    const Eigen::MatrixXd A = J.transpose() * J;
    Eigen::MatrixXd Ad = A;
    Ad.diagonal() *= 1.0 + lambda;
    const Eigen::VectorXd dx = Ad.ldlt().solve(-(J.transpose() * r));
    const Eigen::VectorXd xn = x + dx;
    residual(xn, rn, nullptr);
    if (rn.squaredNorm() < f) {
      x = xn;
      f = rn.squaredNorm();
      residual(x, r, &J);
      lambda *= 0.3;
      if (dx.norm() < 1e-12 * (1.0 + x.norm())) break;
    } else {
      lambda *= 10.0;
    }
  }
  return {x(0), x(1), x(2), std::hypot(x(3), x(4)), std::sqrt(f / static_cast<double>(m))};
}

// Least squares A(t) = c1 exp(s t) + c2 exp(-s t) (a mode started from rest: c1 = c2 = A0 / 2
// when inviscid), by golden-section search on s with (c1, c2) solved linearly for each s.
inline double fit_growth_from_rest(const std::vector<double>& t, const std::vector<double>& a, double s_lo, double s_hi) {
  auto misfit = [&](double s) {
    Eigen::MatrixXd M(static_cast<Eigen::Index>(t.size()), 2);
    Eigen::VectorXd y(static_cast<Eigen::Index>(t.size()));
    for (std::size_t k = 0; k < t.size(); ++k) {
      const auto e = static_cast<Eigen::Index>(k);
      M(e, 0) = std::exp(s * t[k]);
      M(e, 1) = std::exp(-s * t[k]);
      y(e) = a[k];
    }
    const Eigen::VectorXd c = M.colPivHouseholderQr().solve(y);
    return (M * c - y).squaredNorm();
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = s_lo, hi = s_hi, x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = misfit(x1), f2 = misfit(x2);
  for (int it = 0; it < 100 && hi - lo > 1e-10 * (1.0 + std::abs(hi)); ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = misfit(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = misfit(x2);
    }
  }
  return 0.5 * (lo + hi);
}

// Slope of ln(a) against t (least squares) over the samples with lo <= a <= hi; NaN if < 3.
inline double log_slope(const std::vector<double>& t, const std::vector<double>& a, double lo, double hi) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!(a[k] >= lo && a[k] <= hi)) continue;
    const double y = std::log(a[k]);
    n += 1, st += t[k], sy += y, stt += t[k] * t[k], sty += t[k] * y;
  }
  if (n < 3) return std::nan("");
  return (n * sty - st * sy) / (n * stt - st * st);
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A bridge between spheres with angles ti, tj (deg) stretched to rupture from the Young-Laplace
// equilibrium at 0.8 s_qs, with its wall time: `stretch_case` for any volume, flow and grid;
// `stretch` for V = 0.1 and water at R = 1 mm (We = Ca^2 / Oh^2) on the grid g (`bridge_grid`: nr x 2 nr / 3
// cells) with the diffusion length l_d.
struct Run {
  rupture::dynamic::DynamicRupture r;
  double seconds;
};
inline Run stretch_case(double volume, double ti, double tj, double s_qs, const rupture::dynamic::FlowParams& f,
                        const rupture::dynamic::GridParams& g, const rupture::dynamic::RuptureOptions& opt = {}) {
  namespace dyn = rupture::dynamic;
  const auto t0 = std::chrono::steady_clock::now();
  auto r = dyn::stretch_to_rupture(
      dyn::sphere_bridge_case(volume, core::deg_to_rad(ti), core::deg_to_rad(tj), 0.8 * s_qs, f, g), opt);
  return {std::move(r), seconds_since(t0)};
}
// GridParams' defaults on nr x 2 nr / 3 cells.
inline rupture::dynamic::GridParams bridge_grid(int nr) {
  rupture::dynamic::GridParams g;
  g.nr = nr;
  g.nz = 2 * nr / 3;
  return g;
}
inline Run stretch(double ti, double tj, double ca, double s_qs, const rupture::dynamic::GridParams& g,
                   double l_d = rupture::dynamic::FlowParams{}.diffusion_length,
                   const rupture::dynamic::RuptureOptions& opt = {}) {
  namespace dyn = rupture::dynamic;
  dyn::FlowParams f;
  f.ca = ca;
  f.we = dyn::thesis::water_weber(ca);
  f.diffusion_length = l_d;
  return stretch_case(0.1, ti, tj, s_qs, f, g, opt);
}

// Inertia negligible: We = 0.01, the thesis's bound below which surface tension dominates inertia
// (4.7, from Fig. 4-15 at Ca = 1e-3; its S* reaches the We -> 0 asymptote only for We <= 1e-4), with
// the implicit viscous term (the explicit one's step limit would cost 8 x the steps). The literal reading of the thesis's conditions, Table 4-1's 1 mm/s
// with Ca set by the viscosity (We = 1.4e-5), is out of reach (tables4-5-6 says why). Bond number as
// in FlowParams (> 0: gravity from sphere i toward j).
constexpr double kInertiaFreeWe = 0.01;
// Any Ca, We and Bo, with the implicit viscous term, on nr x 2 nr / 3 cells.
inline Run stretch_at(double volume, double ti, double tj, double ca, double we, double bond, int nr, double s_qs,
                      const rupture::dynamic::RuptureOptions& opt = {}) {
  namespace dyn = rupture::dynamic;
  dyn::FlowParams f;
  f.ca = ca;
  f.we = we;
  f.bond = bond;
  dyn::GridParams g = bridge_grid(nr);
  g.viscous = dyn::ViscousScheme::implicit_euler;
  return stretch_case(volume, ti, tj, s_qs, f, g, opt);
}
inline Run stretch_inertia_free(double volume, double ti, double tj, double ca, int nr, double s_qs, double bond = 0.0) {
  return stretch_at(volume, ti, tj, ca, kInertiaFreeWe, bond, nr, s_qs);
}

inline std::string pc(double x) { return fmt::format("{:+.2f} %", 100.0 * x); }

}  // namespace wp::validation::ladder
