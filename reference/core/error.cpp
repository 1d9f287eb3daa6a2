#include "core/error.hpp"

namespace wp::core {
namespace {
std::string range_message(const std::string& name, const std::string& value, const std::string& allowed) {
  std::string m = name;  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on chained operator+
  m.append(" = ").append(value).append(" is outside the allowed range ").append(allowed);
  return m;
}
}  // namespace

ParameterError::ParameterError(std::string name, std::string value, std::string allowed)
    : InputError(range_message(name, value, allowed)),
      name_(std::move(name)), value_(std::move(value)), allowed_(std::move(allowed)) {}

DataFileError::DataFileError(const std::string& file, int line, const std::string& problem)
    : InputError(file + ":" + std::to_string(line) + ": " + problem) {}

}  // namespace wp::core
