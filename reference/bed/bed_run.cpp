#include "bed/bed_run.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/error.hpp"
#include "core/validate.hpp"

namespace wp::bed {

namespace {
constexpr char magic[8] = {'W', 'P', 'B', 'E', 'D', '0', '0', '2'};

long steps_of(double t, double dt) { return std::lround(t / dt); }

template <class T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::istream& in, T& v) {
  in.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!in) throw core::InputError("bed checkpoint: truncated");
}

void validate(const RunParams& r, double fluid_dt) {
  core::require_positive("time", r.time);
  core::require_range("average_from", r.average_from, 0.0, r.time, false, true);
  core::require_range("settle_steps", r.settle_steps, 0, 1e9);
  core::require_non_negative("dem_dt", r.dem_dt);
  core::require_range("dem_dt", r.dem_dt, 0.0, fluid_dt);
  core::require_positive("series_interval", r.series_interval);
  if (steps_of(r.time, fluid_dt) < 1)
    throw core::ParameterError("time", core::format_value(r.time), "at least one fluid step (>= " +
                                                                       core::format_value(fluid_dt) + " s)");
}
}  // namespace

BedRun::BedRun(const DemParams& dem, Particles particles, const GasParams& gas, const RunParams& run)
    : dem_(dem, std::move(particles)), gas_(gas), coupling_(gas, dem_.particles().radius), run_(run) {
  const double dtf = gas_.params().dt;
  validate(run_, dtf);
  total_steps_ = steps_of(run_.time, dtf);
  average_step_ = steps_of(run_.average_from, dtf);
  series_every_ = std::max(1L, steps_of(run_.series_interval, dtf));
  const double dtd = run_.dem_dt > 0.0 ? run_.dem_dt : dem_.stable_time_step();
  // Equal sub-steps of dtd; the last one shortened so that the sub-steps sum to the fluid step.
  const auto full = static_cast<long>(std::floor(dtf / dtd));
  sub_dt_.assign(static_cast<std::size_t>(full), dtd);
  const double rest = dtf - static_cast<double>(full) * dtd;
  if (rest > 1e-9 * dtf) sub_dt_.push_back(rest);
  if (sub_dt_.empty()) sub_dt_.push_back(dtf);
  const auto n = dem_.particles().size();
  dem_.particles().efx.assign(n, 0.0);
  dem_.particles().efy.assign(n, 0.0);
}

void BedRun::advance() {
  if (done()) return;
  Particles& p = dem_.particles();
  if (!settled_) {
    // Settling: DEM only, no gas forces (MFIX switches the coupling on after NFACTOR steps).
    std::fill(p.efx.begin(), p.efx.end(), 0.0);
    std::fill(p.efy.begin(), p.efy.end(), 0.0);
    for (int k = 0; k < run_.settle_steps; ++k) dem_.step(sub_dt_.front());
    settled_ = true;
  }
  if (step_ == average_step_) {
    dem_.reset_impact_stats();
    momentum_start_ = vertical_momentum();
  }
  // One gas solve with the voidage and the drag reaction of the particles as they are now.
  coupling_.update(gas_, p, &sources_);
  const GasStepInfo info = gas_.step(coupling_.voidage(), sources_);
  gas_iterations_ += info.iterations;
  if (!info.converged) ++unconverged_;
  // DEM sub-steps with the gas frozen; voidage and drag re-evaluated each time.
  for (double dt : sub_dt_) {
    coupling_.update(gas_, p);
    dem_.step(dt);
  }
  ++step_;
  const double h = mean_height();
  if (step_ > average_step_) {
    sum_height_ += h;
    sum_dp_ += pressure_drop();
    ++samples_;
  }
  if (step_ % series_every_ == 0 || step_ == total_steps_)
    series_.push_back({time(), h, dem_.kinetic_energy(), pressure_drop(), info.iterations});
}

double BedRun::mean_height() const {
  const auto& y = dem_.particles().y;
  return std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
}

double BedRun::vertical_momentum() const {
  const Particles& p = dem_.particles();
  double s = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) s += p.mass[k] * p.vy[k];
  return s;
}

