#pragma once
// The run's results (DESIGN.md "Results of a run"): trace.csv and
// robots.csv written as the run goes, and at its end summary.json,
// plot_path.svg, plot_deviation.svg and report.md. Pure: no DDS; the Run
// fills a RunRecord, this unit turns it into files.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/common/traffic.hpp"
#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/metrics.hpp"
#include "rigorpush/controller/report.hpp"
#include "rigorpush/controller/traffic_model.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rp::controller {

/// The planner's answer, as the controller keeps it.
struct PlanResult {
  std::uint32_t request_id = 0;
  bool ok = false;
  std::string error;
  std::string planner;
  std::vector<geom::Pose> poses;
  std::uint32_t segments = 0;
  std::uint32_t rotations = 0;
  double length = 0.0;  ///< px
  double cost = 0.0;
  double planning_ms = 0.0;
};

/// The key of robot `id`'s report ("robot_7").
inline std::string robot_report_key(std::uint16_t id) { return "robot_" + std::to_string(id); }

/// One node's end-of-run report: traffic per topic class, drops, and a
/// robot's steps per behaviour.
struct NodeTraffic {
  std::string node;  ///< "physics", "planner", "robot"
  std::uint16_t robot_id = kNoRobot;
  std::map<std::string, TopicTraffic> topics;
  std::uint64_t dropped = 0;
  std::vector<std::uint32_t> behavior_steps;  ///< indexed by Behavior
  /// "physics", "planner", "robot_7".
  std::string key() const { return node == "robot" ? robot_report_key(robot_id) : node; }
};

/// Everything summary.json is made of, as the Run holds it at the end.
struct RunRecord {
  const scenario::Scenario& scenario;
  std::uint32_t seed;
  RunPhase phase;
  const std::string& failure;
  std::optional<std::uint32_t> applied_step;  ///< last world applied: the run's last step
  std::uint32_t taxi_steps;
  double wall_s;
  double discovery_s;
  const RunMetrics& metrics;
  const ThesisTrafficModel& thesis_model;
  geom::Pose object_pose;
  const std::optional<PlanResult>& plan;
  const std::vector<std::uint16_t>& lost_robots;
  const Fleet& fleet;
  const std::map<std::uint16_t, std::uint32_t>& joined_step;
  const std::map<std::string, NodeTraffic>& reports;
  const std::vector<std::string>& expected_reports;
  const std::map<std::string, TopicTraffic>& own_traffic;  ///< the controller's own writes
  const DropCounter& drops;

  /// Time-steps run (0 before the first world).
  std::uint32_t time_steps() const { return applied_step ? *applied_step + 1 : 0; }
};

/// summary.json's document.
nlohmann::json summary_json(const RunRecord& r);

/// One row of robots.csv.
struct RobotRow {
  std::uint32_t step = 0;
  std::uint16_t id = 0;
  Specialty specialty = Specialty::Pusher;
  geom::Vec2 position{0, 0};  ///< px
  Behavior behavior = Behavior::Waiting;
};

/// The results directory of one run: the traces as the run goes, the
/// summary and pictures at its end.
/// The last time-step a trace.csv's text holds whole (a row cut short by a
/// dying writer does not count); nullopt when it holds none.
std::optional<std::uint32_t> last_trace_step(const std::string& trace_csv);

/// The summary of a run whose controller died before writing one: not
/// completed, the failure `reason` and the steps `trace_csv` holds, and the
/// run's identity. Marked "postmortem": true.
nlohmann::json postmortem_summary(const std::string& trace_csv, const std::string& reason,
                                  const std::string& scenario, int robots, int seed);

class ResultsWriter {
 public:
  /// Creates `dir` and opens trace.csv (and robots.csv when `robot_trace`);
  /// throws naming the file when it cannot be written.
  ResultsWriter(std::string dir, bool robot_trace);

  void trace(const TraceRow& row);
  void robot(const RobotRow& row);
  bool robot_trace() const { return robots_.is_open(); }
  void flush();
  /// Writes summary.json, plot_path.svg, plot_deviation.svg and report.md.
  void write(const nlohmann::json& summary, const scenario::Scenario& s, const std::vector<geom::Pose>& plan,
             const std::vector<TraceSample>& samples) const;

 private:
  std::string dir_;
  std::ofstream trace_;
  std::ofstream robots_;
};

}  // namespace rp::controller
