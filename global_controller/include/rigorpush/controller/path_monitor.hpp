#pragma once
// The path monitor of thesis Algorithm 4.2 with the push/rotation stability
// checks of Algorithms 4.5 and 4.6 (errata of DESIGN.md applied: a sub-task
// starts when the deviation *exceeds* its threshold; 4.5 line 6 is c - d).
//
// It watches M each time-step, completes tasks, raises the realignment,
// reorientation and temporary-push sub-tasks, and measures the deviation.
// Units: px, radians, steps.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/formation.hpp"
#include "rigorpush/controller/monitor_params.hpp"
#include "rigorpush/controller/navigation.hpp"
#include "rigorpush/controller/speed_policy.hpp"
#include "rigorpush/controller/stabilizer.hpp"
#include "rigorpush/controller/stall.hpp"
#include "rigorpush/controller/task_list.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rp::controller {

/// The couple that turns M (a rotation, or a push's reorientation): whether
/// both sides have begun, and a reorientation's progress.
struct CoupleState {
  bool manned = false;                     ///< both sides at their points (or the wait ran out)
  std::uint32_t wait_since = 0;            ///< step it began waiting to be manned
  double orient_best = 0.0;                ///< smallest |heading error| of the current reorientation, rad
  std::uint32_t orient_best_step = 0;      ///< step it was reached
  std::uint32_t orient_blocked_until = 0;  ///< no reorientation starts before this step (after a stall)
  /// px: the least distance still to go a reorientation's push has reached
  /// since the couple formed; C slid back from it counts as drift.
  double least_remaining = std::numeric_limits<double>::infinity();
  /// A new couple (or none) from `step`: it waits to be manned again.
  void restart(std::uint32_t step) {
    manned = false;
    wait_since = step;
    least_remaining = std::numeric_limits<double>::infinity();
  }
};

/// One temporary push (Algorithm 4.6): along `axis` (unit, world) until C
/// reaches `target`'s foot on it (px, world).
struct TemporaryLeg {
  geom::Vec2 axis{1, 0};
  geom::Vec2 target{0, 0};
  bool square = false;  ///< along an edge's normal through C, not along the way itself
};

/// The temporary push that takes C from `object`'s position towards
/// `target` (p_i), px: along the square push (an inward edge normal a
/// pusher can push along through C) nearest the way, to p_i's foot on it,
/// or along the way itself if no square push gains more than `min_gain`
/// px (a leg that short would end as it starts). `shape` is M in its body
/// frame.
TemporaryLeg temporary_leg(const geom::Polygon& shape, const geom::Pose& object, const geom::Vec2& target,
                           double robot_diameter, double min_gain = 0.0);

/// What the monitor saw of one robot this step.
struct RobotView {
  std::uint16_t id = 0;
  Specialty specialty = Specialty::Pusher;
  geom::Vec2 position{0, 0};
  bool lost = false;
  bool taxiing = false;  ///< still on (or waiting for) its taxi from the entrance
};

class PathMonitor {
 public:
  PathMonitor(std::vector<Task> tasks, geom::Polygon shape, StabilizerParams sp, MonitorParams mp);

  /// Applies the overhead camera's view of step k: M's pose, its velocity
  /// (px/s) and spin (rad/s, counter-clockwise), and the robots.
  void update(std::uint32_t step, const geom::Pose& object, const geom::Vec2& velocity,
              const std::vector<RobotView>& robots, double omega = 0.0);

