#include "rigorpush/controller/results.hpp"

#include "rigorpush/common/dds/topics.hpp"  // names only, no DDS

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace rp::controller {

using json = nlohmann::json;

namespace {
json traffic_json(const RunRecord& r) {
  std::map<std::string, TopicTraffic> by_topic;
  auto add = [&](const std::string& topic, std::uint64_t n, std::uint64_t bytes) {
    by_topic[topic].samples += n;
    by_topic[topic].bytes += bytes;
  };
  for (const auto& [topic, t] : r.own_traffic) add(topic, t.samples, t.bytes);
  for (const auto& [key, rep] : r.reports) {
    for (const auto& [topic, t] : rep.topics) add(topic, t.samples, t.bytes);
  }
  auto bytes = [&](const std::string& topic) { return by_topic.count(topic) ? by_topic[topic].bytes : 0; };
  std::uint64_t total = 0;
  json per_topic = json::object();
  for (const auto& [topic, t] : by_topic) {
    total += t.bytes;
    per_topic[topic] = {{"samples", t.samples}, {"bytes", t.bytes}};
  }
  json j;
  j["payload_bytes"] = {
      {"robot_controller", bytes(topics::kGcRequest) + bytes(topics::kRobotGcReplyClass)},
      {"robot_physics", bytes(topics::kRobotCommand) + bytes(topics::kRobotStateClass)},
      {"total", total},
  };
  j["payload_bytes_per_topic"] = per_topic;
  j["thesis_model"] = r.thesis_model.to_json(r.fleet.size(), r.time_steps());
  j["rtps_bytes"] = nullptr;
  std::size_t received = 0;
  for (const auto& k : r.expected_reports) received += r.reports.count(k);
  j["reports_received"] = received;
  j["reports_expected"] = r.expected_reports.size();
  return j;
}

json plan_json(const std::optional<PlanResult>& plan) {
  if (!plan) {
    return {{"planner", nullptr}, {"segments", nullptr}, {"rotations", nullptr},
            {"length", nullptr},  {"cost", nullptr},     {"planning_ms", nullptr}};
  }
  json j = {{"planner", plan->planner}, {"segments", plan->segments}, {"rotations", plan->rotations},
            {"length", plan->length},   {"cost", plan->cost},         {"planning_ms", plan->planning_ms}};
  if (!plan->ok) j["error"] = plan->error;
  return j;
}

json fleet_json(const RunRecord& r) {
  json members = json::array();
  for (const auto& [id, m] : r.fleet.members()) {
    json e = {{"id", id},
              {"specialty", m.specialty ? json(std::string(to_string(*m.specialty))) : json(nullptr)},
              {"dealt", m.dealt ? json(std::string(to_string(*m.dealt))) : json(nullptr)},
              {"spawn", {m.spawn.x(), m.spawn.y()}},
              {"lost", m.lost},
              {"joined_step", r.joined_step.count(id) ? json(r.joined_step.at(id)) : json(0)}};
    const auto rep = r.reports.find(robot_report_key(id));
    if (rep != r.reports.end()) {
      json steps = json::object();
      std::uint64_t total = 0;
      for (std::size_t b = 0; b < rep->second.behavior_steps.size(); ++b) {
        steps[std::string(to_string(static_cast<Behavior>(b)))] = rep->second.behavior_steps[b];
        total += rep->second.behavior_steps[b];
      }
      e["behavior_steps"] = steps;
      e["steps"] = total;
    } else {
      e["behavior_steps"] = nullptr;
      e["steps"] = nullptr;
    }
    members.push_back(e);
  }
  return members;
}

json final_error_json(const RunRecord& r) {
  if (!r.applied_step) return {{"position", nullptr}, {"angle_deg", nullptr}};
  const scenario::Scenario& s = r.scenario;
  return {{"position", (r.object_pose.position() - s.goal.position()).norm()},
          {"angle_deg", std::abs(geom::rad_to_deg(geom::wrap_angle(r.object_pose.theta - s.goal.theta)))}};
}
}  // namespace

json summary_json(const RunRecord& r) {
  const bool completed = r.phase == RunPhase::Completed;
  const std::uint32_t steps = r.time_steps();
  json s;
  s["scenario"] = r.scenario.name;
  s["robots"] = r.scenario.robots.count;
  s["seed"] = r.seed;
  s["completed"] = completed;
  s["failure"] = completed ? json(nullptr) : json(r.failure);
  s["time_steps"] = steps;
  s["taxi_steps"] = r.taxi_steps;
  s["wall_seconds"] = r.wall_s;
  s["steps_per_second"] = r.wall_s > 0.0 && r.applied_step ? steps / r.wall_s : 0.0;
  s["discovery_seconds"] = r.discovery_s;
  s["object_diameter"] = r.scenario.object_diameter();
  s["deviation"] = {{"push", r.metrics.push_deviation().to_json()}, {"rotate", r.metrics.rotate_deviation().to_json()}};
  s["final_error"] = final_error_json(r);
  s["collisions_reposition"] = {{"robot_robot", r.metrics.reposition_robot_robot()},
                                {"robot_object", r.metrics.reposition_robot_object()}};
  s["behavior_pct"] = r.metrics.behavior_pct();
  s["traffic"] = traffic_json(r);
  s["plan"] = plan_json(r.plan);
  s["lost_robots"] = r.lost_robots;
  s["fleet"] = fleet_json(r);
  s["robots_joined"] = r.joined_step.size();
  json dropped = json::object();
  for (const auto& [reason, n] : r.drops.by_reason()) dropped[reason] = n;
  std::uint64_t others = 0;
  for (const auto& [key, rep] : r.reports) others += rep.dropped;
  s["dropped_samples"] = {{"controller", dropped}, {"other_nodes", others}};
  return s;
}

ResultsWriter::ResultsWriter(std::string dir, bool robot_trace) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
  trace_.open(std::filesystem::path(dir_) / "trace.csv");
  if (!trace_) throw std::runtime_error(dir_ + "/trace.csv: cannot be written");
  trace_ << trace_header();
  if (robot_trace) {
    robots_.open(std::filesystem::path(dir_) / "robots.csv");
    if (!robots_) throw std::runtime_error(dir_ + "/robots.csv: cannot be written");
    robots_ << "step,id,specialty,x,y,behavior\n";
  }
}

