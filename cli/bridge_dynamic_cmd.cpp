// wetparticles bridge-dynamic: stretch a liquid bridge between two spheres to rupture with the
// axisymmetric two-phase Navier-Stokes (Cahn-Hilliard) solver (thesis section 4.5), starting
// from the exact Young-Laplace equilibrium; progress on stderr, VTK snapshots for ParaView.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "dynamic_bridge_vtk.hpp"
#include "parse.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"
#include "rupture/young_laplace_bridge.hpp"

namespace {

using namespace wp;
namespace dyn = rupture::dynamic;

constexpr double max_separation = 3.0;  // RuptureOptions' default: the run gives up past this gap / R

struct DynamicArgs {
  double volume = 0.1;
  std::string angles_deg = "30";
  double ca = 0.0;
  double we = 0.0;
  bool we_given = false;
  double bond = 0.0;
  double density_ratio = dyn::FlowParams{}.density_ratio;
  double viscosity_ratio = dyn::FlowParams{}.viscosity_ratio;
  std::string grid = "medium";
  double interface_cells = dyn::GridParams{}.cahn;
  double diffusion_length = dyn::FlowParams{}.diffusion_length;
  double slip_length = dyn::FlowParams{}.slip_length;
  std::string mobility_weight = "w";
  std::string mobility_scaling = "sharp-limit";
  std::string viscous = "explicit";
  std::string phase_advection = "van-leer";
  std::string volume_constraint = "shift";
  double initial_separation = 0.0;
  bool initial_separation_given = false;
  std::string snapshots, vtk;
  int progress_every = dyn::RuptureOptions{}.progress_every;
  bool json = false;
};

// coarse | medium | fine (the presets) or N: nr = N, nz = round(2 N / 3), as the presets' aspect.
dyn::GridParams parse_grid(const std::string& text) {
  if (text == "coarse") return dyn::grid_preset(dyn::GridLevel::coarse);
  if (text == "medium") return dyn::grid_preset(dyn::GridLevel::medium);
  if (text == "fine") return dyn::grid_preset(dyn::GridLevel::fine);
  long n = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), n);
  if (res.ec != std::errc{} || res.ptr != text.data() + text.size())
    throw core::InputError("grid: '" + text + "' is not coarse, medium, fine or a cell count N (nr = N, nz = round(2N/3))");
  core::require_range("grid", static_cast<double>(n), 12.0, 2048.0);  // nz >= 8, the solver's minimum
  dyn::GridParams g;
  g.nr = static_cast<int>(n);
  g.nz = static_cast<int>(std::lround(2.0 * static_cast<double>(n) / 3.0));
  return g;
}

// constant | w | w2: the Cahn-Hilliard mobility's face weight (1, w or w^2, w = (1 - phi_P^2)(1 - phi_N^2)).
dyn::MobilityWeight parse_mobility_weight(const std::string& text) {
  if (text == "constant") return dyn::MobilityWeight::constant;
  if (text == "w") return dyn::MobilityWeight::degenerate;
  if (text == "w2") return dyn::MobilityWeight::degenerate_squared;
  throw core::InputError("mobility_weight: '" + text + "' is not constant, w or w2");
}

// sharp-limit | fixed: what the mobility holds as eps changes (see dyn::MobilityScaling).
dyn::MobilityScaling parse_mobility_scaling(const std::string& text) {
  if (text == "sharp-limit") return dyn::MobilityScaling::sharp_limit;
  if (text == "fixed") return dyn::MobilityScaling::fixed;
  throw core::InputError("mobility_scaling: '" + text + "' is not sharp-limit or fixed");
}

// explicit | implicit: the viscous term's time integration (see dyn::ViscousScheme).
dyn::ViscousScheme parse_viscous(const std::string& text) {
  if (text == "explicit") return dyn::ViscousScheme::explicit_euler;
  if (text == "implicit") return dyn::ViscousScheme::implicit_euler;
  throw core::InputError("viscous: '" + text + "' is not explicit or implicit");
}

