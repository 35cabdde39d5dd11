#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/controller/controller_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::controller::ControllerNodeOptions opts;
  CLI::App app{"the global controller (path monitor, stabilizer tool, tasks, results)", "rp_controller"};
  opts.common.add_to(app);
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file")->required();
  app.add_option("--out", opts.out_dir, "directory for summary.json and trace.csv")->required();
  app.add_option("--robots", opts.robots, "robot count (overrides the scenario)")->check(CLI::Range(2, rp::scenario::kMaxRobots));
  app.add_option("--seed", opts.seed, "seed of the run's random choices")->capture_default_str();
  app.add_option("--planner", opts.planner, "planner name (overrides the scenario)");
  app.add_option("--max-steps", opts.max_steps, "end the run after this many time-steps (overrides the scenario)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--robot-trace", opts.robot_trace,
               "also write robots.csv: every robot's position and winning behaviour per step");
  app.add_option("--register-timeout", opts.register_timeout_s, "seconds to wait for every robot to register")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--plan-timeout", opts.plan_timeout_s, "seconds to wait for the planner")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--physics-timeout", opts.physics_timeout_s,
                 "fail a running experiment whose world stops this long (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return rp::dds::run_node<rp::controller::ControllerNode>(argc, argv, signals, app, opts, [] { return "controller"; });
}