  bool finished() const { return finished_; }
  /// True while the last task is done and M is settling to rest.
  bool settling() const { return index_ >= tasks_.size() && !finished_; }
  std::size_t task_index() const { return index_; }
  std::size_t task_count() const { return tasks_.size(); }
  /// The current task; a Done task once all are complete.
  const Task& task() const;
  SubTask subtask() const { return subtask_; }
  /// Task whose frame the robots use now: the next task during a reposition.
  const Task& frame_task() const;
  /// True if the next task needs `r` at its slot when it starts: before a
  /// push, its workers (push_workers); before a rotation, the couple's first
  /// rows. The others may still be on their way, a push's spares anywhere,
  /// a rotation's only from beyond the repositioning lanes round the sweep.
  bool works_next(const RobotView& r) const;
  /// True if a robot at `p` (px) stands in the next push's way (while the
  /// frame is a push): ahead of M's front face and within kInWayRadius
  /// diameters of the hull of M now and M moved kRepositionClearance
  /// diameters along the push. The push waits for it to leave, and it
  /// leaves at once, through its own team's row leaving too.
  bool in_push_way(const geom::Vec2& p) const;
  /// px M would go along `axis` before it touches the nearest of the
  /// push's spares not at its rest slot (0: touching); infinity if none
  /// within kClearAheadReach diameters.
  double clear_ahead(const geom::Vec2& axis) const;
  /// True if robot `id` is a spare of this push: beyond the whole rows of
  /// its balance point's columns that the push's force needs (one row for
  /// a light M). A part row behind the first pushes off C: 16 pushers in
  /// rows of 6 left 4 in a third row, and exp5 at 48 robots spent 5430 of
  /// its 8878 push steps realigning at 30% speed. An adjuster's rows
  /// behind the first pushed the first into M: 16 left adjusters of exp1
  /// at 48 robots overshot every realignment, and the right side's took it
  /// back (push deviation 2.43%). Spares stand by at their rest slots.
  bool push_spare(std::uint16_t id, Specialty s) const;
  /// The couple the current rotation needs (couple_size: one robot a side
  /// in one row for a light M; so for every reorientation).
  CoupleSize couple_needs() const;
  /// The most robots a side any rotation of the plan needs in its couple
  /// (couple_size at each rotation's pose and frame); 1 without rotations.
  int largest_couple() const;
  /// Robots side `s` (an adjuster specialty) lacks for the couple's torque
  /// now; 0 for the pushers.
  int couple_shortfall(Specialty s) const;
  /// Where side `s`'s couple point is now, px.
  geom::Vec2 couple_point_at(Specialty s) const { return stabilizer_.point(couple_point(s)); }
  /// How many of a team of `team` robots of specialty `s` work at its
  /// balance point in a push: the force's count (cruise_pushers) in whole
  /// rows of the columns that many stand in, centred on the point as a team
  /// of that size. A part row behind the first pushes off C (16 pushers in
  /// rows of 6 left 4 in a third row: exp5 at 48 robots realigned 5430 of
  /// its 8878 push steps); more workers than the force needs only shove M
  /// off its line (a row of 5 of exp1's 16 left adjusters at 48 robots threw
  /// C from 0.5 px left to 0.5 px right in every realignment; one does not).
  int push_workers(Specialty s, int team) const;
  /// The workers a team of `team` rests in its balance point's columns
  /// (TeamSlot::workers): the push's workers while the frame is a push, 0
  /// otherwise.
  int resting_workers(Specialty s, int team) const;
  /// True if the robot's working point now is a place to stand by (a
  /// push's spare, a couple's members beyond its first row): its reply says
  /// so and it counts as waiting there, not working.
  bool standing_by(std::uint16_t id, Specialty s) const;
  /// Where robot `id` waits for the next push, px, if this push sent it
  /// ahead (plan_staging): a spare of this push, at a rest slot of the next
  /// push's frame at this push's end, in the specialty the new deal will
  /// give its team. It stands by there.
  std::optional<geom::Vec2> staged(std::uint16_t id) const;
  /// The way M still goes in this push (the hull of M now and M at the
  /// push's end), grown by the innermost repositioning lane, px: a staged
  /// robot goes round it and sees its slot only past it.
  geom::Polygon staging_keep_out() const;
  /// Tasks begun so far (a re-issued task begins again): changes exactly
  /// when a new task starts.
  std::uint32_t tasks_begun() const { return tasks_begun_; }
  const Stabilizer& stabilizer() const { return stabilizer_; }

  /// Rest point a robot of this specialty waits at in the current frame.
  PointType rest_point(Specialty s) const;
  /// Share of MAX_SPEED a robot seeking a balance point should use now
  /// (slows the pushers near a segment end, gentle small corrections).
  /// `robot` is the asking robot (id and position, px) when known: an
  /// adjuster that reached its rotation point before the other side waits
  /// there.
  double speed_scale(Specialty s, const std::optional<RobotView>& robot = std::nullopt) const;