// van-leer | central: the face value of phi in its advective flux (see dyn::PhaseAdvection).
dyn::PhaseAdvection parse_phase_advection(const std::string& text) {
  if (text == "van-leer") return dyn::PhaseAdvection::van_leer;
  if (text == "central") return dyn::PhaseAdvection::central;
  throw core::InputError("phase_advection: '" + text + "' is not van-leer or central");
}

// none | shift: whether the sharp volume is held (see dyn::VolumeConstraint).
dyn::VolumeConstraint parse_volume_constraint(const std::string& text) {
  if (text == "none") return dyn::VolumeConstraint::none;
  if (text == "shift") return dyn::VolumeConstraint::interface_shift;
  throw core::InputError("volume_constraint: '" + text + "' is not none or shift");
}

// Gap values in (s0, max_separation], ascending.
std::vector<double> parse_snapshots(const std::string& text, double s0) {
  if (text.empty()) return {};
  auto s = cli::parse_list(text, "snapshots");
  for (double x : s)
    if (!(x > s0 && x <= max_separation))
      throw core::ParameterError("snapshot separation", core::format_value(x),
                                 "(initial_separation = " + core::format_value(s0) + ", " + core::format_value(max_separation) + "]");
  std::sort(s.begin(), s.end());
  return s;
}

// One line per `progress_every` steps; dt is the mean over the steps since the previous line
// (the callback sees the state only), the drift is that of the sharp (phi > 0) volume against
// the first state reported (the start).
std::function<void(const dyn::FlowState&)> progress_printer() {
  auto first = std::make_shared<std::optional<dyn::FlowState>>();
  auto prev = std::make_shared<dyn::FlowState>();
  return [first, prev](const dyn::FlowState& s) {
    if (!*first) *first = s;
    const long steps = s.step - prev->step;
    const double dt = steps > 0 ? (s.time - prev->time) / static_cast<double>(steps) : 0.0;
    std::cerr << fmt::format("step {:>7}  t {:<10.5g}  S {:<8.5f}  neck {:<8.5f}  volume drift {:<9.3e}  dt {:.3e}\n", s.step, s.time,
                             s.separation, s.neck_radius, std::abs(s.sharp_volume / (*first)->sharp_volume - 1.0), dt);
    *prev = s;
  };
}

