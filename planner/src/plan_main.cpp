// rp_plan: plans a scenario offline with any planner, prints the moves and
// writes the plan as JSON and SVG. Exit 0: a path; 1: no path (unreachable,
// budget spent); 2: bad input.

#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/plan_output.hpp"
#include "rigorpush/planner/planner.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>

namespace {

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) {
    std::cerr << "rp_plan: " << path << ": cannot write the file\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, planner_name, json_out, svg_out;
  double grid_spacing = 0.0, angle_step_deg = 0.0, rotation_cost = 0.0, buffer = -1.0;
  std::uint32_t seed = 1;
  int budget_ms = 0;
  std::uint64_t max_iterations = 0;
  bool quiet = false;
  std::vector<double> start, goal;
  const std::string names = rp::planner_name_list();
  CLI::App app{"rp_plan: plan a rigorpush scenario offline"};
  app.add_option("--scenario", file, "scenario YAML file")->required();
  app.add_option("--planner", planner_name, "planner: " + names + " (default: the scenario's)");
  app.add_option("--json", json_out, "write the plan as JSON to this file");
  app.add_option("--svg", svg_out, "write the plan as SVG to this file");
  app.add_option("--seed", seed, "seed of the sampling planners")->capture_default_str();
  app.add_option("--grid-spacing", grid_spacing, "override the scenario's grid spacing d (px)")
      ->check(CLI::PositiveNumber);
  app.add_option("--angle-step", angle_step_deg, "override the scenario's angle step a (degrees, divides 360)")
      ->check(CLI::PositiveNumber);
  app.add_option("--rotation-cost", rotation_cost, "override the cost of one layer change")->check(CLI::PositiveNumber);
  app.add_option("--buffer", buffer, "override the buffer around M (px per side, >= 0)")->check(CLI::NonNegativeNumber);
  app.add_option("--budget-ms", budget_ms,
                 "wall-clock budget, ms (default " + std::to_string(rp::planner::kGridBudgetMs) + " for the grid, " +
                     std::to_string(rp::planner::kSamplingBudgetMs) + " for OMPL)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-iterations", max_iterations,
                 "iteration budget (grid: states, RRTs: iterations, PRM*: milestones); 0 = none");
  app.add_option("--start", start, "start pose x y theta_deg (default: the scenario's)")->expected(3);
  app.add_option("--goal", goal, "goal pose x y theta_deg (default: the scenario's)")->expected(3);
  app.add_flag("--quiet", quiet, "print only the summary line");
  CLI11_PARSE(app, argc, argv);

  rp::scenario::Scenario s;
  try {
    s = rp::scenario::load_scenario(file);
  } catch (const rp::scenario::ScenarioError& e) {
    std::cerr << "rp_plan: " << e.what() << "\n";
    return 2;
  }
  if (!start.empty()) s.start = rp::geom::Pose{start[0], start[1], rp::geom::deg_to_rad(start[2])};
  if (!goal.empty()) s.goal = rp::geom::Pose{goal[0], goal[1], rp::geom::deg_to_rad(goal[2])};
  rp::planner::PlanOverrides o;
  o.planner = planner_name;
  o.grid_spacing = grid_spacing;
  if (angle_step_deg > 0.0) {
    const double layers = 360.0 / angle_step_deg;
    if (std::abs(layers - std::round(layers)) > 1e-9) {
      std::cerr << "rp_plan: --angle-step: must divide 360 degrees into whole layers, got " << angle_step_deg << "\n";
      return 2;
    }
    o.angle_step = rp::geom::deg_to_rad(angle_step_deg);
  }
  o.rotation_cost = rotation_cost;
  o.buffer = buffer;
  o.seed = seed;
  o.max_iterations = max_iterations;
  if (budget_ms > 0) o.grid_budget_ms = o.sampling_budget_ms = budget_ms;
  const rp::planner::PlanJob job(s, o);
  const rp::planner::PlanResult r = job.run(s.start, s.goal);
  if (r.code == rp::planner::PlanError::kUnknownPlanner) {
    std::cerr << "rp_plan: --planner: " << r.error << "\n";
    return 2;
  }

  const std::string text = rp::planner::plan_text(r);
  if (quiet && r.ok) {
    std::cout << text.substr(text.rfind('\n', text.size() - 2) + 1);
  } else {
    (r.ok ? std::cout : std::cerr) << text;
  }
  if (!json_out.empty() && !write_file(json_out, rp::planner::plan_json(job.scenario, r, job.params))) return 2;
  if (!svg_out.empty() &&
      !write_file(svg_out, rp::planner::plan_svg(job.scenario, r, job.scenario.buffered_object()))) {
    return 2;
  }
  return r.ok ? 0 : 1;
}
