#pragma once
// Helpers shared by the tests: run the CLI and capture its exit status and output; whether the
// suite runs under the sanitizers (scripts/wp.sh sets WP_SANITIZED for that build).
#include <cstdlib>
#include <string>

namespace wp::test {
inline bool sanitized() { return std::getenv("WP_SANITIZED") != nullptr; }

struct CliResult {
  int status;
  std::string out;  // stdout and stderr together
};
CliResult run_cli(const std::string& args);
}  // namespace wp::test
