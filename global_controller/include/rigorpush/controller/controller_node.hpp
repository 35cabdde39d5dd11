#pragma once
// rp_controller: the global controller. Asks the planner for the path,
// registers robots and deals specialties, monitors M each time-step,
// answers every robot's rp/gc_request on its rp/robot_<id>/gc_reply, and
// writes the run's results (summary.json, trace.csv).

#include "rigorpush/common/dds/node_options.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace rp::controller {

struct ControllerNodeOptions {
  dds::CommonFlags common;
  std::string scenario_file;
  std::string out_dir;
  int robots = -1;  ///< overrides the scenario's robots.count when > 0
  std::uint32_t seed = 1;
  std::string planner;       ///< overrides the scenario's planner.algorithm when set
  int max_steps = -1;        ///< overrides the scenario's controller.max_steps when > 0
  bool robot_trace = false;  ///< also write robots.csv (step, id, specialty, x, y, behaviour)
  double register_timeout_s = 120.0;
  double plan_timeout_s = 60.0;
  /// A running experiment whose physics server sends no world for this long fails.
  double physics_timeout_s = 10.0;
  double report_timeout_s = 5.0;  ///< wait for the other nodes' traffic reports at the end
};

class ControllerNode {
 public:
  explicit ControllerNode(const ControllerNodeOptions& opts);
  ~ControllerNode();
  /// Runs the experiment to completion or failure. Exit code: 0 completed,
  /// 1 failed (the reason is in summary.json), 2 bad input.
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::controller
