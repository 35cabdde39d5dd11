#include "rigorpush/common/dds/stop_signal.hpp"
#include "rigorpush/physics/physics_node.hpp"

#include <iostream>

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::physics::PhysicsNodeOptions opts;
  CLI::App app{"rp_physics: the Box2D world and the lockstep clock"};
  opts.common.add_to(app);
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file")->required();
  app.add_option("--robot-timeout", opts.robot_timeout_s, "seconds a robot may take for one step before it is lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  opts.common.setup_logging("physics");
  try {
    rp::physics::PhysicsNode node(opts);
    signals.on_stop([&node] { node.stop(); });
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "rp_physics: " << e.what() << "\n";
    return 2;
  }
}
