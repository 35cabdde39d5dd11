// rp_plan_bench: times graph build + search of the layered grid on a
// 1000 x 800 workspace at grid 10 / angle 10 (the thesis's setting, 294k
// vertices) and 40 / 45, reports peak memory, and runs the OMPL planners on
// the same problem over many seeds. Prints markdown tables; numbers live
// here, not in tests.

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using rp::planner::PlanParams;
using rp::planner::PlanResult;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

std::string fmt(double v, int decimals = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = RP_BENCH_SCENARIO;
  int repeats = 7, seeds = 20, ompl_budget_ms = 1000;
  bool skip_ompl = false;
  CLI::App app{"rp_plan_bench: planner timings, memory and OMPL comparison"};
  app.add_option("--scenario", file, "scenario YAML file")->capture_default_str();
  app.add_option("--repeats", repeats, "runs per grid configuration (median reported)")->capture_default_str();
  app.add_option("--seeds", seeds, "seeds per OMPL planner")->capture_default_str();
  app.add_option("--ompl-budget-ms", ompl_budget_ms, "wall-clock budget per OMPL plan")->capture_default_str();
  app.add_flag("--skip-ompl", skip_ompl, "only the grid planners");
  CLI11_PARSE(app, argc, argv);

  rp::scenario::Scenario s;
  try {
    s = rp::scenario::load_scenario(file);
  } catch (const rp::scenario::ScenarioError& e) {
    std::cerr << "rp_plan_bench: " << e.what() << "\n";
    return 2;
  }
  const rp::geom::Polygon shape = s.buffered_object();
  const double rss_before = peak_rss_mb();
  std::cout << "# Planner benchmark: " << s.name << " (" << s.workspace.width << " x " << s.workspace.height << ", "
            << s.obstacles.size() << " obstacles, M' buffer " << s.buffer() << " px)\n\n";
  std::cout << "Single-threaded, median of " << repeats
            << " runs. Graph = nx·ny·layers vertices; free = where M' fits.\n\n";
  std::cout << "| grid / angle | planner | graph vertices | free | expanded | build ms | build + search ms | worst ms "
               "| cost | "
               "length px | segments | rotations |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::pair<double, double> configs[] = {{10.0, 10.0}, {40.0, 45.0}};
  bool grid_ok = true;
  for (const auto& [d, a] : configs) {
    PlanParams p = rp::planner::plan_params(s);
    p.grid_spacing = d;
    p.angle_step = rp::geom::deg_to_rad(a);
    const auto nx = static_cast<long>(s.workspace.width / d) + 1, ny = static_cast<long>(s.workspace.height / d) + 1;
    const long layers = static_cast<long>(360.0 / a);
    for (const char* name : {"dijkstra", "astar"}) {
      std::vector<double> total, build;
      PlanResult last;
      for (int k = 0; k < repeats; ++k) {
        auto planner = rp::planner::make_planner(name, s, p, shape);
        auto budget = rp::planner::Termination::iterations(UINT64_MAX);
        last = planner->plan(s.start, s.goal, budget);
        total.push_back(last.planning_ms);
        build.push_back(last.build_ms);
      }
      grid_ok = grid_ok && last.ok;
      std::cout << "| " << fmt(d, 0) << " / " << fmt(a, 0) << "° | " << name << " | " << nx * ny * layers << " | "
                << last.vertices << " | " << last.expanded << " | " << fmt(median(build), 2) << " | "
                << fmt(median(total), 2) << " | " << fmt(*std::max_element(total.begin(), total.end()), 2) << " | "
                << (last.ok ? fmt(last.cost, 1) : "no path") << " | " << fmt(last.length) << " | " << last.segments
                << " | " << last.rotations << " |\n";
    }
  }
  std::cout << "\nPeak resident memory: " << fmt(peak_rss_mb()) << " MB after the grid runs (" << fmt(rss_before)
            << " MB after loading).\n";

  if (!skip_ompl) {
    std::cout << "\nOMPL on the same problem (M' placements, pure-motion validator), " << seeds << " seeds, budget "
              << ompl_budget_ms
              << " ms each; RRT* and PRM* use their whole budget, RRT-Connect stops at its first path. "
              << "Means over successful runs; cost in the grid's units (one grid step = 1, one "
              << fmt(rp::geom::rad_to_deg(s.planner.angle_step), 0) << "° turn = " << fmt(s.planner.rotation_cost, 0)
              << ").\n\n";
    std::cout << "| planner | success | median ms | mean length px | mean rotations | mean segments | mean cost |\n";
    std::cout << "|---|---|---|---|---|---|---|\n";
    for (const char* name : {"ompl:rrtconnect", "ompl:rrtstar", "ompl:prmstar"}) {
      std::vector<double> ms;
      double length = 0.0, rotations = 0.0, segments = 0.0, cost = 0.0;
      int ok = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        PlanParams p = rp::planner::plan_params(s);
        p.seed = static_cast<std::uint32_t>(seed);
        auto planner = rp::planner::make_planner(name, s, p, shape);
        auto budget = rp::planner::Termination::deadline(std::chrono::milliseconds(ompl_budget_ms));
        const PlanResult r = planner->plan(s.start, s.goal, budget);
        ms.push_back(r.planning_ms);
        if (!r.ok) continue;
        ++ok;
        length += r.length;
        rotations += r.rotations;
        segments += r.segments;
        cost += r.cost;
      }
      const double n = std::max(1, ok);
      std::cout << "| " << name << " | " << ok << "/" << seeds << " | " << fmt(median(ms), 1) << " | "
                << fmt(length / n) << " | " << fmt(rotations / n) << " | " << fmt(segments / n) << " | "
                << fmt(cost / n) << " |\n";
    }
  }
  return grid_ok ? 0 : 1;
}
