#pragma once
// A planner's budget as an object (OMPL's termination-condition model):
// an iteration cap and an optional wall-clock deadline. Tests use only the
// cap, so their results never depend on the machine's speed.

#include <chrono>
#include <cstdint>
#include <optional>

namespace rp::planner {

class Termination {
 public:
  /// At most max_iterations iterations: settled states for the grid search,
  /// tree extensions for RRT planners, roadmap milestones for PRM*.
  static Termination iterations(std::uint64_t max_iterations);
  /// Ends at now + budget (ms, typically 100-5000) or after max_iterations.
  static Termination deadline(std::chrono::milliseconds budget, std::uint64_t max_iterations = UINT64_MAX);

  /// Counts one iteration; true once the budget is spent.
  bool tick();
  std::uint64_t max_iterations() const { return max_iterations_; }
  std::uint64_t count() const { return count_; }
  /// True once the deadline (if any) has passed. Safe from any thread.
  bool deadline_passed() const;

 private:
  std::uint64_t max_iterations_ = UINT64_MAX;
  std::uint64_t count_ = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  bool exhausted_ = false;
};

}  // namespace rp::planner
