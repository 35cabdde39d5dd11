// The run's policy, with an injected clock: phases, registration and late
// joiners, lost robots, pending requests, the step limit and the timeouts.
#include "rigorpush/controller/run.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace rp;
using namespace rp::controller;
using geom::Vec2;
using std::chrono::milliseconds;
using std::chrono::seconds;
// Inside a TEST body, RunCore names testing::Test::Run.
using RunCore = rp::controller::Run;

namespace {
const RunCore::TimePoint t0{};

scenario::Scenario small_scenario(int robots = 3) {
  scenario::Scenario s;
  s.name = "unit";
  s.workspace = {1000, 800};
  s.object.vertices = {{-50, -33}, {50, -33}, {50, 33}, {-50, 33}};
  s.start = {300, 300, 0};
  s.goal = {500, 300, 0};
  s.robots.count = robots;
  s.robots.diameter = 10;
  s.robots.entrance = {40, 40};
  s.controller.max_steps = 1000;
  return s;
}

PlanResult straight_plan() {
  PlanResult p;
  p.request_id = 1;
  p.ok = true;
  p.planner = "dijkstra";
  p.poses = {{300, 300, 0}, {500, 300, 0}};
  p.segments = 1;
  p.length = 200;
  return p;
}

Request registration(std::uint16_t id) {
  Request r;
  r.query.robot_id = id;
  r.query.step = kNoStep;
  r.query.queries = query::kRegister;
  return r;
}

Request task_query(std::uint16_t id, std::uint32_t step) {
  Request r;
  r.query.robot_id = id;
  r.query.step = step;
  r.query.queries = query::kTask;
  r.seq = step + 1;
  return r;
}

WorldView world(std::uint32_t step, const RunCore& run, std::vector<std::uint16_t> lost = {}) {
  WorldView w;
  w.step = step;
  w.object = {300, 300, 0};
  double x = 200;
  for (const auto& [id, m] : run.fleet().members()) {
    const bool is_lost = std::find(lost.begin(), lost.end(), id) != lost.end();
    w.robots.push_back({id, {x += 20, 100}, is_lost, Behavior::Waiting});
  }
  return w;
}

template <typename T>
std::vector<T> sent(RunCore& run) {
  std::vector<T> out;
  for (auto& o : run.take_outbox()) {
    if (auto* x = std::get_if<T>(&o)) out.push_back(*x);
  }
  return out;
}

/// A run through planning and registration: running at t0 + 1 s.
RunCore running(int robots = 3) {
  RunCore run(small_scenario(robots), RunParams{}, t0);
  run.begin(t0);
  run.on_plan(straight_plan());
  for (int id = 1; id <= robots; ++id) run.on_request(registration(static_cast<std::uint16_t>(id)));
  run.tick(t0 + seconds(1));
  run.take_outbox();
  return run;
}

/// A scenario whose stalls come quickly and whose limit is derived.
scenario::Scenario stalling_scenario() {
  auto s = small_scenario();
  s.controller.max_steps = 0;
  s.controller.stall_steps = 50;
  s.controller.ready_timeout_steps = 10;
  return s;
}

/// Planned, the three robots registered, running at t0 + 1 s.
void start(RunCore& run) {
  run.on_plan(straight_plan());
  for (std::uint16_t id = 1; id <= 3; ++id) run.on_request(registration(id));
  run.tick(t0 + seconds(1));
  run.take_outbox();
}
}  // namespace

TEST(Run, BeginsByAnnouncingItselfAndAskingForThePlanAgainUntilAnswered) {
  RunCore run(small_scenario(), RunParams{}, t0);
  run.begin(t0);
  auto out = run.take_outbox();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(std::get<StatusView>(out[0]).phase, RunPhase::Planning);
  EXPECT_TRUE(std::holds_alternative<PlanRequestOut>(out[1]));
  run.tick(t0 + milliseconds(900));
  EXPECT_TRUE(sent<PlanRequestOut>(run).empty());
  run.tick(t0 + milliseconds(1100));
  EXPECT_EQ(sent<PlanRequestOut>(run).size(), 1u) << "a VOLATILE match can miss the first request";
  run.on_plan(straight_plan());
  EXPECT_EQ(run.phase(), RunPhase::WaitingRobots);
  run.tick(t0 + milliseconds(2500));
  EXPECT_TRUE(sent<PlanRequestOut>(run).empty());
}