double BedRun::pressure_drop() const {
  const int nx = gas_.grid().nx;
  double s = 0.0;
  for (int i = 0; i < nx; ++i) s += gas_.pressure(i, 0);
  return s / nx;
}

BedResult BedRun::result() const {
  BedResult r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.mean_bed_height = samples_ > 0 ? sum_height_ / static_cast<double>(samples_) : nan;
  r.mean_pressure_drop = samples_ > 0 ? sum_dp_ / static_cast<double>(samples_) : nan;
  r.momentum_rate = samples_ > 0 ? (vertical_momentum() - momentum_start_) / (static_cast<double>(samples_) * gas_.params().dt) : nan;
  const ImpactStats& s = dem_.impact_stats();
  r.impacts = s.impacts;
  r.mean_wet_restitution = s.impacts > 0 ? s.sum_restitution / static_cast<double>(s.impacts) : nan;
  r.mean_collision_velocity = s.impacts > 0 ? s.sum_normal_velocity / static_cast<double>(s.impacts) : nan;
  r.fluid_steps = step_;
  r.dem_steps = dem_.steps();
  r.particle_steps = static_cast<double>(dem_.steps()) * static_cast<double>(dem_.particles().size());
  r.mean_gas_iterations = step_ > 0 ? static_cast<double>(gas_iterations_) / static_cast<double>(step_) : 0.0;
  r.unconverged_gas_steps = unconverged_;
  return r;
}

std::string BedRun::checkpoint() const {
  std::ostringstream out(std::ios::binary);
  out.write(magic, sizeof magic);
  put(out, static_cast<std::uint64_t>(dem_.particles().size()));
  put(out, gas_.grid().nx);
  put(out, gas_.grid().ny);
  put(out, total_steps_);
  put(out, average_step_);
  put(out, step_);
  put(out, static_cast<char>(settled_));
  put(out, sum_height_);
  put(out, sum_dp_);
  put(out, momentum_start_);
  put(out, samples_);
  put(out, gas_iterations_);
  put(out, unconverged_);
  put(out, static_cast<std::uint64_t>(series_.size()));
  for (const SeriesPoint& s : series_) {  // field by field: no padding bytes in the file
    put(out, s.time);
    put(out, s.mean_height);
    put(out, s.kinetic_energy);
    put(out, s.pressure_drop);
    put(out, s.gas_iterations);
  }
  gas_.save(out);
  dem_.save(out);
  return out.str();
}

void BedRun::restore(const std::string& data) {
  std::istringstream in(data, std::ios::binary);
  char m[sizeof magic];
  in.read(m, sizeof m);
  if (!in || !std::equal(m, m + sizeof m, magic)) throw core::InputError("bed checkpoint: not a wetparticles bed checkpoint");
  std::uint64_t n = 0;
  int nx = 0, ny = 0;
  long total = 0, average = 0;
  get(in, n);
  get(in, nx);
  get(in, ny);
  get(in, total);
  get(in, average);
  if (n != dem_.particles().size() || nx != gas_.grid().nx || ny != gas_.grid().ny || total != total_steps_ ||
      average != average_step_)
    throw core::InputError("bed checkpoint: written by a run with other particles, grid or run length or averaging window");
  char settled = 0;
  get(in, step_);
  get(in, settled);
  settled_ = settled != 0;
  get(in, sum_height_);
  get(in, sum_dp_);
  get(in, momentum_start_);
  get(in, samples_);
  get(in, gas_iterations_);
  get(in, unconverged_);
  std::uint64_t ns = 0;
  get(in, ns);
  if (ns > static_cast<std::uint64_t>(total_steps_) + 1) throw core::InputError("bed checkpoint: corrupt time series");
  series_.resize(ns);
  for (SeriesPoint& s : series_) {
    get(in, s.time);
    get(in, s.mean_height);
    get(in, s.kinetic_energy);
    get(in, s.pressure_drop);
    get(in, s.gas_iterations);
  }
  gas_.load(in);
  dem_.load(in);
}

}  // namespace wp::bed
