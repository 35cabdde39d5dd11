#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/robot/robot_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::robot::RobotNodeOptions opts;
  CLI::App app{"one robot agent (behaviour arbiter + seek steering)", "rp_robot"};
  opts.common.add_to(app);
  opts.common.add_peer_timeout_to(app);
  app.add_option("--id", opts.id, "robot id, unique in the run (1-65534)")->required()->check(CLI::Range(1, 65534));
  app.add_option("--probe-after", opts.probe_after_s,
                 "seconds without a new step before the robot asks the controller whether it is still in the run")
      ->check(CLI::PositiveNumber);
  app.add_option("--expect-readers", opts.expect_readers,
                 "readers of its requests to wait for before the first (1: the controller; 2 with a recorder)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file (for the robot's own hardware only)")
      ->required();
  return rp::dds::run_node<rp::robot::RobotNode>(argc, argv, signals, app, opts,
                                                 [&] { return "robot " + std::to_string(opts.id); });
}
