#pragma once
// rp_planner: answers rp/plan_request with rp/plan_reply for one scenario.

#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/scenario.hpp"

#include <memory>
#include <string>

namespace rp::planner {

struct PlannerNodeOptions {
  dds::CommonFlags common;
  std::string scenario_file;
  /// Search budget per request: the wall-clock ceiling of a service call.
  int budget_ms = 30000;      ///< grid planners: a wall-clock cap, they end far sooner
  int ompl_budget_ms = 1000;  ///< sampling planners: RRT* and PRM* refine until it is spent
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