TEST(Run, APlannerThatFailsOrNeverAnswersFailsTheRun) {
  RunCore refused(small_scenario(), RunParams{}, t0);
  PlanResult bad = straight_plan();
  bad.ok = false;
  bad.error = "goal in collision";
  refused.on_plan(bad);
  EXPECT_EQ(refused.phase(), RunPhase::Failed);
  EXPECT_EQ(refused.failure(), "planner: goal in collision");

  RunCore silent(small_scenario(), RunParams{}, t0);
  silent.begin(t0);
  silent.tick(t0 + seconds(61));
  EXPECT_EQ(silent.failure(), "planner did not answer within 60 s");

  RunCore other(small_scenario(), RunParams{}, t0);
  PlanResult stray = straight_plan();
  stray.request_id = 7;
  other.on_plan(stray);
  EXPECT_EQ(other.phase(), RunPhase::Planning) << "an answer to another request is not ours";
}

TEST(Run, StartsOnceEveryRobotRegisteredAndDealsInIdOrder) {
  RunCore run(small_scenario(), RunParams{}, t0);
  run.on_plan(straight_plan());
  for (std::uint16_t id : {std::uint16_t{9}, std::uint16_t{3}}) run.on_request(registration(id));
  auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[0].answer.status, ReplyStatus::NotRegistered) << "registered, not dealt yet";
  run.tick(t0 + seconds(1));
  EXPECT_EQ(run.phase(), RunPhase::WaitingRobots);
  run.on_request(registration(5));
  run.tick(t0 + seconds(2));
  EXPECT_EQ(run.phase(), RunPhase::Running);
  const auto fleets = sent<FleetView>(run);
  ASSERT_EQ(fleets.size(), 1u);
  EXPECT_TRUE(fleets[0].started);
  EXPECT_EQ(*run.fleet().find(3)->specialty, Specialty::Pusher);
  EXPECT_EQ(*run.fleet().find(9)->specialty, Specialty::RightAdjuster);
  run.on_request(registration(3));  // a repeat: idempotent
  replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].answer.status, ReplyStatus::Ok);
  EXPECT_TRUE(replies[0].registration);
}

TEST(Run, TooFewRobotsWithinTheRegisterTimeoutFailsTheRun) {
  RunCore run(small_scenario(), RunParams{}, t0);
  run.on_plan(straight_plan());
  run.on_request(registration(1));
  run.tick(t0 + seconds(121));
  EXPECT_EQ(run.failure(), "only 1 of 3 robots registered within 120 s");
}

TEST(Run, ALateJoinerGetsTheSmallestTeamAndIsRecordedButNotAfterTheEnd) {
  RunCore run = running();
  run.on_world(world(0, run), t0 + seconds(1));
  run.take_outbox();
  run.on_request(registration(40));
  const auto fleets = sent<FleetView>(run);
  ASSERT_EQ(fleets.size(), 1u) << "the physics server learns of the joiner";
  EXPECT_EQ(fleets[0].members.size(), 4u);
  EXPECT_TRUE(run.fleet().find(40)->specialty.has_value());
  const auto summary = run.summary({});
  EXPECT_EQ(summary["robots_joined"], 1);

  RunCore over = running();
  over.interrupt();
  over.on_request(registration(41));
  EXPECT_EQ(over.fleet().find(41), nullptr) << "too late to join";
}