std::optional<std::uint32_t> last_trace_step(const std::string& trace_csv) {
  // Whole rows end with a newline and have the header's field count.
  const auto fields = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  const std::size_t header_end = trace_csv.find('\n');
  if (header_end == std::string::npos) return std::nullopt;
  const auto want = fields(trace_csv.substr(0, header_end));
  std::size_t end = trace_csv.rfind('\n');
  while (end != std::string::npos && end > header_end) {
    const std::size_t begin = trace_csv.rfind('\n', end - 1) + 1;
    const std::string line = trace_csv.substr(begin, end - begin);
    const std::size_t comma = line.find(',');
    if (fields(line) == want && comma > 0 && comma != std::string::npos &&
        line.find_first_not_of("0123456789") == comma) {
      return static_cast<std::uint32_t>(std::stoul(line.substr(0, comma)));
    }
    end = begin - 1;
  }
  return std::nullopt;
}

json postmortem_summary(const std::string& trace_csv, const std::string& reason, const std::string& scenario,
                        int robots, int seed) {
  const auto last = last_trace_step(trace_csv);
  json s;
  s["completed"] = false;
  s["postmortem"] = true;
  s["scenario"] = scenario;
  s["robots"] = robots;
  s["seed"] = seed;
  s["time_steps"] = last ? *last + 1 : 0;
  s["failure"] = reason + (last ? " at step " + std::to_string(*last) + " (trace.csv holds steps 0 to " +
                                      std::to_string(*last) + ")"
                                : std::string(" before step 0 (trace.csv holds no step)"));
  return s;
}

void ResultsWriter::trace(const TraceRow& row) { trace_ << format_trace_row(row); }

void ResultsWriter::robot(const RobotRow& r) {
  if (!robots_.is_open()) return;
  robots_ << fmt::format("{},{},{},{:.2f},{:.2f},{}\n", r.step, r.id, to_string(r.specialty), r.position.x(),
                         r.position.y(), to_string(r.behavior));
}

void ResultsWriter::flush() {
  trace_.flush();
  robots_.flush();
}

void ResultsWriter::write(const json& summary, const scenario::Scenario& s, const std::vector<geom::Pose>& plan,
                          const std::vector<TraceSample>& samples) const {
  const std::filesystem::path dir(dir_);
  std::ofstream(dir / "summary.json") << summary.dump(2) << "\n";
  std::ofstream(dir / "plot_path.svg") << path_svg(s, plan, samples);
  std::ofstream(dir / "plot_deviation.svg") << deviation_svg(samples, s.object_diameter());
  std::ofstream(dir / "report.md") << report_markdown(summary);
  spdlog::info("results in {}", (dir / "summary.json").string());
}

}  // namespace rp::controller
