#include "support.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace wp::test {
CliResult run_cli(const std::string& args) {
  const std::string cmd = std::string(WP_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) out += buf.data();
  const int st = pclose(pipe);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}
}  // namespace wp::test