TEST(Run, RequestsWaitForTheirStepsWorldAndPastOnesAreDropped) {
  RunCore run = running();
  run.on_request(task_query(1, 0));
  EXPECT_TRUE(sent<Reply>(run).empty()) << "no world applied yet";
  run.on_world(world(0, run), t0 + seconds(1));
  auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].robot_id, 1);
  EXPECT_EQ(replies[0].step, 0u);
  EXPECT_EQ(replies[0].answer.task_type, TaskType::Reposition);
  run.on_request(task_query(2, 0));  // the applied step: answered at once
  EXPECT_EQ(sent<Reply>(run).size(), 1u);
  run.on_request(task_query(3, 2));  // waits for step 2
  run.on_world(world(1, run), t0 + seconds(1));
  EXPECT_TRUE(sent<Reply>(run).empty());
  run.on_request(task_query(3, 0));
  run.on_request(task_query(77, 1));
  const auto summary = run.summary({});
  EXPECT_EQ(summary["dropped_samples"]["controller"]["gc_request for a past step"], 1);
  EXPECT_EQ(summary["dropped_samples"]["controller"]["gc_request from an unregistered robot"], 1);
  run.on_world(world(2, run), t0 + seconds(1));
  EXPECT_EQ(sent<Reply>(run).size(), 1u);
}

TEST(Run, RepeatedWorldsAreIgnoredAndOldOnesDropped) {
  RunCore run = running();
  run.on_world(world(0, run), t0 + seconds(1));
  run.on_world(world(1, run), t0 + seconds(1));
  run.on_world(world(1, run), t0 + seconds(1));  // physics re-sent a stalled step
  run.on_world(world(0, run), t0 + seconds(1));
  EXPECT_EQ(run.take_trace().size(), 2u);
  EXPECT_EQ(run.summary({})["dropped_samples"]["controller"]["world sample for an old step"], 1);
}

TEST(Run, ALostRobotIsRemovedAndTheRunFailsOnlyWhenTheRestCannotDoTheWork) {
  RunCore run = running(4);  // two pushers (ids 1, 4), one adjuster each side
  run.on_world(world(0, run), t0 + seconds(1));
  run.take_outbox();
  run.on_world(world(1, run, {4}), t0 + seconds(1));
  EXPECT_EQ(run.phase(), RunPhase::Running) << "a pusher is left";
  EXPECT_EQ(sent<FleetView>(run).size(), 1u);
  const auto expected = run.expected_reports();
  EXPECT_EQ(std::count(expected.begin(), expected.end(), "robot_4"), 0) << "a lost robot sends no report";
  run.on_world(world(2, run, {4, 2}), t0 + seconds(1));
  EXPECT_EQ(run.phase(), RunPhase::Running) << "no left adjuster, but a team of two mans three specialties by switching";
  run.on_world(world(3, run, {4, 2, 3}), t0 + seconds(1));
  EXPECT_EQ(run.phase(), RunPhase::Failed);
  EXPECT_EQ(run.failure().rfind("robot 3 lost at step 3; M needs ", 0), 0u) << run.failure();
  EXPECT_NE(run.failure().find("the team has 1"), std::string::npos) << run.failure();
  EXPECT_EQ(run.summary({})["lost_robots"], (std::vector<int>{4, 2, 3}));
}

TEST(Run, ALostRobotThatSpeaksAgainIsToldItIsLostAndNothingIsDropped) {
  RunCore run = running(4);
  run.on_world(world(0, run), t0 + seconds(1));
  run.on_world(world(1, run, {4}), t0 + seconds(1));
  run.take_outbox();
  run.on_request(task_query(4, 0));  // its link back: the request it kept re-sending
  run.on_request(registration(4));   // and its question whether it is still in
  const auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 2u);
  for (const Reply& r : replies) {
    EXPECT_EQ(r.robot_id, 4);
    EXPECT_EQ(r.answer.status, ReplyStatus::Lost);
  }
  EXPECT_EQ(run.phase(), RunPhase::Running);
  EXPECT_TRUE(run.summary({})["dropped_samples"]["controller"].empty()) << run.summary({})["dropped_samples"].dump();
  run.on_request(registration(1));
  const auto member = sent<Reply>(run);
  ASSERT_EQ(member.size(), 1u);
  EXPECT_EQ(member[0].answer.status, ReplyStatus::Ok) << "a robot still in the run is answered as before";
}

