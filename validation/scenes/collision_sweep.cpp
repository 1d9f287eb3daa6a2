#include "collision_sweep.hpp"

#include "collision/energy_model.hpp"
#include "collision/equation_of_motion.hpp"
#include "framework/grid.hpp"

namespace wp::validation::ch2 {

std::vector<SweepPoint> viscosity_sweep(const collision::CollisionParams& base, int n, bool with_numerical) {
  std::vector<SweepPoint> out;
  for (double mu : log_space(1e-4, 10.0, static_cast<std::size_t>(n))) {  // Table 2-1: 0.1..1e4 mPa s
    collision::CollisionParams p = base;
    p.viscosity = mu;
    const collision::Collision c(p);
    SweepPoint s{};
    s.viscosity = mu;
    s.general = collision::critical_velocity(c);
    s.capillary_number = collision::capillary_number(c, s.general);
    s.numerical = with_numerical ? collision::critical_velocity_numerical(c).velocity : 0.0;
    s.viscous_limit = collision::critical_velocity_viscous_limit(c);
    s.capillary_limit = collision::critical_velocity_capillary_limit(c);
    s.stokes_2_24 = c.k() * collision::critical_stokes_2_24(c);
    s.stokes_2_29 = c.k() * collision::critical_stokes_2_29(c);
    s.stokes_2_30 = c.k() * collision::critical_stokes_2_30(c);
    out.push_back(s);
  }
  return out;
}

std::vector<Column> sweep_columns(const std::vector<SweepPoint>& s, bool with_numerical) {
  std::vector<Column> cols = {{"mu (Pa s)", {}},           {"Ca (-)", {}},
                              {"u_general (m/s)", {}},     {"u_numerical (m/s)", {}},
                              {"u_viscous_limit (m/s)", {}}, {"u_capillary_limit (m/s)", {}},
                              {"u_stokes_2_24 (m/s)", {}}, {"u_stokes_2_29 (m/s)", {}},
                              {"u_stokes_2_30 (m/s)", {}}};
  for (const auto& p : s) {
    const double row[] = {p.viscosity,       p.capillary_number, p.general,     p.numerical, p.viscous_limit,
                          p.capillary_limit, p.stokes_2_24,      p.stokes_2_29, p.stokes_2_30};
    for (std::size_t i = 0; i < cols.size(); ++i) cols[i].values.push_back(row[i]);
  }
  if (!with_numerical) cols.erase(cols.begin() + 3);
  return cols;
}

}  // namespace wp::validation::ch2
