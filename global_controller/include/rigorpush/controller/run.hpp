#pragma once
// The run's policy (DESIGN.md "Time-steps", "Bad input"), as a pure core:
// its phases (planning, waiting for the robots, running, completed or
// failed), registration and late joiners, lost robots and the
// missing-specialty failure, requests that wait for their step's world,
// the step limit and the timeouts. Time is given to every call that needs
// it; there is no clock inside.
//
// The node feeds it samples converted to core types and sends what it puts
// in its outbox, in order.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/noise.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/common/traffic.hpp"
#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/metrics.hpp"
#include "rigorpush/controller/navigation.hpp"
#include "rigorpush/controller/path_monitor.hpp"
#include "rigorpush/common/pose_filter.hpp"
#include "rigorpush/controller/progress.hpp"
#include "rigorpush/controller/report.hpp"
#include "rigorpush/controller/results.hpp"
#include "rigorpush/controller/stall.hpp"
#include "rigorpush/controller/target_provider.hpp"
#include "rigorpush/controller/traffic_model.hpp"

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rp::controller {

struct RunParams {
  std::uint32_t seed = 1;
  double plan_timeout_s = 60.0;       ///< the planner must answer within this, s
  double plan_resend_s = 1.0;         ///< the plan request goes again after this, s (a VOLATILE match can miss it)
  double register_timeout_s = 120.0;  ///< every robot must register within this of the launch, s
  double physics_timeout_s = 10.0;    ///< a running experiment without a world for this long fails, s
  int status_every_steps = 60;        ///< rp/run_status goes out every this many steps besides phase changes
  /// A re-plan's answer takes effect this many steps after its request,
  /// however early it arrives, and the lockstep holds at that step until it
  /// does: the step a new path starts at never depends on the planner's
  /// wall time. 100 steps: 0.5 s at 12 robots, 1.3 s at 48 (75 steps/s).
  std::uint32_t replan_wait_steps = 100;
  /// The longest the lockstep may hold for a re-plan, s: under the physics
  /// server's default 5-s robot timeout, so robots are not lost waiting.
  double replan_hold_s = 3.0;
};

/// A robot's gc_request, converted.
struct Request {
  Query query;
  std::uint32_t seq = 0;
  bool register_only() const { return query.queries & query::kRegister; }
};

/// One gc_reply to send: to robot `robot_id`.
struct Reply {
  std::uint16_t robot_id = 0;
  std::uint32_t step = 0;
  std::uint32_t seq = 0;
  Answer answer;
  bool registration = false;  ///< only status, specialty and spawn are filled
};

/// A robot as the physics server's world sample reports it.
struct WorldRobot {
  std::uint16_t id = 0;
  geom::Vec2 position{0, 0};  ///< px
  bool lost = false;
  Behavior behavior = Behavior::Waiting;  ///< its last command's
};

/// One rp/world sample, converted.
struct WorldView {
  std::uint32_t step = 0;
  geom::Pose object{};
  geom::Vec2 object_velocity{0, 0};  ///< px/s
  double object_omega = 0.0;         ///< rad/s, counter-clockwise
  std::vector<WorldRobot> robots;
};

/// What rp/run_status says.
struct StatusView {
  RunPhase phase = RunPhase::Planning;
  std::uint32_t step = 0;
  std::uint16_t task_index = 0;
  std::uint16_t task_count = 0;
  TaskType task_type = TaskType::None;
  double progress = 0.0;
  std::string reason;
};

/// What rp/fleet says.
struct FleetView {
  std::uint32_t revision = 0;
  bool started = false;
  std::vector<Member> members;  ///< dealt members only
};

/// The planner request to (re)send: id 1 is the run's plan (start to goal),
/// a higher id a re-plan of the rest of the path from M's pose.
struct PlanRequestOut {
  std::uint32_t request_id = 1;
  geom::Pose start{};
  geom::Pose goal{};
  double buffer = -1.0;  ///< px per side of M'; <0: the scenario's
};

/// One stall and what was done about it.
struct Recovery {
  std::uint32_t step = 0;
  Rung rung = Rung::kFail;
  std::string stall;  ///< PathMonitor::stall_report
};

using Outgoing = std::variant<StatusView, FleetView, Reply, PlanRequestOut>;

class Run {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;

  Run(scenario::Scenario scenario, RunParams params, TimePoint launched);

  /// Announces the run and asks for the plan.
  void begin(TimePoint now);
  void on_plan(const PlanResult& plan);
  void on_request(const Request& r);
  /// A world sample arrived at `now` (the physics server is alive).
  void on_world(const WorldView& w, TimePoint now);
  void on_contacts(const std::vector<ContactRecord>& contacts);
  void on_report(const NodeTraffic& r);
  /// Timeouts, the plan request's resend, the start once every robot is in.
  void tick(TimePoint now);
  /// The user stopped the run (SIGINT/SIGTERM).
  void interrupt();
  /// The run has ended at `now` (for its wall time).
  void end(TimePoint now);
  /// A sample the node could not convert: dropped, counted, logged once.
  void drop(const std::string& reason, const std::string& detail);

  /// What to send, in order, since the last call.
  std::vector<Outgoing> take_outbox() { return std::exchange(outbox_, {}); }
  /// Trace rows (and robots.csv rows) since the last call.
  std::vector<TraceRow> take_trace() { return std::exchange(trace_, {}); }
  std::vector<RobotRow> take_robot_rows() { return std::exchange(robot_rows_, {}); }
  /// Keep robots.csv rows (off by default).
  void record_robots(bool on) { record_robots_ = on; }

  RunPhase phase() const { return phase_; }
  bool over() const { return is_terminal(phase_); }
  const std::string& failure() const { return failure_; }
  const Fleet& fleet() const { return fleet_; }
  const scenario::Scenario& scenario() const { return scenario_; }
  StatusView status() const;
  /// The figures of the progress line, once a world of the run was applied.
  std::optional<Progress> progress(TimePoint now);
  /// Reports still expected ("planner", "physics", each robot not lost).
  std::vector<std::string> expected_reports() const;
  bool all_reports_in() const;

  /// summary.json; `own_traffic` is the controller's own writes per topic.
  nlohmann::json summary(const std::map<std::string, TopicTraffic>& own_traffic) const;
  const std::vector<geom::Pose>& plan_poses() const { return plan_poses_; }
  /// The step limit in force (the scenario's, or derived from the plan).
  std::uint32_t step_limit() const { return step_limit_; }
  const std::vector<Recovery>& recoveries() const { return recoveries_; }
  const std::vector<TraceSample>& samples() const { return samples_; }

 private:
  static NavigationParams navigation_params(const scenario::Scenario& s);
  void fail(const std::string& reason);
  void publish_status() { outbox_.emplace_back(status()); }
  void publish_fleet();
  void register_robot(const Request& r);
  /// Answers a request with `why` instead of an answer (the run is over,
  /// the fleet full, the robot lost): the robot leaves with the reason
  /// instead of asking again.
  void refuse(const Request& r, ReplyStatus why);
  void answer(const Request& r);
  void start(TimePoint now);
  /// The world's robots as the monitor sees them; books their behaviours and
  /// notes the ones physics reports lost.
  std::vector<RobotView> robot_views(const WorldView& w);
  // At a reposition's start, deals the teams anew so they walk least, and
  // ranks each team's members for their new slots.
  void redeal_for_reposition(std::uint32_t k);
  // The new deal itself (nearest_deal), at every reposition but the first.
  void deal_nearest(std::uint32_t k);
  // Lends idle robots to the specialties this step needs and nobody holds.
  void switch_roles_now(std::uint32_t k);
  // Calls pushers into a heavy M's rotation couple (reinforce_couple) and
  // sends them back once the rotation is over.
  void call_couple_now(std::uint32_t k);
  void lose(std::uint16_t id, std::uint32_t step);
  void record_step(std::uint32_t k);
  /// The camera's view of step `w.step`, filtered: sets estimate_.
  void sense(const WorldView& w);
  /// summary.json's "sensing": the noise, the filter, and what they did.
  nlohmann::json sensing_json() const;
  // Recovery (run_recovery.cpp).
  /// The physics check before the start: can the pushers slide M at all?
  std::optional<std::string> push_force_problem() const;
  /// A stalled task: the ladder's next rung.
  void recover(std::uint32_t k, const std::vector<RobotView>& views);
  /// A re-plan's answer: the rest of the path is replaced, or the run fails.
  void on_replan(const PlanResult& r);
  void request_replan();
  /// The lockstep is held at the re-plan's due step (its answer is late).
  bool holding() const { return replan_pending_ != 0 && applied_step_ && *applied_step_ >= replan_due_; }
  /// Applies the re-plan's answer at its due step and answers the step.
  void apply_replan();
  void set_step_limit(const PlanResult& r, std::uint32_t from_step);
  /// The plan's tasks, each rotation in its best couple's frame.
  std::vector<Task> tasks_for(const std::vector<geom::Pose>& poses) const;
  void answer_pending(std::uint32_t k);
  double seconds(TimePoint from, TimePoint to) const { return std::chrono::duration<double>(to - from).count(); }

  scenario::Scenario scenario_;
  RunParams params_;
  Fleet fleet_;
  Navigator navigator_;
  std::optional<PathMonitor> monitor_;
  std::optional<PathProgress> path_progress_;  ///< along plan_, remade with each new plan
  std::uint32_t progress_plan_ = 0;            ///< request id of the plan path_progress_ follows
  std::optional<TargetProvider> provider_;
  RunMetrics metrics_;
  ThesisTrafficModel thesis_model_;
  DropCounter drops_;
  std::optional<PlanResult> plan_;
  std::vector<geom::Pose> plan_poses_;

  RunPhase phase_ = RunPhase::Planning;
  std::string failure_;
  TimePoint launched_;
  std::optional<TimePoint> started_at_;
  std::optional<TimePoint> last_world_at_;
  TimePoint plan_sent_{};
  double discovery_s_ = 0.0;
  double wall_s_ = 0.0;
  std::optional<std::uint32_t> applied_step_;  ///< last world applied (the run's last step)
  std::uint32_t taxi_steps_ = 0;
  geom::Pose object_pose_{};  ///< M's true pose: what the results measure
  /// What the controller knows of M: the camera's pose, filtered. M's
  /// polygon there, and the robots where the camera sees them, are what it
  /// steers by (Run::sense).
  geom::Pose estimate_{};
  geom::Polygon object_poly_;
  RobotPositions positions_;
  noise::Camera camera_;
  std::optional<PoseFilter> filter_;
  PredictionResidual residual_;
  std::uint64_t subtask_switches_ = 0;  ///< the monitor's sub-task changes: where chatter shows
  SubTask last_subtask_ = SubTask::None;
  std::map<std::uint16_t, Request> pending_;  ///< requests for a step not applied yet
  std::vector<std::uint16_t> lost_robots_;
  std::vector<std::uint16_t> couple_called_;  ///< pushers lent to the current rotation's couple
  std::map<std::uint16_t, std::uint32_t> joined_step_;  ///< robots that joined a running experiment
  std::map<std::string, NodeTraffic> reports_;
  std::vector<TraceSample> samples_;  ///< for the plots

  RecoveryLadder ladder_;
  std::vector<Recovery> recoveries_;
  std::uint32_t next_request_id_ = 2;
  std::uint32_t replan_pending_ = 0;  ///< id of the re-plan awaited, 0: none
  double replan_buffer_ = -1.0;       ///< its buffer, px (halved when M is too near an obstacle for M')
  std::uint32_t replan_due_ = 0;      ///< the step whose end the re-plan takes effect at
  std::optional<PlanResult> replan_answer_;  ///< arrived before its due step
  std::optional<TimePoint> held_since_;      ///< the lockstep waits for the re-plan since
  std::uint32_t step_limit_ = 0;
  std::uint32_t first_step_limit_ = 0;  ///< the first plan's derived limit
  std::uint32_t redealt_at_ = 0;  ///< PathMonitor::tasks_begun() of the last deal
  double physical_bound_ = 0.0;         ///< the first plan's physical lower bound, time-steps
  std::size_t moves_seen_ = 0;        ///< monitor's moves_completed at the last step
  std::vector<RobotView> last_views_;

  std::vector<Outgoing> outbox_;
  std::vector<TraceRow> trace_;
  std::vector<RobotRow> robot_rows_;
  bool record_robots_ = false;
};

}  // namespace rp::controller
