#pragma once
// Range checks used by every parameter struct's validate(). Each throws ParameterError with the
// parameter's name, its value and the allowed range in interval notation, e.g. "(0, 1]".
#include <string>

namespace wp::core {

std::string format_value(double v);  // shortest round-trip text ("nan" and "inf" included)

void require_finite(const std::string& name, double v);
// lo < v (open) or lo <= v (closed); same for hi. Infinite bounds are allowed.
void require_range(const std::string& name, double v, double lo, double hi,
                   bool lo_open = false, bool hi_open = false);
void require_positive(const std::string& name, double v);      // (0, inf)
void require_non_negative(const std::string& name, double v);  // [0, inf)
// v > other (strict), with the range printed as "(<other_name> = <other>, inf)".
void require_greater(const std::string& name, double v, const std::string& other_name, double other);

}  // namespace wp::core
