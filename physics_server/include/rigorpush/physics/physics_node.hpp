#pragma once
// rp_physics: owns the lockstep clock (DESIGN.md "Time-steps"). Publishes
// rp/world and each robot's rp/robot_<id>/state for step k, waits for every
// registered robot's rp/robot_command of step k (or its timeout), steps.

#include "rigorpush/common/dds/node_options.hpp"

#include <memory>
#include <string>

namespace rp::physics {

struct PhysicsNodeOptions {
  dds::CommonFlags common;
  std::string scenario_file;
  double robot_timeout_s = 5.0;  ///< a robot silent this long for one step is lost
  /// The run's seed: it draws the camera's error on what each robot is told
  /// of itself and the drives' error on its forces (noise.hpp).
  std::uint32_t seed = 1;
  /// A step still waiting after this long is published again to the robots
  /// that have not answered (lockstep samples are best-effort; a repeat is
  /// idempotent), and again each interval after.
  double resend_s = 0.2;
  /// Step 0 waits at most this long (s) after the deal for every robot to
  /// match both ways, and then as long for each robot's first command
  /// (LockstepParams::first_answer_timeout_s). Not the robot timeout: at 192
  /// robots the last matches came more than 5 s after the deal, and robots
  /// were lost for their discovery alone.
  double start_timeout_s = 60.0;
  /// The robots the run expects (the controller's --robots; <= 0: the
  /// scenario's robots.count). Only their state writers are made early.
  int robots = 0;
};

class PhysicsNode {
 public:
  explicit PhysicsNode(const PhysicsNodeOptions& opts);
  ~PhysicsNode();
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::physics
