#include "core/error.hpp"

namespace wp::core {
ParameterError::ParameterError(std::string name, std::string value, std::string allowed)
    : InputError(name + " = " + value + " is outside the allowed range " + allowed),
      name_(std::move(name)), value_(std::move(value)), allowed_(std::move(allowed)) {}

DataFileError::DataFileError(const std::string& file, int line, const std::string& problem)
    : InputError(file + ":" + std::to_string(line) + ": " + problem) {}

}  // namespace wp::core