TEST(Run, ASilentPhysicsServerFailsARunningRunOnly) {
  RunCore waiting(small_scenario(), RunParams{}, t0);
  waiting.on_plan(straight_plan());
  waiting.on_world(WorldView{}, t0);
  waiting.tick(t0 + seconds(30));
  EXPECT_EQ(waiting.phase(), RunPhase::WaitingRobots) << "the lockstep has not started: nothing to miss";

  RunCore run = running();
  run.on_world(world(0, run), t0 + seconds(1));
  run.tick(t0 + seconds(10));
  EXPECT_EQ(run.phase(), RunPhase::Running);
  run.tick(t0 + milliseconds(11001));
  EXPECT_EQ(run.failure(), "physics server silent for 10 s (no rp/world sample)");
}

TEST(Run, TheStepLimitEndsTheRunWithItsReason) {
  auto s = small_scenario();
  s.controller.max_steps = 3;
  RunCore run(s, RunParams{}, t0);
  run.on_plan(straight_plan());
  for (std::uint16_t id = 1; id <= 3; ++id) run.on_request(registration(id));
  run.tick(t0);
  for (std::uint32_t k = 0; k <= 3; ++k) run.on_world(world(k, run), t0);
  EXPECT_EQ(run.failure(), "step limit of 3 reached before the goal");
}

TEST(Run, StatusGoesOutOnPhaseChangesAndEveryStatusInterval) {
  RunCore run = running();
  int statuses = 0;
  for (std::uint32_t k = 0; k <= 120; ++k) {
    run.on_world(world(k, run), t0 + seconds(1));
    statuses += static_cast<int>(sent<StatusView>(run).size());
  }
  EXPECT_EQ(statuses, 3) << "steps 0, 60 and 120";
  run.interrupt();
  const auto last = sent<StatusView>(run);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].phase, RunPhase::Failed);
  EXPECT_EQ(last[0].reason, "interrupted (SIGINT/SIGTERM)");
}

TEST(Run, OnceOverEveryRequestIsToldTheRunIsOver) {
  RunCore run = running();
  run.on_world(world(0, run), t0 + seconds(1));
  run.interrupt();
  run.take_outbox();
  run.on_request(task_query(1, 0));
  const auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].answer.status, ReplyStatus::RunOver);
}

TEST(Run, ReportsAreExpectedFromThePlannerThePhysicsAndEveryRobot) {
  RunCore run = running();
  EXPECT_FALSE(run.all_reports_in());
  for (const char* node : {"planner", "physics"}) run.on_report(NodeTraffic{node, kNoRobot, {}, 0, {}});
  for (std::uint16_t id = 1; id <= 3; ++id) {
    EXPECT_FALSE(run.all_reports_in());
    run.on_report(NodeTraffic{"robot", id, {{"rp/gc_request", {10, 400}}}, 1, {5, 0, 0, 0, 0, 0, 7, 0}});
  }
  EXPECT_TRUE(run.all_reports_in());
  const auto s = run.summary({{"rp/robot_*/gc_reply", {10, 300}}});
  EXPECT_EQ(s["traffic"]["payload_bytes"]["robot_controller"], 1500);
  EXPECT_EQ(s["traffic"]["reports_received"], 5);
  EXPECT_EQ(s["dropped_samples"]["other_nodes"], 3);
  EXPECT_EQ(s["fleet"][0]["steps"], 12);
  EXPECT_EQ(s["fleet"][0]["behavior_steps"]["pushing"], 7);
}

TEST(Run, TheTraceHasOneRowPerAppliedStepAndRobotRowsOnlyWhenAsked) {
  RunCore run = running();
  run.record_robots(true);
  run.on_world(world(0, run), t0 + seconds(1));
  const auto rows = run.take_trace();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].task_type, TaskType::Reposition);
  EXPECT_EQ(run.take_robot_rows().size(), 3u);
  run.record_robots(false);
  run.on_world(world(1, run), t0 + seconds(1));
  EXPECT_TRUE(run.take_robot_rows().empty());
}