void run(const DynamicArgs& a) {
  core::require_range("volume", a.volume, 0.0, 1.0, true, false);
  const auto [ti, tj] = cli::parse_pair(a.angles_deg, "contact_angle_i_deg", "contact_angle_j_deg");
  // (0, 90]: the start is a Young-Laplace equilibrium, which needs theta <= 90 deg.
  core::require_range("contact_angle_i_deg", ti, 0.0, 90.0, true, false);
  core::require_range("contact_angle_j_deg", tj, 0.0, 90.0, true, false);
  core::require_range("ca", a.ca, 0.0, 1e3, true, false);
  dyn::FlowParams flow;
  flow.ca = a.ca;
  flow.we = a.we;
  if (!a.we_given) {
    flow.we = dyn::thesis::water_weber(a.ca);
    core::require_range("we (Ca^2 / Oh^2 of water at R = 1 mm; give --we)", flow.we, 0.0, 1e4, true, false);
  }
  flow.bond = a.bond;
  flow.density_ratio = a.density_ratio;
  flow.viscosity_ratio = a.viscosity_ratio;
  core::require_range("diffusion_length", a.diffusion_length, 0.0, 1.0, true, false);
  flow.diffusion_length = a.diffusion_length;
  flow.slip_length = a.slip_length;  // validated with the flow: [0, 1]
  dyn::GridParams grid = parse_grid(a.grid);
  core::require_range("interface_cells", a.interface_cells, 0.5, dyn::kMaxCahn);
  grid.cahn = a.interface_cells;
  grid.mobility_weight = parse_mobility_weight(a.mobility_weight);
  grid.mobility_scaling = parse_mobility_scaling(a.mobility_scaling);
  grid.viscous = parse_viscous(a.viscous);
  grid.phase_advection = parse_phase_advection(a.phase_advection);
  grid.volume = parse_volume_constraint(a.volume_constraint);
  core::require_range("progress_every", a.progress_every, 1.0, 1e9);

  rupture::BridgeParams qs_params;
  qs_params.volume = a.volume;
  qs_params.contact_angle_i = core::deg_to_rad(ti);
  qs_params.contact_angle_j = core::deg_to_rad(tj);
  qs_params.bond = a.bond;
  const auto qs = rupture::YoungLaplaceBridge(qs_params).rupture();
  const double s0 = a.initial_separation_given ? a.initial_separation : 0.8 * qs.rupture_distance;
  if (!(s0 > 0.0 && s0 < qs.rupture_distance))
    throw core::ParameterError("initial_separation", core::format_value(s0),
                               "(0, quasi_static_rupture_distance = " + core::format_value(qs.rupture_distance) + ")");
  dyn::RuptureOptions opt;
  opt.max_separation = max_separation;
  opt.snapshot_separations = parse_snapshots(a.snapshots, s0);
  opt.progress_every = a.progress_every;

  const dyn::FlowCase c = dyn::sphere_bridge_case(a.volume, qs_params.contact_angle_i, qs_params.contact_angle_j, s0, flow, grid);
  opt.progress = progress_printer();
  std::cerr << fmt::format("bridge-dynamic: V {}, theta {}/{} deg, Ca {}, We {:.6g} ({}), Bo {}, grid {} x {}, S0 {:.5f} (quasi-static S* {:.5f})\n",
                           a.volume, ti, tj, flow.ca, flow.we, a.we_given ? "--we" : "Ca^2 / Oh^2 of water at R = 1 mm", flow.bond,
                           grid.nr, grid.nz, s0, qs.rupture_distance);

  const auto start = std::chrono::steady_clock::now();
  const dyn::DynamicRupture r = dyn::stretch_to_rupture(c, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json out;
  out["volume"] = a.volume;
  out["contact_angles_deg"] = {ti, tj};
  out["ca"] = flow.ca;
  out["we"] = flow.we;
  out["we_from"] = a.we_given ? "--we" : fmt::format("Ca^2 / Oh^2, water at R = 1 mm (Oh = {:.4g})", dyn::thesis::water_ohnesorge());
  out["bond"] = flow.bond;
  out["density_ratio"] = flow.density_ratio;
  out["viscosity_ratio"] = flow.viscosity_ratio;
  out["nr"] = grid.nr;
  out["nz"] = grid.nz;
  const double eps = grid.cahn * grid.r_out / grid.nr;
  out["interface_width"] = eps;
  out["diffusion_length"] = flow.diffusion_length;
  out["slip_length"] = flow.slip_length;
  out["mobility_weight"] = a.mobility_weight;
  out["mobility_scaling"] = a.mobility_scaling;
  out["mobility"] = dyn::mobility(flow, grid, eps);
  out["viscous"] = a.viscous;
  out["phase_advection"] = a.phase_advection;
  out["volume_constraint"] = a.volume_constraint;
  out["initial_separation"] = s0;
  out["quasi_static_rupture_distance"] = qs.rupture_distance;
  out["quasi_static_transfer_fraction"] = qs.transfer_fraction;
  out["rupture_distance"] = r.rupture_distance;
  out["transfer_fraction"] = r.transfer_fraction;
  out["neck_z"] = r.neck_z;
  out["volume_drift"] = r.volume_drift;
  out["integral_drift"] = r.integral_drift;
  out["cells"] = r.cells;
  out["steps"] = r.steps;
  out["wall_seconds"] = wall;
  auto snaps = nlohmann::json::array();
  for (const auto& s : r.snapshots) snaps.push_back(s.state.separation);
  out["snapshot_separations"] = snaps;
  if (!a.vtk.empty()) {
    auto files = nlohmann::json::array();
    for (const auto& s : r.snapshots) files.push_back(cli::write_dynamic_bridge_vtk(s, a.vtk).string());
    out["vtk_files"] = files;
  }
  cli::print_result(out, a.json);
}

void add_bridge_dynamic(CLI::App& app) {
  auto* sub = app.add_subcommand("bridge-dynamic",
                                 "Stretch a liquid bridge between two spheres to rupture: axisymmetric two-phase Navier-Stokes "
                                 "(Cahn-Hilliard), from the Young-Laplace equilibrium (Chapter 4.5)");
  auto a = std::make_shared<DynamicArgs>();
  sub->add_option("--volume", a->volume, "Bridge volume V_b / R^3, (0, 1]")->capture_default_str();
  sub->add_option("--contact-angles-deg", a->angles_deg, "theta_i[,theta_j] in degrees, (0, 90]")->capture_default_str();
  sub->add_option("--ca", a->ca, "Capillary number mu_l v / sigma, (0, 1000] (Table 4-1: 1.4e-5)")->required();
  auto* we = sub->add_option("--we", a->we,
                             "Weber number rho_l v^2 R / sigma, (0, 1e4]; default Ca^2 / Oh^2 of water at R = 1 mm (Table 4-1's liquid and size)");
  sub->add_option("--bond", a->bond, "Bond number rho_l g R^2 / sigma, [-5, 5]; > 0: gravity from sphere i (lower) toward j")
      ->capture_default_str();
  sub->add_option("--density-ratio", a->density_ratio, "rho_gas / rho_liquid, (0, 1]; default air over water")->capture_default_str();
  sub->add_option("--viscosity-ratio", a->viscosity_ratio, "mu_gas / mu_liquid, (0, 1]; default air over water")->capture_default_str();
  sub->add_option("--grid", a->grid, "coarse, medium, fine or N (nr = N, nz = round(2N/3), N in [12, 2048])")->capture_default_str();
  sub->add_option("--interface-cells", a->interface_cells,
                  fmt::format("Interface width eps in radial cells, [0.5, {}] (hold eps / R fixed across grids for a "
                              "grid study)",
                              dyn::kMaxCahn))
      ->capture_default_str();
  sub->add_option("--slip-length", a->slip_length, "Navier slip length l_s / R on the spheres, [0, 1]; 0: no slip")
      ->capture_default_str();
  sub->add_option(
         "--diffusion-length", a->diffusion_length,
         fmt::format("Cahn-Hilliard diffusion length l_d / R, (0, 1], at eps = {} R: the mobility is l_d^2 / Ca there",
                     dyn::kMobilityReferenceWidth))
      ->capture_default_str();
  sub->add_option("--mobility-weight", a->mobility_weight,
                  "constant, w or w2: the mobility's face weight, w = (1 - phi_P^2)(1 - phi_N^2)")
      ->capture_default_str();
  sub->add_option(
         "--mobility-scaling", a->mobility_scaling,
         "sharp-limit or fixed: hold the sharp-interface limit's transport (M, or M eps for w and w2) or M itself "
         "as eps changes")
      ->capture_default_str();
  sub->add_option("--viscous", a->viscous,
                  "explicit or implicit viscous term (implicit drops the viscous step limit: for We << Ca)")
      ->capture_default_str();
  sub->add_option(
         "--phase-advection", a->phase_advection,
         "van-leer or central: the face value of phi in its advective flux (limited upwind, or the cells' mean)")
      ->capture_default_str();
  sub->add_option("--volume-constraint", a->volume_constraint,
                  "none or shift: hold the sharp (phi > 0) volume by a uniform normal shift of the interface every step")
      ->capture_default_str();
  auto* s0 = sub->add_option("--initial-separation", a->initial_separation,
                             "Starting gap S0 / R, (0, quasi-static S*); default 0.8 x the quasi-static rupture distance");
  sub->add_option("--snapshots", a->snapshots, "S1,S2,...: gaps / R at which to record snapshots, each in (S0, 3]");
  sub->add_option("--vtk", a->vtk, "Write each snapshot and the last state before rupture as DIR/bridge_S<gap>.vtk");
  sub->add_option("--progress-every", a->progress_every, "Steps between progress lines on stderr")->capture_default_str();
  sub->add_flag("--json", a->json, "Print JSON");
  sub->callback([a, we, s0] {
    a->we_given = we->count() > 0;
    a->initial_separation_given = s0->count() > 0;
    run(*a);
  });
}

const cli::CommandRegistrar reg("bridge-dynamic", add_bridge_dynamic);

}  // namespace
