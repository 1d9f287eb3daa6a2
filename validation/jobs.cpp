#include "jobs.hpp"

#include <atomic>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_file.hpp"

namespace wp::validation {

namespace {
std::mutex memo_mutex;
std::map<std::string, nlohmann::json>& memo() {
  static std::map<std::string, nlohmann::json> m;
  return m;
}
}  // namespace

std::string job_hash(const nlohmann::json& inputs) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
  for (unsigned char c : inputs.dump()) {    // nlohmann::json objects keep their keys sorted
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::optional<nlohmann::json> cached_result(const std::filesystem::path& cache_dir, const nlohmann::json& inputs) {
  std::ifstream in(cache_dir / (job_hash(inputs) + ".json"));
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    if (j.at("inputs") == inputs) return j.at("result");
  } catch (const std::exception&) {
  }
  return std::nullopt;  // unreadable or a hash collision: run it again
}

std::vector<nlohmann::json> run_jobs(const std::vector<nlohmann::json>& inputs, const JobFn& fn,
                                     const JobOptions& opt) {
  std::vector<nlohmann::json> results(inputs.size());
  std::vector<std::exception_ptr> errors(inputs.size());
  std::vector<std::size_t> todo;
  {
    std::lock_guard lock(memo_mutex);
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const auto it = memo().find(inputs[k].dump());
      if (it != memo().end()) results[k] = it->second;
      else if (auto c = opt.cache_dir ? cached_result(*opt.cache_dir, inputs[k]) : std::nullopt) results[k] = *c;
      else todo.push_back(k);
    }
  }
  if (opt.cache_dir) std::filesystem::create_directories(*opt.cache_dir);
  std::atomic<std::size_t> next{0};
  std::size_t done = inputs.size() - todo.size();
  std::mutex progress_mutex;
  if (opt.progress) opt.progress(done, inputs.size());
  auto worker = [&] {
    for (std::size_t n = next++; n < todo.size(); n = next++) {
      const std::size_t k = todo[n];
      try {
        // The same inputs twice in one batch are computed twice (rare; both give the same bits).
        results[k] = fn(inputs[k]);
        std::lock_guard lock(memo_mutex);
        memo()[inputs[k].dump()] = results[k];
        if (opt.cache_dir)
          core::write_file_atomic(*opt.cache_dir / (job_hash(inputs[k]) + ".json"),
                                  nlohmann::json{{"inputs", inputs[k]}, {"result", results[k]}}.dump(1) + "\n");
      } catch (...) {
        errors[k] = std::current_exception();
      }
      std::lock_guard lock(progress_mutex);
      ++done;
      if (opt.progress) opt.progress(done, inputs.size());
    }
  };
  const int nw = std::max(1, std::min<int>(opt.workers, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int w = 1; w < nw; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

}  // namespace wp::validation
