#pragma once
// A scene reproduces one thesis figure or table: it builds its inputs from a thesis table, calls
// reference/, writes its curves (CSV) and figures, and records checks. Each scene is one .cpp in
// validation/scenes/ that registers itself with WP_REGISTER_SCENE; adding one touches no other.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/tolerance.hpp"
#include "framework/csv.hpp"

namespace wp::validation {

// One verdict line. pass = nullopt means the reference is missing ("no-data").
struct Check {
  std::string name;
  nlohmann::json expected, actual, tolerance;
  std::string reason;  // why the tolerance is what it is, or why there is no data
  std::optional<bool> pass;
};

struct Series {
  std::string label;
  std::string csv;  // a CSV file of this scene (relative to the scene folder)
  std::string x, y; // column names in it
  std::string style = "line";  // "line", "dashed", "dotted", "points"
};

struct Figure {
  std::string file;  // PNG name inside the scene folder
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
};

// A whole run's wall time and its error, for the report's speed table (measured where the run is made, never
// asserted: speed checks are the scene's own, with their reasons).
struct Timing {
  std::string run;                  // what was run, e.g. "rupture, 72 x 48 cells, eps = 0.025 R"
  double seconds = 0.0;             // wall time, single-threaded
  std::optional<double> rel_error;  // against `reference`; nullopt where there is none (`reference` says why)
  std::string reference;            // what the error is measured against
};

struct SceneInfo {
  SceneInfo(std::string scene_id, std::string one_line, std::string thesis, std::string ladder_rung = "")
      : id(std::move(scene_id)),
        title(std::move(one_line)),
        thesis_ref(std::move(thesis)),
        rung(std::move(ladder_rung)) {}
  std::string id;          // e.g. "fig2-3"
  std::string title;       // one line
  std::string thesis_ref;  // section / figure in the thesis
  std::string rung;        // its rung of the dynamic bridge solver's verification ladder (issue 6), e.g. "4b"
};

class SceneContext {
public:
  SceneContext(SceneInfo info, std::filesystem::path out_dir, std::filesystem::path data_dir, bool full);

  const SceneInfo& info() const { return info_; }
  bool full() const { return full_; }  // --full: the thesis's complete resolution or run length
  // This scene's data folder, data/<scene id>/ (may not exist: checks then report no-data).
  std::filesystem::path data_dir() const { return data_dir_ / info_.id; }
  std::filesystem::path data_root() const { return data_dir_; }
  const std::filesystem::path& out_dir() const { return out_dir_; }

  void write_csv(const std::string& file, const std::vector<Column>& columns) const;
  void figure(Figure fig) { figures_.push_back(std::move(fig)); }

  // What the thesis states and what we obtained, as Markdown prose for the report.
  void thesis_states(std::string text) { thesis_.push_back(std::move(text)); }
  void we_got(std::string text) { got_.push_back(std::move(text)); }

  // |actual - expected| <= atol + rtol max(|.|): the tolerance and its reason go in the verdict.
  void check_close(std::string name, double expected, double actual, core::Tolerance tol, std::string reason);
  // A statement (a trend, an inequality) that holds or not; expected/actual are described.
  void check_true(std::string name, nlohmann::json expected, nlohmann::json actual, bool pass, std::string reason);
  void no_data(std::string name, nlohmann::json expected, std::string reason);
  void timing(Timing t) { timings_.push_back(std::move(t)); }

  const std::vector<Check>& checks() const { return checks_; }
  const std::vector<Figure>& figures() const { return figures_; }
  const std::vector<std::string>& thesis_text() const { return thesis_; }
  const std::vector<std::string>& got_text() const { return got_; }
  const std::vector<Timing>& timings() const { return timings_; }

 private:
  SceneInfo info_;
  std::filesystem::path out_dir_, data_dir_;
  bool full_;
  std::vector<Check> checks_;
  std::vector<Figure> figures_;
  std::vector<std::string> thesis_, got_;
  std::vector<Timing> timings_;
};

using SceneFn = std::function<void(SceneContext&)>;

struct RegisteredScene {
  SceneInfo info;
  SceneFn run;
};

// All registered scenes, sorted by id.
std::vector<RegisteredScene> registered_scenes();

struct SceneRegistrar {
  SceneRegistrar(SceneInfo info, SceneFn fn);
};

}  // namespace wp::validation

#define WP_SCENE_CAT2(a, b) a##b
#define WP_SCENE_CAT(a, b) WP_SCENE_CAT2(a, b)
// WP_REGISTER_SCENE({"fig2-3", "title", "Fig. 2-3, section 2.3.1"}, run_fn);  (variadic: the braces hold commas)
#define WP_REGISTER_SCENE(...) \
  static const ::wp::validation::SceneRegistrar WP_SCENE_CAT(wp_scene_registrar_, __LINE__)(__VA_ARGS__)
