// wetparticles: the command line over the reference models and the reproduce pipeline.
// Exit status: 0 success, 2 bad input (the message names the parameter, its value and range),
// 1 any other failure.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <map>

#include "command.hpp"
#include "core/error.hpp"

namespace wp::cli {
namespace {
std::map<std::string, CommandAdder>& commands() {
  static std::map<std::string, CommandAdder> c;
  return c;
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}
}  // namespace

CommandRegistrar::CommandRegistrar(std::string name, CommandAdder add) { commands()[std::move(name)] = std::move(add); }

void add_registered_commands(CLI::App& app) {
  for (auto& [name, add] : commands()) add(app);
}

void print_result(const nlohmann::json& result, bool as_json) {
  if (as_json) {
    std::cout << result.dump(2) << "\n";
    return;
  }
  std::size_t width = 0;
  for (auto it = result.begin(); it != result.end(); ++it) width = std::max(width, it.key().size());
  for (auto it = result.begin(); it != result.end(); ++it)
    std::cout << fmt::format("{:<{}}  {}\n", it.key(), width, value_text(it.value()));
}

}  // namespace wp::cli

int main(int argc, char** argv) {
  CLI::App app{"wetparticles: reference models of wet-particle interactions (collision, coker, bridges, bed)",
               "wetparticles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "wetparticles 0.1.0");
  wp::cli::add_registered_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const wp::core::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
