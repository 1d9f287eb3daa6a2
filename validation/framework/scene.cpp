#include "framework/scene.hpp"

#include <algorithm>
#include <stdexcept>

namespace wp::validation {
namespace {
std::vector<RegisteredScene>& registry() {
  static std::vector<RegisteredScene> scenes;
  return scenes;
}
}  // namespace

SceneRegistrar::SceneRegistrar(SceneInfo info, SceneFn fn) {
  for (const auto& s : registry())
    if (s.info.id == info.id) throw std::logic_error("scene '" + info.id + "' registered twice");
  registry().push_back({std::move(info), std::move(fn)});
}

std::vector<RegisteredScene> registered_scenes() {
  auto scenes = registry();
  std::sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) { return a.info.id < b.info.id; });
  return scenes;
}

SceneContext::SceneContext(SceneInfo info, std::filesystem::path out_dir, std::filesystem::path data_dir, bool full)
    : info_(std::move(info)), out_dir_(std::move(out_dir)), data_dir_(std::move(data_dir)), full_(full) {}

void SceneContext::write_csv(const std::string& file, const std::vector<Column>& columns) const {
  validation::write_csv(out_dir_ / file, columns);
}

void SceneContext::check_close(std::string name, double expected, double actual, core::Tolerance tol,
                               std::string reason) {
  checks_.push_back({std::move(name), expected, actual, {{"atol", tol.atol}, {"rtol", tol.rtol}}, std::move(reason),
                     tol.accepts(actual, expected)});
}

void SceneContext::check_true(std::string name, nlohmann::json expected, nlohmann::json actual, bool pass,
                              std::string reason) {
  checks_.push_back({std::move(name), std::move(expected), std::move(actual), "statement", std::move(reason), pass});
}

void SceneContext::no_data(std::string name, nlohmann::json expected, std::string reason) {
  checks_.push_back({std::move(name), std::move(expected), nullptr, nullptr, std::move(reason), std::nullopt});
}

}  // namespace wp::validation
