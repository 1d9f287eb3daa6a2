#include "core/validate.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace wp::core {

std::string format_value(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void require_finite(const std::string& name, double v) {
  if (!std::isfinite(v)) throw ParameterError(name, format_value(v), "(-inf, inf) (a finite number)");
}

void require_range(const std::string& name, double v, double lo, double hi, bool lo_open, bool hi_open) {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  if (std::isnan(v) || !lo_ok || !hi_ok) {
    const std::string range = std::string(lo_open || std::isinf(lo) ? "(" : "[") + format_value(lo) +
                              ", " + format_value(hi) + (hi_open || std::isinf(hi) ? ")" : "]");
    throw ParameterError(name, format_value(v), range);
  }
}

void require_positive(const std::string& name, double v) {
  require_range(name, v, 0.0, std::numeric_limits<double>::infinity(), true, true);
}

void require_non_negative(const std::string& name, double v) {
  require_range(name, v, 0.0, std::numeric_limits<double>::infinity(), false, true);
}

void require_greater(const std::string& name, double v, const std::string& other_name, double other) {
  if (!(v > other) || !std::isfinite(v))
    throw ParameterError(name, format_value(v), "(" + other_name + " = " + format_value(other) + ", inf)");
}

}  // namespace wp::core
