// Stretching a bridge until its neck closes: the rupture distance, the liquid split, the volume
// budget and snapshots (thesis section 4.5).
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/validate.hpp"
#include "rupture/dynamic/dynamic_bridge.hpp"

namespace wp::rupture::dynamic {

DynamicRupture stretch_to_rupture(FlowCase c, const RuptureOptions& opt) {
  core::require_greater("max_separation", opt.max_separation, "gap", c.gap);
  core::require_range("progress_every", opt.progress_every, 1, 1000000000);
  if (!(c.flow.speed > 0.0)) core::require_range("speed", c.flow.speed, 1e-12, 10.0);
  std::vector<double> wanted = opt.snapshot_separations;
  std::sort(wanted.begin(), wanted.end());
  DynamicBridge b(std::move(c));
  const FlowState s0 = b.state();
  DynamicRupture out;
  out.cells = b.cells();
  out.history.push_back(s0);
  if (opt.progress) opt.progress(s0);
  std::size_t next_snap = 0;
  FlowSnapshot last = b.snapshot();
  for (;;) {
    b.step();
    const FlowState s = b.state();
    while (next_snap < wanted.size() && s.separation >= wanted[next_snap]) {
      out.snapshots.push_back(b.snapshot());
      ++next_snap;
    }
    if (b.ruptured()) {
      out.rupture_distance = s.separation;
      const auto [lo, hi] = b.split_volume(s.neck_z);
      out.transfer_fraction = lo / (lo + hi);
      out.volume_drift = std::abs(s.sharp_volume / s0.sharp_volume - 1.0);
      out.integral_drift = std::abs(s.liquid_volume / s0.liquid_volume - 1.0);
      out.neck_z = s.neck_z;
      out.steps = s.step;
      out.history.push_back(s);
      out.snapshots.push_back(std::move(last));
      return out;
    }
    if (s.step % opt.progress_every == 0) {
      out.history.push_back(s);
      if (opt.progress) opt.progress(s);
    }
    if (s.step % 20 == 0) last = b.snapshot();
    if (s.separation > opt.max_separation)
      throw core::SolverError("dynamic bridge: no rupture up to the separation " +
                              core::format_value(opt.max_separation));
  }
}

}  // namespace wp::rupture::dynamic
