// libFuzzer target: restoring a bed checkpoint (binary) must either succeed or throw InputError,
// never crash, read out of bounds or allocate without bound.
#include <cstddef>
#include <cstdint>
#include <string>

#include "bed/bed_case.hpp"
#include "core/error.hpp"

namespace {
wp::bed::BedRun& run() {
  static wp::bed::BedCase c = [] {
    auto in = wp::bed::thesis::table_5_2();
    in.time = 0.01;
    in.average_from = 0.0;
    return wp::bed::make_bed_case(in, wp::bed::seeded_positions(1));
  }();
  static wp::bed::BedRun r(c.dem, c.particles, c.gas, c.run);
  return r;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    run().restore(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const wp::core::InputError&) {
  }
  return 0;
}
