#pragma once
// The Chapter 5 driver: the time loop of the coupled bed, its statistics and its restart state.
// Order as MFIX-DEM: the particles settle for settle_steps DEM steps with no gas; then each fluid
// step is one gas solve (with the voidage and drag of the particles at its start) followed by
// the DEM sub-steps with the gas frozen, voidage and drag re-evaluated at every sub-step; the
// sub-step is dem_dt (t_coll/50 by default) and the last one is shortened to land on the fluid time.
//
// Statistics (the thesis is not explicit, 5.3; this is our definition):
//   mean_bed_height          time average over the fluid steps ending in (average_from, time] of
//                            H(t) = (1/N_p) sum y_i (5-16)
//   mean_wet_restitution     mean of e' over the particle-particle impacts (contacts begun) in
//                            that window, walls excluded (dem.hpp: e' fixed at first touch)
//   mean_collision_velocity  mean over the same impacts of the normal relative velocity at first
//                            touch, v_n = (v_i - v_j) . n (twice the Chapter 2 u0)
// Time t = 0 is the moment the gas is switched on (after the settling steps).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bed/coupling.hpp"
#include "bed/dem.hpp"
#include "bed/gas.hpp"

namespace wp::bed {

struct RunParams {
  double time = 20.0;          // simulated time with gas, s (Table 5-2)
  double average_from = 5.0;   // start of the averaging window, s (5.2.4: t_i = 5 s)
  int settle_steps = 500;      // DEM steps without gas before the gas is switched on (MFIX NFACTOR)
  double dem_dt = 0.0;         // DEM sub-step, s; 0 = the DEM's stable_time_step() (t_coll / 50)
  double series_interval = 0.01;  // time between rows of the time series, s (a multiple of the fluid step)
};

struct SeriesPoint {
  double time;            // s
  double mean_height;     // H(t), m (5-16)
  double kinetic_energy;  // J
  double pressure_drop;   // mean P of the bottom row minus the outlet P = 0, Pa
  int gas_iterations;     // SIMPLE iterations of that fluid step
};

struct BedResult {
  double mean_bed_height = 0.0;          // m
  double mean_wet_restitution = 0.0;     // NaN if no impact in the window
  double mean_collision_velocity = 0.0;  // m/s, NaN if no impact in the window
  long impacts = 0;
  long fluid_steps = 0, dem_steps = 0;
  double particle_steps = 0.0;           // particles x DEM steps (settling included)
  double mean_gas_iterations = 0.0;
  long unconverged_gas_steps = 0;        // steps that hit max_iterations
  double mean_pressure_drop = 0.0;       // Pa, time average over the window
  // Change of the particles' vertical momentum sum m v_y over the window divided by its length (N):
  // the part of the time-averaged gas force that went into accelerating the bed, not carrying it.
  double momentum_rate = 0.0;
};

class BedRun {
public:
  // Takes the validated DEM, gas and run settings and the particles at their initial positions.
  BedRun(const DemParams& dem, Particles particles, const GasParams& gas, const RunParams& run);

  bool done() const { return step_ >= total_steps_; }
  void advance();           // one fluid step (the settling steps first, on the first call)
  void run_to_end() {
    while (!done()) advance();
  }
  double time() const { return static_cast<double>(step_) * gas_.params().dt; }
  double end_time() const { return static_cast<double>(total_steps_) * gas_.params().dt; }
  long fluid_step() const { return step_; }
  long total_fluid_steps() const { return total_steps_; }
  int substeps() const { return static_cast<int>(sub_dt_.size()); }

  BedResult result() const;
  const std::vector<SeriesPoint>& series() const { return series_; }
  const Dem& dem() const { return dem_; }
  const Gas& gas() const { return gas_; }
  const Coupling& coupling() const { return coupling_; }
  const RunParams& run_params() const { return run_; }

  // The whole state (binary; bitwise: a restored run continues exactly as the saved one would).
  // restore throws core::InputError if the data are not a checkpoint of a run with the same
  // particle count and grid.
  std::string checkpoint() const;
  void restore(const std::string& data);

private:
  Dem dem_;
  Gas gas_;
  Coupling coupling_;
  RunParams run_;
  GasSources sources_;
  std::vector<double> sub_dt_;
  long step_ = 0, total_steps_ = 0, average_step_ = 0, series_every_ = 1;
  bool settled_ = false;
  double sum_height_ = 0.0, sum_dp_ = 0.0, momentum_start_ = 0.0;
  long samples_ = 0, gas_iterations_ = 0, unconverged_ = 0;
  std::vector<SeriesPoint> series_;
  double mean_height() const;
  double pressure_drop() const;
  double vertical_momentum() const;
};

}  // namespace wp::bed
