// The bed DEM's contact law and integrator: energy, momentum, restitution, walls, skin independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bed/dem.hpp"
#include "bed/dem_binary.hpp"
#include "bed/positions.hpp"
#include "collision/energy_model.hpp"
#include "core/tolerance.hpp"

using namespace wp;

namespace {

// A small settling bed: 12 x 25 lattice (as data/settle, 6 mm apart) in a 0.075 m wide box.
bed::Dem small_bed(bed::DemParams p, int rows = 25) {
  bed::Lattice l;
  l.columns = 12;
  l.rows = rows;
  p.box.width = 0.075;
  const auto pos = bed::lattice_positions(l);
  return bed::Dem(p, bed::make_spheres(pos.x, pos.y, 2e-3, 2700.0));
}

double total_energy(const bed::Dem& d) { return d.kinetic_energy() + d.potential_energy() + d.spring_energy(); }

}  // namespace

TEST(BedDem, ElasticFrictionlessBedKeepsItsEnergy) {
  // e = 1 everywhere, mu = 0: no dissipation; symplectic Euler keeps the energy bounded (it
  // oscillates within O(dt) of the start, no drift), over 0.4 s = 30000 steps of falling and colliding.
  bed::DemParams p;
  p.contact.restitution = 1.0;
  p.contact.wall_restitution = 1.0;
  p.contact.friction = 0.0;
  bed::Dem d = small_bed(p, 10);
  const double dt = d.stable_time_step();
  const double e0 = total_energy(d);
  const double scale = e0 - 0.0;  // potential energy measured from the floor: all of it can become kinetic
  double worst = 0.0;
  for (int k = 0; k < 30000; ++k) {
    d.step(dt);
    if (k % 100 == 0) worst = std::max(worst, std::abs(total_energy(d) - e0) / scale);
  }
  EXPECT_GT(d.impact_stats().impacts, 1000);  // it really collided
  EXPECT_GT(d.kinetic_energy(), 0.05 * e0);    // and still moves: nothing dissipated
  EXPECT_LT(worst, 2e-3);
}

TEST(BedDem, FrictionOnlyRemovesEnergy) {
  // e = 1 but mu = 0.3: sliding dissipates, so the energy may fall but never rise (beyond the O(dt) oscillation).
  bed::DemParams p;
  p.contact.restitution = 1.0;
  p.contact.friction = 0.3;
  bed::Dem d = small_bed(p, 10);
  const double dt = d.stable_time_step();
  const double e0 = total_energy(d);
  double highest = 0.0;
  for (int k = 0; k < 20000; ++k) {
    d.step(dt);
    if (k % 100 == 0) highest = std::max(highest, total_energy(d));
  }
  EXPECT_LT(highest, e0 * (1.0 + 2e-3));
  EXPECT_LT(total_energy(d), 0.99 * e0);
}

TEST(BedDem, BinaryCollisionConservesMomentumWithUnequalMasses) {
  bed::DemParams p;
  p.gravity = 0.0;
  p.contact.restitution = 0.7;
  bed::Particles q = bed::make_spheres({0.07, 0.0752}, {0.45, 0.4501}, 2e-3, 2700.0);  // off-centre: spin too
  q.radius[1] = 3e-3;
  q.mass[1] = 4.0 / 3.0 * 3.141592653589793 * 27e-9 * 2700.0;
  q.inertia[1] = 0.4 * q.mass[1] * 9e-6;
  q.vx = {0.4, -0.3};
  q.vy = {0.05, 0.0};
  bed::Dem d(p, q);
  const auto& s = d.particles();
  const double px0 = s.mass[0] * s.vx[0] + s.mass[1] * s.vx[1], py0 = s.mass[0] * s.vy[0] + s.mass[1] * s.vy[1];
  for (int k = 0; k < 3000; ++k) d.step(d.stable_time_step());
  EXPECT_EQ(d.impact_stats().impacts, 1);
  EXPECT_GT(std::abs(s.omega[0]), 0.0);  // the oblique contact did load the tangential spring
  const double px = s.mass[0] * s.vx[0] + s.mass[1] * s.vx[1], py = s.mass[0] * s.vy[0] + s.mass[1] * s.vy[1];
  EXPECT_NEAR(px, px0, 1e-15);
  EXPECT_NEAR(py, py0, 1e-15);
}

