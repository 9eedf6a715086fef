#pragma once
// Figures a tool reports with --stats FILE: timings ("seconds": {"total": …, "hull": …}) and whatever
// quality numbers the stage measures. Benchmarks read these files.
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

namespace gv {

// The figures of this run, in insertion order. Thread-safe only from one thread.
nlohmann::ordered_json& stats();
// Writes stats() to path atomically.
void write_stats(const std::string& path);

// Adds the seconds between construction and stop() (or destruction) to stats()["seconds"][name].
class Timer {
public:
  explicit Timer(std::string name);
  ~Timer() { stop(); }
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;
  double stop();

private:
  std::string name_;
  std::chrono::steady_clock::time_point start_;
  bool running_ = true;
};

} // namespace gv
