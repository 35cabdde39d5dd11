#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/physics/physics_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::physics::PhysicsNodeOptions opts;
  CLI::App app{"the Box2D world and the lockstep clock", "rp_physics"};
  opts.common.add_to(app);
  opts.common.add_peer_timeout_to(app);
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file")->required();
  app.add_option("--robots", opts.robots,
                 "robots the run expects (default: the scenario's robots.count); their state writers are made at once")
      ->check(CLI::Range(1, rp::scenario::kMaxRobots));
  app.add_option("--seed", opts.seed, "the run's seed: draws the camera's and the drives' noise")->capture_default_str();
  app.add_option("--robot-timeout", opts.robot_timeout_s, "seconds a robot may take for one step before it is lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--start-timeout", opts.start_timeout_s,
                 "seconds step 0 waits after the deal for every robot's endpoints to match, and then for its first command")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--resend", opts.resend_s, "seconds after which a stalled step is published again")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return rp::dds::run_node<rp::physics::PhysicsNode>(argc, argv, signals, app, opts, [] { return "physics"; });
}