  /// Robots (id, px from their rest slot) that had not arrived when the
  /// last reposition gave up waiting; cleared by the call.
  std::vector<std::pair<std::uint16_t, double>> take_timed_out() { return std::exchange(timed_out_, {}); }
  /// True once robot `id` may set off round M in the current reposition
  /// (teams leave one member every reposition_interval_steps, the one
  /// furthest from M first); always true outside a reposition.
  bool reposition_released(std::uint16_t id, std::uint32_t step) const { return steps_since_turn(id, step) >= 0; }
  /// What steps_since_turn says outside a reposition: "long since".
  static constexpr std::int64_t kLongSince = std::numeric_limits<std::int64_t>::max();
  /// Time-steps since robot `id`'s turn to set off came in the current
  /// reposition: negative before it, kLongSince outside a reposition.
  std::int64_t steps_since_turn(std::uint16_t id, std::uint32_t step) const;
  /// Where robots may park (rest slots skip the rest); default: anywhere.
  void set_free_space(FreePoint free) { free_ = std::move(free); }
  /// A member's place in its team as of the last update (formation.hpp).
  TeamSlot slot(std::uint16_t id, Specialty s) const;
  /// Ranks every team anew for the reposition that has just begun (call it
  /// after the new deal, with the specialties it dealt): the team's rest
  /// slots, front row first, each take the nearest member not yet placed,
  /// and the ranks hold until the next reposition. A team standing at its
  /// slots keeps them; a team coming from elsewhere fills the front row
  /// with the members that get there first, so the push does not wait for
  /// the last ones to set off (by id, exp1's 48 robots waited 400 steps a
  /// reposition for the front row while the rest had arrived).
  void rank_teams(const std::vector<RobotView>& robots);
  /// Where robot `id` of specialty `s` stands for point `t` now, px.
  geom::Vec2 point_for(PointType t, std::uint16_t id, Specialty s) const;

  /// Deviation of C this step and which measure it belongs to.
  double deviation() const { return measure_.deviation; }
  bool deviation_is_rotate() const { return measure_.deviation_rotate; }
  /// The deviation C at `c` (px) would have against the current frame, as
  /// deviation() takes it, and whether it is a rotation's: the run measures
  /// the true C this way while the monitor steers by the camera's.
  std::pair<double, bool> deviation_at(const geom::Vec2& c) const;
  /// A couple whose second side cannot get to its point (a wall, a jam)
  /// starts anyway after this many steps rather than wait for ever; the
  /// balance feedback then holds C.
  static constexpr std::uint32_t kMannedTimeoutSteps = 240;
  /// A manned reorientation that has not gained kProgressEpsilon rad for
  /// this many steps ends, and none starts for kOrientRestSteps (a stalled
  /// couple would otherwise hold the run for ever; the rest is long enough
  /// for the pushers to come back from their rest points at a segment's
  /// slow end and finish it, so the next couple forms afresh).
  static constexpr std::uint32_t kOrientStallSteps = 120;
  static constexpr std::uint32_t kOrientRestSteps = 480;
  static constexpr double kProgressEpsilon = 1e-4;
  /// Where M's path begins, px.
  geom::Vec2 start_position() const { return tasks_.empty() ? object_.position() : tasks_.front().from; }
  /// Progress along the whole path, 0..1.
  double progress() const;

  /// Stall detection (stall.hpp): the window and what counts as progress.
  void set_stall_params(StallParams p) { stall_ = StallDetector(p); }
  /// True when the current push or rotation has made no progress for the
  /// stall window (until a recovery or the next task).
  bool stalled() const { return stall_.stalled(); }
  /// One line: the task, its sub-task, M's pose and how long it stalled.
  std::string stall_report(std::uint32_t step) const;
  /// Recovery rung (a): the teams go back to their rest slots (a reposition
  /// in the current task's frame) and the task starts again.
  void reissue_task(std::uint32_t step, const std::vector<RobotView>& robots);
  /// Recovery rung (b): the tasks from the current one on are replaced by
  /// `tasks` (a new plan from M's pose); the stall watch starts afresh.
  void replace_rest(std::vector<Task> tasks, std::uint32_t step, const std::vector<RobotView>& robots);
  /// Count of pushes and rotations completed so far (repositions not).
  std::size_t moves_completed() const { return moves_completed_; }

