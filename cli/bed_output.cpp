#include "bed_output.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "framework/csv.hpp"

namespace wp::cli {

void write_bed_vtk(const bed::BedRun& run, const std::filesystem::path& dir, const std::string& tag) {
  std::filesystem::create_directories(dir);
  const auto& p = run.dem().particles();
  std::string s = fmt::format("# vtk DataFile Version 3.0\nwetparticles bed particles t = {} s\nASCII\nDATASET POLYDATA\nPOINTS {} double\n",
                              run.time(), p.size());
  for (std::size_t k = 0; k < p.size(); ++k) s += fmt::format("{} {} 0\n", p.x[k], p.y[k]);
  s += fmt::format("VERTICES {} {}\n", p.size(), 2 * p.size());
  for (std::size_t k = 0; k < p.size(); ++k) s += fmt::format("1 {}\n", k);
  s += fmt::format("POINT_DATA {}\nSCALARS radius double 1\nLOOKUP_TABLE default\n", p.size());
  for (std::size_t k = 0; k < p.size(); ++k) s += fmt::format("{}\n", p.radius[k]);
  s += "VECTORS velocity double\n";
  for (std::size_t k = 0; k < p.size(); ++k) s += fmt::format("{} {} 0\n", p.vx[k], p.vy[k]);
  core::write_file_atomic(dir / ("particles_" + tag + ".vtk"), s);

  const auto& g = run.gas();
  const int nx = g.grid().nx, ny = g.grid().ny;
  std::string v = fmt::format("# vtk DataFile Version 3.0\nwetparticles bed gas t = {} s\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS {} {} 1\n",
                              run.time(), nx + 1, ny + 1);
  v += fmt::format("X_COORDINATES {} double\n", nx + 1);
  for (int i = 0; i <= nx; ++i) v += fmt::format("{} ", i * g.grid().dx());
  v += fmt::format("\nY_COORDINATES {} double\n", ny + 1);
  for (int j = 0; j <= ny; ++j) v += fmt::format("{} ", j * g.grid().dy());
  v += "\nZ_COORDINATES 1 double\n0\n";
  const auto n = static_cast<std::size_t>(nx * ny);
  v += fmt::format("CELL_DATA {}\nSCALARS voidage double 1\nLOOKUP_TABLE default\n", n);
  for (double e : run.coupling().voidage()) v += fmt::format("{}\n", e);
  v += "SCALARS pressure double 1\nLOOKUP_TABLE default\n";
  for (double x : g.pressure()) v += fmt::format("{}\n", x);
  v += "VECTORS gas_velocity double\n";
  for (std::size_t c = 0; c < n; ++c) v += fmt::format("{} {} 0\n", g.centre_u()[c], g.centre_v()[c]);
  core::write_file_atomic(dir / ("gas_" + tag + ".vtk"), v);
}

void write_bed_snapshot(const bed::BedRun& run, const std::filesystem::path& dir, const std::string& tag) {
  std::filesystem::create_directories(dir);
  const auto& p = run.dem().particles();
  const auto csv = dir / ("snapshot_" + tag + ".csv");
  validation::write_csv(csv, {{"x (m)", p.x}, {"y (m)", p.y}, {"r (m)", p.radius}});
  const nlohmann::json spec = nlohmann::json::array({{{"png", (dir / ("snapshot_" + tag + ".png")).string()},
                                                      {"title", fmt::format("particle positions, t = {} s", run.time())},
                                                      {"xlabel", "x (m)"},
                                                      {"ylabel", "y (m)"},
                                                      {"logx", false},
                                                      {"logy", false},
                                                      {"series", nlohmann::json::array({{{"label", ""},
                                                                                         {"csv", csv.string()},
                                                                                         {"x", "x (m)"},
                                                                                         {"y", "y (m)"},
                                                                                         {"style", "points"}}})}}});
  const auto spec_file = dir / ("snapshot_" + tag + ".plot.json");
  core::write_file_atomic(spec_file, spec.dump());
  const std::string cmd = std::string(WP_PYTHON) + " '" + std::string(WP_PLOT_SCRIPT) + "' '" + spec_file.string() + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "warning: plotting the snapshot failed (" << cmd << ")\n";
  std::filesystem::remove(spec_file);
}

}  // namespace wp::cli