TEST(Run, APathAlreadyAtItsGoalCompletesOnceMRestsAndTimesAreRecorded) {
  RunCore run(small_scenario(), RunParams{}, t0);
  PlanResult here = straight_plan();
  here.poses = {{500, 300, 0}};
  run.on_plan(here);
  for (std::uint16_t id = 1; id <= 3; ++id) run.on_request(registration(id));
  run.tick(t0 + milliseconds(1500));
  WorldView w = world(0, run);
  w.object = {500, 300, 0};
  w.object_velocity = {1, 0};  // still moving: not at rest
  run.on_world(w, t0 + seconds(2));
  EXPECT_EQ(run.phase(), RunPhase::Running);
  w.step = 1;
  w.object_velocity = {0, 0};
  run.on_world(w, t0 + seconds(2));
  EXPECT_EQ(run.phase(), RunPhase::Completed);
  run.end(t0 + milliseconds(3500));
  const auto s = run.summary({});
  EXPECT_EQ(s["completed"], true);
  EXPECT_TRUE(s["failure"].is_null());
  EXPECT_DOUBLE_EQ(s["discovery_seconds"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(s["wall_seconds"].get<double>(), 2.0);
  EXPECT_EQ(s["time_steps"], 2);
  EXPECT_DOUBLE_EQ(s["final_error"]["position"].get<double>(), 0.0);
}

TEST(Run, TaxiStepsEndWithTheLastTaxiingRobotAndContactsAreCounted) {
  RunCore run = running();
  for (std::uint32_t k = 0; k < 5; ++k) {
    WorldView w = world(k, run);
    if (k <= 2) w.robots[1].behavior = Behavior::Taxiing;
    run.on_world(w, t0 + seconds(1));
  }
  run.on_contacts({{ContactKind::RobotRobot, Behavior::Repositioning, Behavior::Waiting},
                   {ContactKind::RobotObject, Behavior::Pushing, Behavior::Waiting}});
  const auto s = run.summary({});
  EXPECT_EQ(s["taxi_steps"], 3);
  EXPECT_EQ(s["collisions_reposition"]["robot_robot"], 1);
  EXPECT_EQ(s["collisions_reposition"]["robot_object"], 0);
}

TEST(Run, ATeamTooWeakForMsFloorFrictionEndsTheRunAtTheStart) {
  auto s = small_scenario();
  s.object.mass = 15.0;  // 0.3 * 15 kg * 9.81 = 44 N against three robots' 30 N
  RunCore run(s, RunParams{}, t0);
  run.on_plan(straight_plan());
  for (std::uint16_t id = 1; id <= 3; ++id) run.on_request(registration(id));
  run.tick(t0 + seconds(1));
  EXPECT_EQ(run.phase(), RunPhase::Failed);
  EXPECT_EQ(run.failure(),
            "M needs 44.1 N to slide (15 kg, floor friction 0.3): 5 pusher(s) of 10.0 N and an adjuster, 6 robots; "
            "the team has 3 (30.0 N at most)");
}

TEST(Run, ATeamSmallerThanARotationsCoupleEndsTheRunAtTheStart) {
  // Heavy enough that one robot's push still slides M with the others
  // adjusting, but turning it in place takes more than one robot a side:
  // three robots are refused before the first step, not after two stalls.
  auto s = small_scenario();
  s.object.mass = 6.5;  // 19.1 N: two pushers slide it
  PlanResult turn = straight_plan();
  turn.poses = {{300, 300, 0}, {300, 300, geom::kPi / 2}, {300, 500, geom::kPi / 2}};
  turn.rotations = 1;
  RunCore run(s, RunParams{}, t0);
  run.on_plan(turn);
  for (std::uint16_t id = 1; id <= 3; ++id) run.on_request(registration(id));
  run.tick(t0 + seconds(1));
  EXPECT_EQ(run.phase(), RunPhase::Failed);
  EXPECT_NE(run.failure().find("M's rotation needs"), std::string::npos) << run.failure();
  EXPECT_NE(run.failure().find("the team has 3"), std::string::npos) << run.failure();
  // The same team and M on a plan without a rotation runs.
  RunCore straight(s, RunParams{}, t0);
  straight.on_plan(straight_plan());
  for (std::uint16_t id = 1; id <= 3; ++id) straight.on_request(registration(id));
  straight.tick(t0 + seconds(1));
  EXPECT_EQ(straight.phase(), RunPhase::Running) << straight.failure();
}

TEST(Run, ARobotRegisteringAfterTheEndIsToldTheRunIsOver) {
  RunCore run = running();
  run.interrupt();
  run.take_outbox();
  run.on_request(registration(42));
  const auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].robot_id, 42);
  EXPECT_EQ(replies[0].answer.status, ReplyStatus::RunOver);
}