TEST(BedDem, DryRestitutionIsReproducedAndConverges) {
  bed::DemParams p;
  p.gravity = 0.0;
  const double pi = 3.141592653589793, m_eff = 0.5 * 4.0 / 3.0 * pi * 8e-9 * 2700.0;
  for (const double e : {0.3, 0.9, 0.95}) {
    p.contact.restitution = e;
    const double dt = bed::Dem(p, bed::make_spheres({0.05}, {0.4}, 2e-3, 2700.0)).stable_time_step();
    auto error = [&](double v, double f) { return bed::binary_collision(p, 2e-3, 2700.0, v, dt / f).restitution - e; };
    for (const double v : {0.05, 1.0}) {
      const auto coarse = bed::binary_collision(p, 2e-3, 2700.0, v, dt);
      EXPECT_EQ(coarse.contact_restitution, e);
      if (e > 0.5) {
        // at MFIX's step within 1 %, and first order in dt: the error quarters from dt/4 to dt/16
        EXPECT_NEAR(coarse.restitution, e, 0.01 * e) << "e = " << e << ", v = " << v;
        EXPECT_GT(error(v, 4) / error(v, 16), 3.0) << "e = " << e << ", v = " << v;
        EXPECT_LT(error(v, 4) / error(v, 16), 5.5) << "e = " << e << ", v = " << v;
      } else {
        // heavy damping: the step at which the contact ends adds an error of O(dt) whose sign and
        // size depend on the phase; its envelope still falls as dt (16x from dt..dt/2 to dt/16..dt/32)
        const double coarse_err = std::max(std::abs(error(v, 1)), std::abs(error(v, 2)));
        const double fine_err = std::max(std::abs(error(v, 16)), std::abs(error(v, 32)));
        EXPECT_LT(fine_err, coarse_err / 8.0) << "e = " << e << ", v = " << v;
      }
      // linear spring-dashpot: the contact lasts t_coll = pi / omega_d = pi sqrt(m_eff/k_n) sqrt(1 + ln^2 e / pi^2)
      const double le = std::log(e);
      const double t_coll = pi * std::sqrt(m_eff / p.contact.kn) * std::sqrt(1.0 + le * le / (pi * pi));
      const auto fine = bed::binary_collision(p, 2e-3, 2700.0, v, dt / 16.0);
      EXPECT_NEAR(fine.restitution, e, 3e-3 * e);
      EXPECT_NEAR(fine.contact_time, t_coll, 0.01 * t_coll);
    }
  }
}

TEST(BedDem, WetContactTakesChapter2RestitutionAtFirstTouch) {
  collision::CollisionParams c;
  c.radius = 2.1e-3;
  c.density = 2470.0;
  c.viscosity = 0.01;
  c.film = 1e-4;
  c.restitution = 0.95;
  c.final_separation = collision::FinalSeparation::film;
  const collision::Collision model(c);
  bed::DemParams p;
  p.gravity = 0.0;
  p.contact.wet = model;
  const double dt = bed::Dem(p, bed::make_spheres({0.05}, {0.4}, 2.1e-3, 2470.0)).stable_time_step();
  for (const double v : {0.3, 1.0}) {
    const auto r = bed::binary_collision(p, 2.1e-3, 2470.0, v, dt / 10.0);
    const double expected = collision::wet_restitution(model, 0.5 * v);
    EXPECT_DOUBLE_EQ(r.contact_restitution, expected);
    EXPECT_NEAR(r.restitution, expected, 0.005 * expected);
  }
  // below the critical velocity the floor 0.001 applies
  const auto slow = bed::binary_collision(p, 2.1e-3, 2470.0, collision::critical_velocity(model), dt);
  EXPECT_EQ(slow.contact_restitution, 0.001);
}

TEST(BedDem, ImpactStatisticsCountNewContacts) {
  bed::DemParams p;
  p.gravity = 0.0;
  const auto r = bed::binary_collision(p, 2e-3, 2700.0, 0.4, 1e-5);
  EXPECT_EQ(r.contact_restitution, 0.95);
  bed::Particles q = bed::make_spheres({0.07, 0.07401}, {0.45, 0.45}, 2e-3, 2700.0);
  q.vx = {0.2, -0.2};
  bed::Dem d(p, q);
  for (int k = 0; k < 2000; ++k) d.step(1e-5);
  EXPECT_EQ(d.impact_stats().impacts, 1);
  EXPECT_NEAR(d.impact_stats().sum_normal_velocity, 0.4, 1e-12);  // no force before the first touch
  EXPECT_EQ(d.impact_stats().sum_restitution, 0.95);
  d.reset_impact_stats();
  EXPECT_EQ(d.impact_stats().impacts, 0);
}

TEST(BedDem, SettlingStaysInsideTheBoxWithSmallWallOverlaps) {
  bed::DemParams p;  // MFIX's case: k_n 1000 N/m, e 0.95 between particles, walls e = 1, mu 0.1
  bed::Dem d = small_bed(p);
  const double dt = d.stable_time_step();
  const auto& s = d.particles();
  const double r = 2e-3, width = d.params().box.width, height = d.params().box.height;
  auto wall_overlap = [&] {
    double worst = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      worst = std::max({worst, r - s.x[i], s.x[i] + r - width, r - s.y[i], s.y[i] + r - height});
    return worst;
  };
  // Bound while falling: the fastest particle (dropped from the top row, v = sqrt(2 g y_max)) meeting
  // a wall elastically (m_eff = m) overlaps at most v sqrt(m / k_n) (about 0.25 r here).
  const double y_max = *std::max_element(s.y.begin(), s.y.end());
  const double bound = std::sqrt(2.0 * 9.81 * y_max) * std::sqrt(s.mass[0] / p.contact.kn);
  double worst = 0.0;
  for (int k = 0; k < 40000; ++k) {
    d.step(dt);
    worst = std::max(worst, wall_overlap());
  }
  EXPECT_LT(worst, bound);
  EXPECT_LT(worst, 0.3 * r);
  EXPECT_LT(d.kinetic_energy(), 1e-5 * d.potential_energy());  // settled
  // At rest: the weight of a 25-particle column, 25 m g / k_n, is 1.1 % of r; force chains in the
  // disordered pile concentrate it a few times over (3.4 % measured). "A small fraction": 5 %.
  EXPECT_LT(wall_overlap(), 0.05 * r);
}

