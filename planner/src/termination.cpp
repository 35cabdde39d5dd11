#include "rigorpush/planner/termination.hpp"

namespace rp::planner {

Termination Termination::iterations(std::uint64_t max_iterations) {
  Termination t;
  t.max_iterations_ = max_iterations;
  return t;
}

Termination Termination::deadline(std::chrono::milliseconds budget, std::uint64_t max_iterations) {
  Termination t;
  t.max_iterations_ = max_iterations;
  t.deadline_ = std::chrono::steady_clock::now() + budget;
  return t;
}

bool Termination::tick() {
  if (exhausted_) return true;
  ++count_;
  if (count_ > max_iterations_) exhausted_ = true;
  // Reading the clock every iteration would cost more than the work.
  if (deadline_ && (count_ & 255u) == 0 && std::chrono::steady_clock::now() > *deadline_) exhausted_ = true;
  return exhausted_;
}

bool Termination::deadline_passed() const { return deadline_ && std::chrono::steady_clock::now() > *deadline_; }

}  // namespace rp::planner
