#include "rigorpush/common/dds/stop_signal.hpp"
#include "rigorpush/planner/planner_node.hpp"

#include <iostream>

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::planner::PlannerNodeOptions opts;
  CLI::App app{"rp_planner: the path planning service (rp/plan_request -> rp/plan_reply)"};
  opts.common.add_to(app);
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file")->required();
  app.add_option("--budget-ms", opts.budget_ms, "search budget per request, ms")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  opts.common.setup_logging("planner");
  try {
    rp::planner::PlannerNode node(opts);
    signals.on_stop([&node] { node.stop(); });
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "rp_planner: " << e.what() << "\n";
    return 2;
  }
}
