#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/planner/planner_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;  // first: DDS threads inherit the blocked mask
  rp::planner::PlannerNodeOptions opts;
  CLI::App app{"the path planning service (rp/plan_request -> rp/plan_reply)", "rp_planner"};
  opts.common.add_to(app);
  // A service by default; run_experiment.sh makes it one run's planner.
  opts.common.peer_timeout_s = 0.0;
  app.add_option("--peer-timeout", opts.common.peer_timeout_s,
                 "leave when no run controller appears within this many seconds, or 10 s after it left "
                 "(0: serve until stopped)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--scenario", opts.scenario_file, "scenario YAML file")->required();
  app.add_option("--budget-ms", opts.budget_ms, "grid search budget per request, ms")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--ompl-budget-ms", opts.ompl_budget_ms, "OMPL planning budget per request, ms")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return rp::dds::run_node<rp::planner::PlannerNode>(argc, argv, signals, app, opts, [] { return "planner"; });
}
