#pragma once
// One typed exception for every bad input in the project: it names the parameter, the value
// and the allowed range, so the CLI can print it and exit with status 2.
#include <stdexcept>
#include <string>

namespace wp::core {

// Any input the user can fix (a parameter, an option, a data file). The CLI exits 2 on it.
class InputError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

// A parameter outside its allowed range. what() = "<name> = <value> is outside <range>".
class ParameterError : public InputError {
public:
  ParameterError(std::string name, std::string value, std::string allowed);
  const std::string& parameter() const noexcept { return name_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& allowed() const noexcept { return allowed_; }

private:
  std::string name_, value_, allowed_;
};

// A malformed data or case file. what() = "<file>:<line>: <problem>".
class DataFileError : public InputError {
public:
  DataFileError(const std::string& file, int line, const std::string& problem);
};

// A numerical method that did not converge or found no physical solution.
class SolverError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace wp::core