TEST(BedDem, ResultsDoNotDependOnTheNeighbourSkin) {
  // Pairs sorted by (i, j) and summed only when touching: the skin changes when lists are
  // rebuilt and how long they are, never a bit of the result.
  bed::DemParams a, b;
  b.neighbour_skin = 0.6;
  bed::Dem da = small_bed(a, 8), db = small_bed(b, 8);
  for (int k = 0; k < 6000; ++k) {
    da.step(1.3e-5);
    db.step(1.3e-5);
  }
  EXPECT_LT(db.neighbour_builds(), da.neighbour_builds());
  EXPECT_TRUE(da.particles().x == db.particles().x);
  EXPECT_TRUE(da.particles().vy == db.particles().vy);
  EXPECT_TRUE(da.particles().omega == db.particles().omega);
}

TEST(BedDem, StableStepIsMfixsCollisionTimeOverFifty) {
  bed::DemParams p;  // k_n 1000, e 0.95 pairs (m_eff = m/2), e 1 walls (m_eff = m)
  const bed::Dem d(p, bed::make_spheres({0.05}, {0.4}, 2e-3, 2700.0));
  const double m = 4.0 / 3.0 * 3.141592653589793 * 8e-9 * 2700.0, le = std::log(0.95), pi = 3.141592653589793;
  const double eta = 2.0 * std::sqrt(0.5 * m * 1000.0) * std::abs(le) / std::sqrt(pi * pi + le * le);  // 5-10
  const double t_coll = pi / std::sqrt(1000.0 / (0.5 * m) - eta * eta / (4.0 * 0.25 * m * m));
  EXPECT_NEAR(d.stable_time_step(), t_coll / 50.0, 1e-12 * t_coll);
  EXPECT_NEAR(d.stable_time_step(), 1.34e-5, 0.005e-5);  // data/mfix-fluid-bed-2d.md: "about 1.34e-5 s"
  EXPECT_GT(d.max_time_step(), 10.0 * d.stable_time_step());
}

#include "bed/dem_contact.hpp"

TEST(BedDemContact, KernelsMatchTheirDefinitions) {
  namespace c = bed::contact;
  const double pi = 3.141592653589793;
  EXPECT_EQ(c::dashpot_factor(1.0), 0.0);                 // e = 1: no dashpot
  EXPECT_NEAR(c::dashpot_factor(1e-300), 2.0, 0.01);      // e -> 0: critical damping 2 sqrt(m k)
  EXPECT_NEAR(c::normal_dashpot(0.5, 2e-4, 1000.0), 2.0 * std::sqrt(0.2) * std::log(2.0) / std::sqrt(pi * pi + std::log(2.0) * std::log(2.0)), 1e-15);
  EXPECT_DOUBLE_EQ(c::collision_time(1000.0, 2e-4, 1.0), pi * std::sqrt(2e-4 / 1000.0));
  EXPECT_DOUBLE_EQ(c::effective_mass(2.0, 2.0), 1.0);
  // sticking: the spring grows by dt v_t and pulls back
  double xi = 0.0;
  EXPECT_DOUBLE_EQ(c::tangential_force(xi, 1e-3, 1.0, 100.0, 0.01, 0.0, 0.5, 1e-3), -1e-4);
  EXPECT_DOUBLE_EQ(xi, 1e-6);
  // sliding: cut to mu |f_n| against the motion, spring reset to mu |f_n| / k_t
  xi = 0.0;
  EXPECT_DOUBLE_EQ(c::tangential_force(xi, 10.0, -1.0, 100.0, 0.01, 0.0, 0.5, 1e-3), -0.5);
  EXPECT_DOUBLE_EQ(xi, 0.005);
}

TEST(BedDem, WallRestitutionUsesTheParticleMass) {
  // A wall is a contact with m_eff = m: a particle thrown at the floor comes back at e_w times its speed.
  bed::DemParams p;
  p.gravity = 0.0;
  p.contact.wall_restitution = 0.8;
  bed::Particles q = bed::make_spheres({0.05}, {0.0021}, 2e-3, 2700.0);
  q.vy[0] = -0.5;
  bed::Dem d(p, q);
  const double t_wall = bed::contact::collision_time(p.contact.kn, q.mass[0], 0.8);
  for (int k = 0; k < 2000 && (d.particles().vy[0] <= 0.0 || d.wall_contacts() > 0); ++k) d.step(t_wall / 400.0);
  EXPECT_EQ(d.wall_contacts(), 0);
  EXPECT_NEAR(d.particles().vy[0], 0.4, 0.4 * 5e-3);
  EXPECT_EQ(d.impact_stats().impacts, 0);  // walls are not counted as impacts
}
