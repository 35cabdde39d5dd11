// rp_plan_request: asks a running rp_planner for a plan over DDS, the way
// the controller does, and prints the reply. For users inspecting a
// planner service and for the integration tests. Exit 0: a path; 1: an
// error reply; 2: bad input; 3: no reply in time.

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/scenario.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

int main(int argc, char** argv) {
  rp::dds::CommonFlags flags;
  std::string file, planner;
  std::vector<double> start, goal;
  std::uint32_t request_id = 1, seed = 1;
  int timeout_ms = 20000;
  std::uint64_t max_iterations = 0;
  CLI::App app{"rp_plan_request: ask a running rp_planner for a plan and print the reply"};
  flags.add_to(app);
  app.add_option("--scenario", file, "scenario YAML file the planner serves (name, start, goal)")->required();
  app.add_option("--planner", planner, "planner name (default: the scenario's)");
  app.add_option("--start", start, "start pose x y theta_deg (default: the scenario's)")->expected(3);
  app.add_option("--goal", goal, "goal pose x y theta_deg (default: the scenario's)")->expected(3);
  app.add_option("--request-id", request_id, "request id")->capture_default_str();
  app.add_option("--seed", seed, "seed of the sampling planners")->capture_default_str();
  app.add_option("--max-iterations", max_iterations, "iteration cap of the plan; 0 = only the service's time budget");
  app.add_option("--timeout-ms", timeout_ms, "how long to wait for the reply")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  rp::scenario::Scenario s;
  try {
    s = rp::scenario::load_scenario(file);
  } catch (const rp::scenario::ScenarioError& e) {
    std::cerr << "rp_plan_request: " << e.what() << "\n";
    return 2;
  }
  auto pose = [](const std::vector<double>& v, const rp::geom::Pose& fallback) {
    return v.empty() ? fallback : rp::geom::Pose{v[0], v[1], rp::geom::deg_to_rad(v[2])};
  };
  using namespace std::chrono_literals;
  rp::dds::Participant p(flags.participant("rp_plan_request", true));
  rp::dds::Writer<rp::msg::PlanRequest> requests(p, rp::topics::kPlanRequest, rp::dds::Qos::Latched);
  rp::dds::Reader<rp::msg::PlanReply> replies(p, rp::topics::kPlanReply, rp::dds::Qos::Latched);
  const rp::msg::PlanRequest q = rp::dds::plan_request(request_id, s.name, planner, pose(start, s.start),
                                                       pose(goal, s.goal), seed, max_iterations);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  auto last_sent = std::chrono::steady_clock::time_point{};
  while (std::chrono::steady_clock::now() < deadline) {
    // Re-sent until answered: a VOLATILE match can miss the first one, and
    // the planner answers a repeated id from its cache.
    if (requests.matched() > 0 && std::chrono::steady_clock::now() - last_sent > 500ms) {
      requests.write(q);
      last_sent = std::chrono::steady_clock::now();
    }
    rp::msg::PlanReply r;
    while (replies.take(r)) {
      if (r.request_id() != request_id) continue;
      if (r.ok()) {
        std::cout << "ok planner=" << r.planner().to_string() << " segments=" << r.segments()
                  << " rotations=" << r.rotations() << " length=" << r.length() << " cost=" << r.cost()
                  << " poses=" << r.poses().size() << " planning_ms=" << r.planning_ms() << "\n";
        return 0;
      }
      std::cout << "error code=" << static_cast<int>(r.error_code()) << " planner=" << r.planner().to_string()
                << " message=" << r.error().to_string() << "\n";
      return 1;
    }
    std::this_thread::sleep_for(10ms);
  }
  std::cerr << "rp_plan_request: no reply to request " << request_id << " within " << timeout_ms << " ms\n";
  return 3;
}