TEST(Run, ARobotBeyondTheMostARunTakesIsToldTheFleetIsFull) {
  // Three dealt at the start, then joiners up to kMaxRobots: every one is
  // registered; the next is refused, told why and counted, and the fleet
  // stays what the per-robot sequences on the wire hold.
  RunCore run = running();
  run.on_world(world(0, run), t0 + seconds(1));
  run.take_outbox();
  for (int id = 4; id <= scenario::kMaxRobots; ++id) run.on_request(registration(static_cast<std::uint16_t>(id)));
  ASSERT_EQ(run.fleet().size(), static_cast<std::size_t>(scenario::kMaxRobots));
  run.take_outbox();
  run.on_request(registration(scenario::kMaxRobots + 1));
  const auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].answer.status, ReplyStatus::FleetFull);
  EXPECT_EQ(run.fleet().size(), static_cast<std::size_t>(scenario::kMaxRobots));
  EXPECT_EQ(run.summary({})["dropped_samples"]["controller"]["registration beyond the most robots a run takes"], 1);
}

TEST(Run, TheDefaultStepLimitIsTwentyTimesThePlansLowerBound) {
  auto s = small_scenario();
  s.controller.max_steps = 0;
  RunCore run(s, RunParams{}, t0);
  run.on_plan(straight_plan());
  EXPECT_EQ(run.step_limit(), plan_step_limit(s, 200.0, 0.0));
  EXPECT_GT(run.step_limit(), 1000u);
}

TEST(Run, TheSummaryMeasuresTheRunAgainstThePhysicalBound) {
  auto s = small_scenario();
  s.controller.max_steps = 0;
  RunCore run(s, RunParams{}, t0);
  run.on_plan(straight_plan());
  const double bound = std::ceil(physical_bound_steps(s, 200.0, 0.0));
  const auto j = run.summary({});
  EXPECT_EQ(j["physical_bound_steps"].get<double>(), bound);
  EXPECT_EQ(j["steps_over_bound"].get<double>(), 0.0) << "no step run yet";
}

/// Re-plans take effect 20 steps after their request (stalls come every 50).
RunParams quick_replans() {
  RunParams p;
  p.replan_wait_steps = 20;
  return p;
}

TEST(Run, AStalledPushClimbsTheLadderAndFailsNamingTheStall) {
  RunCore run(stalling_scenario(), quick_replans(), t0);
  start(run);
  // M never moves: every push stalls.
  std::uint32_t k = 0;
  std::vector<PlanRequestOut> replans;
  for (; k < 2000 && !run.over(); ++k) {
    run.on_world(world(k, run), t0 + seconds(1));
    for (const auto& p : sent<PlanRequestOut>(run)) {
      replans.push_back(p);
      PlanResult again = straight_plan();
      again.request_id = p.request_id;
      again.poses = {p.start, {500, 300, 0}};
      run.on_plan(again);
    }
  }
  ASSERT_EQ(run.phase(), RunPhase::Failed);
  ASSERT_EQ(replans.size(), 1u);
  EXPECT_EQ(replans[0].request_id, 2u);
  EXPECT_EQ(replans[0].start.position(), Vec2(300, 300)) << "from M's pose";
  ASSERT_EQ(run.recoveries().size(), 3u);
  EXPECT_EQ(run.recoveries()[0].rung, Rung::kReissueTask);
  EXPECT_EQ(run.recoveries()[1].rung, Rung::kReplan);
  EXPECT_EQ(run.recoveries()[2].rung, Rung::kFail);
  EXPECT_EQ(run.failure().rfind("stalled: task ", 0), 0u) << run.failure();
  EXPECT_NE(run.failure().find("(push) made no progress for 50 steps with M at (300.0, 300.0, 0.0°)"),
            std::string::npos)
      << run.failure();
  EXPECT_NE(run.failure().find("recovery tried: re-issue the task at step"), std::string::npos) << run.failure();
  EXPECT_LT(k, 1000u) << "long before the step limit of " << run.step_limit();
  EXPECT_EQ(run.summary({})["recoveries"].size(), 3u);
}

