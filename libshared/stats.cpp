#include "libshared/stats.h"

#include "libshared/atomic_output.h"
#include "libshared/error.h"

#include <fstream>

namespace gv {

nlohmann::ordered_json& stats() {
  static nlohmann::ordered_json figures = nlohmann::ordered_json::object();
  return figures;
}

void write_stats(const std::string& path) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path());
    f << stats().dump(2) << "\n";
    if (!f) throw Error(path, "cannot write");
  }
  out.commit();
}

Timer::Timer(std::string name) : name_(std::move(name)), start_(std::chrono::steady_clock::now()) {}

double Timer::stop() {
  if (!running_) return 0;
  running_ = false;
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  auto& slot = stats()["seconds"][name_];
  slot = (slot.is_number() ? slot.get<double>() : 0.0) + s;
  return s;
}

} // namespace gv