 private:
  // One update, in named steps.
  /// Where C and M's heading stand against the task's frame.
  void measure(const geom::Vec2& c, double theta, const geom::Vec2& velocity);
  /// True when the current task is done (a reposition may time out).
  bool task_complete(std::uint32_t step, const std::vector<RobotView>& robots);
  /// To the next task (a final re-centre first, if C was left off the goal).
  void advance(std::uint32_t step, const std::vector<RobotView>& robots, const geom::Vec2& c);
  /// Realignment and reorientation of a push (Algorithm 4.5).
  void push_subtask(std::uint32_t step);
  /// The temporary push of a rotation (Algorithm 4.6).
  void rotate_subtask(std::uint32_t step, const geom::Pose& object);
  /// Begins a temporary push from `object` towards p_i; `for_block` when
  /// the offset at the target heading, not the threshold, called it (it then
  /// runs to its end).
  void start_temporary_push(const geom::Pose& object, bool for_block);
  /// True when a square temporary push can take C towards p_i from `object`.
  bool recentrable(const geom::Pose& object) const;
  /// The current rotation's temporary leg from `object` (temporary_leg).
  TemporaryLeg leg_from(const geom::Pose& object) const;
  /// A rotation's C close enough to p_i to end it: within the end offset,
  /// or within the recentre threshold where no square push would gain.
  bool rotation_centred(const geom::Pose& object) const;
  /// Px left along the temporary push's axis to its target's foot, C at `c`.
  double temp_leg_remaining(const geom::Vec2& c) const;
  /// After the last task: M settles to rest.
  void settle(std::uint32_t step, const geom::Vec2& c, const geom::Vec2& velocity);
  /// True while a realignment's push has a component back along the push.
  bool correction_pushes_back() const;
  /// True while the push's pushers push on an edge not square to it: their
  /// own push then drifts M sideways (Measure::oblique_push).
  bool pushers_edge_oblique() const;
  /// The couple a rotation of sense `ccw` needs at stabilizer frame `st`.
  CoupleSize couple_in(const Stabilizer& st, bool ccw) const;
  /// The adjusters a realignment's correction calls on, if one is under way.
  std::optional<Specialty> correcting_side() const;
  /// True when a worker of the correcting side stands at its balance point
  /// (within kMannedRadius diameters of it).
  bool correction_at_m() const;
  /// Active members of specialty `s` now.
  int team_size(Specialty s) const;
  /// The push workers specialty `s`'s team has now (push_workers).
  int team_workers(Specialty s) const;
  /// False while a realignment's correcting side is too weak to slide M at
  /// rest on its own (its workers' force against μ·m·g).
  bool correction_slides() const;
  /// C `off` px from the goal is on it: within the final tolerance, or
  /// within the final window where nobody can bring it nearer at rest.
  bool on_goal(double off) const;
  /// The share of a robot in the couple (couple_active()).
  double couple_speed(Specialty s, const std::optional<RobotView>& robot) const;

  /// The active members by specialty and their positions, from `robots`.
  void see_teams(const std::vector<RobotView>& robots);
  void begin_task(std::uint32_t step, const std::vector<RobotView>& robots);
  /// Sends a push's spares ahead to the next push's rest slots (staged).
  void plan_staging();
  /// Moves `p` out along the ray from `c` (M's centre at a turn to come) to
  /// beyond the disk M sweeps; false if a wall stands in that way.
  bool out_of_sweep_at(const geom::Vec2& c, geom::Vec2& p) const;
  /// True if a spare of this push may be sent ahead: never one of a
  /// reorientation couple's first rows.
  bool can_stage(std::uint16_t id, Specialty s) const;
  /// The order each team sets off in the current reposition: the next
  /// task's workers first, then outermost first.
  void order_reposition(const std::vector<RobotView>& robots);
  /// At a push's start, ranks its pushers' workers by where they stand
  /// across the push, so each takes the column nearest it.
  void rank_workers_by_column();
  /// A path whose last task left C off the goal (a rotation's drift, a push
  /// overrun): one more push (with its reposition) brings C back onto it.
  void append_final_recentre(const geom::Vec2& c);
  /// A path whose last task left M's heading off the goal's, C on the goal:
  /// a turn in place (with its reposition) from `theta` (rad) back to it.
  void append_final_turn(double theta);
  /// At most this many final re-centres and turns per plan: each is a move of
  /// its own, and one that keeps overrunning is for the stall watch.
  static constexpr int kMaxFinalRecentres = 3;
  void update_stabilizer();
  /// The stall watch's measures of this step.
  void feed_stall(std::uint32_t step);
  /// The frame robots keep after the last task.
  void set_done_task();
  bool robots_ready(const std::vector<RobotView>& robots) const;
  /// Robot diameters from M's way a robot still counts as in it: its
  /// radius and a tenth of a diameter.
  static constexpr double kInWayRadius = 0.6;
  /// Robot diameters ahead of M that clear_ahead looks: the pushers' slow
  /// distance (3 diameters) and one more.
  static constexpr double kClearAheadReach = 4.0;
  /// `p` moved out along the ray from C to beyond the disk M sweeps turning
  /// (plus kSweepClearance diameters), if it is inside and the place is free.
  geom::Vec2 outside_sweep(const geom::Vec2& p) const;
  /// Where a couple's spare member waits through a rotation, px: where
  /// `robot` is if that is clear of the sweep and near M (within kSpareBand,
  /// or no farther out than `slot`), `slot` if farther; inside the sweep,
  /// straight out from C to its edge, else `slot`.
  geom::Vec2 clear_of_sweep(const geom::Vec2& robot, const geom::Vec2& slot) const;
  /// px from C to the sweep's edge: M's farthest vertex plus kSweepClearance diameters.
  double sweep_edge() const;
  /// Diameters beyond M's sweep a robot standing by in a rotation waits at:
  /// the innermost repositioning lane's clearance.
  static constexpr double kSweepClearance = kRepositionClearance;
  /// Diameters beyond M's sweep a spare member may stay at through a
  /// rotation: the outermost repositioning lane (navigation.cpp: 1.4 + 4 ×
  /// 1.2 diameters off M).
  static constexpr double kSpareBand = 6.2;
  /// How far a robot stands from its own slot of point `t`, px.
  double off_slot(PointType t, const RobotView& r) const;
  /// True while the adjusters turn M by a couple: a rotation, or a
  /// reorientation during a push.
  bool couple_active() const;
  /// The rotation point an adjuster of `s` pushes at in the current couple.
  PointType couple_point(Specialty s) const;
  /// True if side `s`'s push at its couple point turns M the couple's way.
  bool side_turns(Specialty s) const;
  /// True when an adjuster of each side that turns M stands at its couple
  /// point.
  bool couple_manned(const std::vector<RobotView>& robots) const;
  /// M counts as at rest when its coast is below this share of the angle
  /// tolerance: a rotation that ran past its target ends then.
  static constexpr double kAtRestTurn = 0.1;
  static constexpr double kMannedRadius = 1.2;  ///< robot diameters from a rotation point
  /// Robot diameters from its rest slot: where a robot counts itself parked
  /// (robot_brain: within half a diameter plus one of its point).
  static constexpr double kReadyRadius = 1.5;