TEST(Run, ARePlanCannotStretchTheRunPastTwiceTheFirstLimit) {
  RunCore run(stalling_scenario(), quick_replans(), t0);
  start(run);
  const std::uint32_t first = run.step_limit();
  bool replanned = false;
  for (std::uint32_t k = 0; k < 2000 && !run.over() && run.step_limit() == first; ++k) {
    run.on_world(world(k, run), t0 + seconds(1));
    for (const auto& p : sent<PlanRequestOut>(run)) {
      // A detour forty times as long: its own 20x bound would be huge.
      PlanResult again = straight_plan();
      again.request_id = p.request_id;
      again.length = 8000.0;
      again.poses = {p.start, {300, 700, 0}, {500, 700, 0}, {500, 300, 0}};
      run.on_plan(again);
      replanned = true;
    }
  }
  ASSERT_TRUE(replanned);
  EXPECT_GT(run.step_limit(), first);
  EXPECT_LE(run.step_limit(), 2 * first);
}

namespace {
struct Replayed {
  std::vector<TraceRow> trace;
  std::vector<std::uint32_t> answered;  ///< step of every reply, in order
  std::uint32_t replan_request_step = 0;
};

/// Steps a stalling run to its re-plan and beyond, the planner answering
/// `late_by` steps after the answer's due step (negative: before it). Each
/// step the robots ask; what the run answers and records is kept.
Replayed replay(int late_by) {
  RunParams params = quick_replans();
  RunCore run(stalling_scenario(), params, t0);
  start(run);
  Replayed out;
  std::optional<PlanRequestOut> asked;
  std::uint32_t due = 0;
  for (std::uint32_t k = 0; k < 400 && !run.over(); ++k) {
    run.on_world(world(k, run), t0 + seconds(1));
    for (std::uint16_t id = 1; id <= 3; ++id) run.on_request(task_query(id, k));
    if (asked && static_cast<int>(k) >= static_cast<int>(due) + late_by) {
      const PlanRequestOut q = *asked;
      PlanResult again = straight_plan();
      again.request_id = q.request_id;
      again.poses = {q.start, {300, 500, 0}, {500, 500, 0}};
      again.length = 400;
      again.segments = 2;
      run.on_plan(again);
      asked.reset();
    }
    for (auto& o : run.take_outbox()) {
      if (auto* p = std::get_if<PlanRequestOut>(&o)) {
        asked = *p;
        out.replan_request_step = k;
        due = k + params.replan_wait_steps;
      }
      if (auto* r = std::get_if<Reply>(&o)) out.answered.push_back(r->step);
    }
    auto rows = run.take_trace();
    out.trace.insert(out.trace.end(), rows.begin(), rows.end());
  }
  return out;
}

bool same(const std::vector<TraceRow>& a, const std::vector<TraceRow>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].step != b[i].step || a[i].task_index != b[i].task_index || a[i].task_type != b[i].task_type ||
        a[i].subtask != b[i].subtask || a[i].deviation != b[i].deviation) {
      return false;
    }
  }
  return true;
}
}  // namespace

