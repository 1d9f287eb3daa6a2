#pragma once
// Each subcommand is one file in cli/ that registers a function adding itself to the app.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <functional>
#include <string>

namespace wp::cli {

using CommandAdder = std::function<void(CLI::App&)>;

struct CommandRegistrar {
  CommandRegistrar(std::string name, CommandAdder add);
};

void add_registered_commands(CLI::App& app);  // in name order

// Prints a JSON object or a two-column table "key  value".
void print_result(const nlohmann::json& result, bool as_json);

}  // namespace wp::cli
