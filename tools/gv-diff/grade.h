#pragma once
// How the comparisons of gv-diff turn figures into a grade; shared by the mesh, image and video parts.
#include "tools/gv-diff/diff.h"

namespace gv {

class Grader {
public:
  explicit Grader(Grade& grade) : grade_(grade) {}
  // A distance or difference: worse when larger. Written so that a NaN fails every threshold.
  void at_most(double value, const Limit& limit) {
    if (limit.fail && !(value <= *limit.fail)) raise(Grade::failure);
    else if (limit.warn && !(value <= *limit.warn)) raise(Grade::warning);
  }
  // A PSNR: worse when smaller.
  void at_least(double value, const Limit& limit) {
    if (limit.fail && !(value >= *limit.fail)) raise(Grade::failure);
    else if (limit.warn && !(value >= *limit.warn)) raise(Grade::warning);
  }

private:
  void raise(Grade g) {
    if (static_cast<int>(g) > static_cast<int>(grade_)) grade_ = g;
  }
  Grade& grade_;
};

// The options as the comparisons apply them: with no threshold given at all, --fail 1e-6.
DiffOptions effective(const DiffOptions& options);

// "same", "warning", "failure", "not comparable": the result line.
const char* grade_name(Grade grade);

// Records the figure `key` as not comparable, with the reason.
DiffResult not_comparable(nlohmann::ordered_json figures, const std::string& reason);

} // namespace gv