TEST(Run, ARePlanTakesEffectAtItsDueStepHoweverLateThePlannerAnswers) {
  const Replayed early = replay(-15), on_time = replay(0);
  ASSERT_GT(early.replan_request_step, 0u);
  // The answer came 15 steps early, yet the path changed at the same step.
  EXPECT_TRUE(same(early.trace, on_time.trace));
  EXPECT_EQ(early.answered, on_time.answered);
  // Late: while the planner works past the due step, that step's requests
  // wait (the lockstep holds); once it answers, the same run goes on.
  RunCore run(stalling_scenario(), quick_replans(), t0);
  start(run);
  std::optional<PlanRequestOut> asked;
  std::uint32_t k = 0;
  for (; k < 400 && !asked; ++k) {
    run.on_world(world(k, run), t0 + seconds(1));
    for (const auto& p : sent<PlanRequestOut>(run)) asked = p;
  }
  ASSERT_TRUE(asked);
  const std::uint32_t due = k - 1 + quick_replans().replan_wait_steps;
  for (; k <= due; ++k) run.on_world(world(k, run), t0 + seconds(1));
  run.take_outbox();
  run.on_request(task_query(1, due));
  EXPECT_TRUE(sent<Reply>(run).empty()) << "answered while the re-plan is due";
  PlanResult again = straight_plan();
  again.request_id = asked->request_id;
  again.poses = {asked->start, {500, 300, 0}};
  run.on_plan(again);
  const auto replies = sent<Reply>(run);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].step, due);
}

TEST(Run, APlannerThatNeverAnswersARePlanFailsTheHeldRunWithinItsBound) {
  RunCore run(stalling_scenario(), quick_replans(), t0);
  start(run);
  std::uint32_t k = 0;
  bool asked = false;
  for (; k < 400 && !asked; ++k) {
    run.on_world(world(k, run), t0 + seconds(1));
    asked = !sent<PlanRequestOut>(run).empty();
  }
  ASSERT_TRUE(asked);
  for (std::uint32_t i = 0; i <= quick_replans().replan_wait_steps; ++i, ++k) {
    run.on_world(world(k, run), t0 + seconds(2));
  }
  run.tick(t0 + seconds(4));
  EXPECT_FALSE(run.over()) << "held 2 s: within the bound";
  run.tick(t0 + seconds(6));
  ASSERT_EQ(run.phase(), RunPhase::Failed);
  EXPECT_EQ(run.failure(), "planner did not answer re-plan request 2 within 20 steps and 3 s");
}

TEST(Run, ANoisyCameraSteersTheRunWhileTheResultsHoldTheTruth) {
  auto s = small_scenario();
  s.sensing.position_noise = 0.5;
  s.sensing.heading_noise = geom::deg_to_rad(0.25);
  RunCore run(s, RunParams{}, t0);
  run.begin(t0);
  start(run);
  run.record_robots(true);
  for (std::uint32_t k = 0; k < 50; ++k) {
    WorldView w = world(k, run);
    w.object = {300.0, 300.8, 0.0};  // 0.8 px off the push's line, at rest
    run.on_world(w, t0 + seconds(1));
  }
  const auto rows = run.take_trace();
  ASSERT_EQ(rows.size(), 50u);
  for (const TraceRow& r : rows) {
    EXPECT_EQ(r.x, 300.0);
    EXPECT_EQ(r.y, 300.8);
    EXPECT_EQ(r.theta, 0.0);
    EXPECT_NEAR(r.deviation, 0.8, 1e-9);  // C's true distance from the line
  }
  for (const RobotRow& r : run.take_robot_rows()) EXPECT_EQ(r.position.y(), 100.0);  // where it is, not was seen
  const auto j = run.summary({});
  EXPECT_NEAR(j["deviation"]["push"]["max"].get<double>(), 0.8, 1e-9);
  EXPECT_TRUE(j["sensing"]["filter"].get<bool>());
  const double gain = j["sensing"]["filter_gain"]["position"].get<double>();
  EXPECT_GT(gain, 0.0);
  EXPECT_LT(gain, 0.5);
  EXPECT_EQ(j["sensing"]["prediction_rms"]["position_px"].get<double>(), 0.0);  // at rest: predicted exactly
}

TEST(Run, ARunWithoutNoiseSaysSo) {
  RunCore run = running();
  run.on_world(world(0, run), t0 + seconds(1));
  const auto j = run.summary({})["sensing"];
  EXPECT_FALSE(j["filter"].get<bool>());
  EXPECT_TRUE(j["filter_gain"].is_null());
  EXPECT_EQ(j["position_noise"].get<double>(), 0.0);
  EXPECT_EQ(j["subtask_switches"].get<std::uint64_t>(), 0u);
}
