// libFuzzer target: the data CSV reader must either parse or throw InputError, never crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "framework/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto table = wp::validation::parse_csv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
    for (const auto& c : table.columns)
      if (c.values.size() != table.rows()) __builtin_trap();  // every column as long as the first
  } catch (const wp::core::InputError&) {
  }
  return 0;
}
