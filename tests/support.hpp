#pragma once
// Helpers shared by the tests: run the CLI and capture its exit status and output.
#include <string>

namespace wp::test {
struct CliResult {
  int status;
  std::string out;  // stdout and stderr together
};
CliResult run_cli(const std::string& args);
}  // namespace wp::test