  std::vector<Task> tasks_;
  Stabilizer stabilizer_;
  MonitorParams params_;
  SpeedPolicy speed_;
  std::size_t index_ = 0;
  SubTask subtask_ = SubTask::None;
  std::uint32_t tasks_begun_ = 0;
  std::uint32_t task_started_ = 0;
  bool started_ = false;
  bool finished_ = false;
  std::uint32_t settle_started_ = 0;
  geom::Pose object_{};
  double omega_ = 0.0;  ///< M's spin this step, rad/s
  Measure measure_;
  std::map<Specialty, std::vector<std::uint16_t>> teams_;  ///< active members by specialty
  std::map<std::uint16_t, geom::Vec2> positions_;          ///< active members' positions this step, px
  std::map<std::uint16_t, int> reposition_order_;          ///< place in its team's queue of the current reposition
  std::map<std::uint16_t, int> rank_key_;                  ///< rank in its team since the last rank_teams
  /// Each team's members' ranks as team_slot gives them, made once after
  /// teams_ or rank_key_ change: a slot per request was a sort of its team,
  /// O(n² log n) a step (13% of the controller's time at 96 robots).
  mutable std::map<Specialty, std::map<std::uint16_t, int>> ranks_;
  mutable bool ranks_fresh_ = false;
  const std::map<std::uint16_t, int>& ranks_of(Specialty s) const;
  std::map<std::uint16_t, geom::Vec2> staged_;             ///< spares sent ahead in this push, to their slot (px)
  FreePoint free_;
  double sweep_radius_ = 0.0;  ///< px from C to M's farthest vertex
  std::vector<std::pair<std::uint16_t, double>> timed_out_;
  geom::Vec2 temp_axis_body_{1, 0};  ///< push direction of a temporary push, M's body frame
  geom::Vec2 temp_axis_world_{1, 0};
  geom::Vec2 temp_target_{0, 0};  ///< where the temporary push ends (its foot on the axis), world px
  bool temp_for_block_ = false;  ///< the temporary push began for the offset at the target heading
  CoupleState couple_;
  Task done_task_{};
  double total_length_ = 0.0;
  double done_length_ = 0.0;
  int final_recentres_ = 0;  ///< final re-centring pushes appended since the plan
  StallDetector stall_{StallParams{}};
  std::size_t moves_completed_ = 0;
};

}  // namespace rp::controller
