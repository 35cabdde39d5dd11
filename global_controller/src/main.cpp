#include "rigorpush/common/dds/stop_signal.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/controller_node.hpp"

#include <iostream>

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::controller::ControllerNodeOptions opts;
  CLI::App app{"rp_controller: the global controller (path monitor, stabilizer tool, tasks, results)"};
  opts.common.add_to(app);
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file")->required();
  app.add_option("--out", opts.out_dir, "directory for summary.json and trace.csv")->required();
  app.add_option("--robots", opts.robots, "robot count (overrides the scenario)")->check(CLI::Range(3, 250));
  app.add_option("--seed", opts.seed, "seed of the run's random choices")->capture_default_str();
  app.add_option("--planner", opts.planner, "planner name (overrides the scenario)");
  app.add_option("--max-steps", opts.max_steps, "end the run after this many time-steps (overrides the scenario)")
      ->check(CLI::PositiveNumber);
  app.add_option("--register-timeout", opts.register_timeout_s, "seconds to wait for every robot to register")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--plan-timeout", opts.plan_timeout_s, "seconds to wait for the planner")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  opts.common.setup_logging("controller");
  try {
    rp::controller::ControllerNode node(opts);
    signals.on_stop([&node] { node.stop(); });
    return node.run();
  } catch (const rp::scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rp_controller: " << e.what() << "\n";
    return 2;
  }
}
