#pragma once
// rp_robot --id N: one robot agent. Registers with the controller, then for
// every rp/robot_<id>/state of step k runs its behaviour arbiter (asking the
// controller on rp/gc_request, answered on rp/robot_<id>/gc_reply) and
// publishes its rp/robot_command for step k.

#include "rigorpush/common/dds/node_options.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace rp::robot {

struct RobotNodeOptions {
  dds::CommonFlags common;
  std::string scenario_file;  ///< read for the robot's own hardware (robots: section) only
  int id = 1;
  double reply_timeout_s = 0.2;  ///< re-send a request unanswered this long (lockstep samples are best-effort)
  /// With no new step for this long (s), ask the controller whether this
  /// robot is still in the run: after a partition longer than the physics
  /// server's lost-robot timeout the run has gone on without it, sends it
  /// no more steps, and only a question can tell it so.
  double probe_after_s = 2.0;
  /// Readers the robot's requests must reach before its first one (the
  /// controller; and a recorder, which then hears the registration too),
  /// waited for up to the peer timeout.
  int expect_readers = 1;
};

class RobotNode {
 public:
  explicit RobotNode(const RobotNodeOptions& opts);
  ~RobotNode();
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::robot
