#include "rigorpush/common/dds/stop_signal.hpp"
#include "rigorpush/robot/robot_node.hpp"

#include <iostream>

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::robot::RobotNodeOptions opts;
  CLI::App app{"rp_robot: one robot agent (behaviour arbiter + seek steering)"};
  opts.common.add_to(app);
  app.add_option("--id", opts.id, "robot id, unique in the run (1-65534)")->required()->check(CLI::Range(1, 65534));
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file (for the robot's own hardware only)")->required();
  CLI11_PARSE(app, argc, argv);
  opts.common.setup_logging("robot " + std::to_string(opts.id));
  try {
    rp::robot::RobotNode node(opts);
    signals.on_stop([&node] { node.stop(); });
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "rp_robot: " << e.what() << "\n";
    return 2;
  }
}
