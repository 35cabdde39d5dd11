#pragma once
// rp_planner: answers rp/plan_request with rp/plan_reply for one scenario.

#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <memory>
#include <string>

namespace rp::planner {

struct PlannerNodeOptions {
  dds::CommonFlags common;
  std::string scenario_file;
  int budget_ms = kGridBudgetMs;           ///< grid planners: a wall-clock cap, they end far sooner
  int ompl_budget_ms = kSamplingBudgetMs;  ///< sampling planners: RRT* and PRM* refine until it is spent
};

class PlannerNode {
 public:
  explicit PlannerNode(const PlannerNodeOptions& opts);
  ~PlannerNode();
  /// Serves requests until stop() or the run ends. Returns the exit code.
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::planner
