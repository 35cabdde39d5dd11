// Integration tests: the real executables, started by the real launch
// scripts as separate processes, each test on its own DDS domain.

#include "system_helpers.hpp"


TEST(System, CorridorWithThreeRobotsReachesTheGoal) {
  const RunResult r = run_experiment("corridor3", "--scenario scenarios/corridor.yaml --robots 3 --domain 71");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json& s = r.summary;
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["failure"].is_null());
  const double diameter = s["object_diameter"].get<double>();
  EXPECT_LT(s["final_error"]["position"].get<double>(), 0.02 * diameter);
  for (const char* key :
       {"scenario", "robots", "seed", "time_steps", "taxi_steps", "wall_seconds", "steps_per_second"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  for (const char* key : {"max", "mean", "std"}) EXPECT_TRUE(s["deviation"]["push"][key].is_number()) << key;
  for (const char* key : {"planner", "segments", "rotations", "length", "cost", "planning_ms"}) {
    EXPECT_FALSE(s["plan"][key].is_null()) << key;
  }
  EXPECT_GE(s["plan"]["segments"].get<int>(), 3);  // the corridor turns
  const json& bytes = s["traffic"]["payload_bytes"];
  EXPECT_GT(bytes["robot_controller"].get<double>(), 0);
  EXPECT_GT(bytes["robot_physics"].get<double>(), 0);
  EXPECT_GE(bytes["total"].get<double>(),
            bytes["robot_controller"].get<double>() + bytes["robot_physics"].get<double>());
  EXPECT_EQ(s["traffic"]["reports_received"], s["traffic"]["reports_expected"]);
  // One trace row per time-step, plus the header.
  const std::string trace = read_file(fs::path(kRuns) / "corridor3" / "trace.csv");
  EXPECT_EQ(count_lines(trace), s["time_steps"].get<std::size_t>() + 1);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_TRUE(fs::exists(fs::path(kRuns) / "corridor3" / "logs" / ("robot_" + std::to_string(i) + ".log")));
  }
}

// Issue 4's acceptance bounds, as a share of M's diameter: push deviation
// 2%, rotate 5%, final position 1%, final angle 1°.
void expect_rigorous(const json& s) {
  ASSERT_TRUE(s.is_object());
  EXPECT_TRUE(s["completed"].get<bool>()) << s["failure"];
  const double d = s["object_diameter"].get<double>();
  EXPECT_LE(s["deviation"]["push"]["max"].get<double>(), 0.02 * d);
  if (s["deviation"]["rotate"]["max"].is_number()) {
    EXPECT_LE(s["deviation"]["rotate"]["max"].get<double>(), 0.05 * d);
  }
  EXPECT_LE(s["final_error"]["position"].get<double>(), 0.01 * d);
  EXPECT_LE(s["final_error"]["angle_deg"].get<double>(), 1.0);
}

TEST(System, Exp1WithThreeRobotsIsPushedWithinTheBounds) {
  const RunResult r = run_experiment("exp1_3", "--scenario scenarios/exp1_rectangle.yaml --robots 3 --domain 88");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json& s = r.summary;
  expect_rigorous(s);
  EXPECT_NEAR(s["object_diameter"].get<double>(), 120.0, 0.5);
  EXPECT_GE(s["plan"]["rotations"].get<int>(), 1);
  EXPECT_TRUE(s["deviation"]["rotate"]["max"].is_number());  // the rotation was measured
  for (const char* k : {"pushing", "rotating", "realignment", "reorientation", "repositioning", "waiting"}) {
    EXPECT_TRUE(s["behavior_pct"][k].is_number()) << k;
  }
  EXPECT_GT(s["behavior_pct"]["pushing"].get<double>(), 0.0);
  EXPECT_GT(s["behavior_pct"]["rotating"].get<double>(), 0.0);
  EXPECT_TRUE(s["collisions_reposition"]["robot_robot"].is_number());
  EXPECT_TRUE(s["collisions_reposition"]["robot_object"].is_number());
  const json& tm = s["traffic"]["thesis_model"];
  EXPECT_GT(tm["bytes_per_step_per_robot"].get<double>(), 0.0);
  EXPECT_NEAR(tm["bytes_per_step_all"].get<double>(), 3.0 * tm["bytes_per_step_per_robot"].get<double>(), 1e-6);
  for (const char* k : {"pushing", "rotating", "behavior_arbitration"}) {
    EXPECT_GT(tm["per_behavior"][k]["send"].get<double>(), 0.0) << k;
    EXPECT_GT(tm["per_behavior"][k]["receive"].get<double>(), 0.0) << k;
  }
}

TEST(System, Exp4WithTwelveRobotsIsPushedWithinTheBounds) {
  const RunResult r = run_experiment("exp4_12", "--scenario scenarios/exp4_circle.yaml --robots 12 --domain 89");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_rigorous(r.summary);
  EXPECT_EQ(r.summary["plan"]["rotations"].get<int>(), 0);
  EXPECT_TRUE(r.summary["deviation"]["rotate"]["max"].is_null());
}

TEST(System, TwoIdenticalRunsGiveByteIdenticalTraces) {
  // A whole experiment 1 run (a rotation, four pushes, repositionings).
  const std::string exp1 = "--scenario scenarios/exp1_rectangle.yaml --robots 3 --seed 5 --domain 72";
  const RunResult a = run_experiment("determinism_a", exp1);
  const RunResult b = run_experiment("determinism_b", exp1);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string ta = read_file(fs::path(kRuns) / "determinism_a" / "trace.csv");
  const std::string tb = read_file(fs::path(kRuns) / "determinism_b" / "trace.csv");
  ASSERT_GT(ta.size(), 1000u);
  EXPECT_TRUE(ta == tb) << "traces of the same scenario, robot count and seed differ";
  EXPECT_EQ(a.summary["final_error"], b.summary["final_error"]);
  // A different seed jitters the spawn points: a different run.
  EXPECT_TRUE(a.summary["completed"].get<bool>());
  const RunResult c =
      run_experiment("determinism_c", "--scenario scenarios/exp1_rectangle.yaml --robots 3 --seed 6 --domain 72");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_FALSE(ta == read_file(fs::path(kRuns) / "determinism_c" / "trace.csv"));
}

TEST(System, LostLockstepSamplesAreRepairedWithoutChangingTheRun) {
  // Lockstep samples are best-effort; the protocol re-sends what is lost.
  // With 1% of every process's lockstep samples swallowed, the run must be
  // the same run, only slower.
  const RunResult clean = run_experiment("loss_clean", "--robots 3 --seed 5 --max-steps 600 --domain 81");
  const RunResult lossy =
      run_experiment("loss_lossy", "--robots 3 --seed 5 --max-steps 600 --domain 81 --inject-loss 0.01");
  ASSERT_TRUE(clean.summary.is_object()) << clean.output;
  ASSERT_TRUE(lossy.summary.is_object()) << lossy.output;
  EXPECT_EQ(lossy.summary["time_steps"].get<int>(), 601);
  EXPECT_TRUE(read_file(fs::path(kRuns) / "loss_clean" / "trace.csv") ==
              read_file(fs::path(kRuns) / "loss_lossy" / "trace.csv"));
  const std::string log = read_file(fs::path(kRuns) / "loss_lossy" / "logs" / "physics.log");
  const auto at = log.find(" stalled steps re-sent");
  ASSERT_NE(at, std::string::npos);
  const auto from = log.rfind(' ', at - 1) + 1;
  EXPECT_GT(std::stoi(log.substr(from, at - from)), 0) << "no sample was lost: the test tested nothing";
}

TEST(System, KilledRobotsDoNotHangTheRunWhichFailsWhenTooFewAreLeft) {
  // Two of three killed: one robot cannot both push and adjust (a team of
  // two could: it switches specialties), so the run fails with the reason.
  BackgroundRun run("killed_robot", "--scenario scenarios/exp6_maze.yaml --robots 3 --domain 73 --robot-timeout 2");
  ASSERT_TRUE(run.wait_for_start(60s));
  ASSERT_TRUE(kill_process("[r]p_robot --domain 73 .*--id 2$"));
  ASSERT_TRUE(kill_process("[r]p_robot --domain 73 .*--id 3$"));
  const auto r = run.wait(60s);
  ASSERT_TRUE(r.has_value()) << "the run hung after its robots were killed";
  EXPECT_NE(r->exit_code, 0);
  const json& s = r->summary;
  ASSERT_TRUE(s.is_object()) << r->output;
  EXPECT_FALSE(s["completed"].get<bool>());
  const std::string failure = s["failure"].is_string() ? s["failure"].get<std::string>() : "";
  EXPECT_NE(failure.find(" lost at step "), std::string::npos) << failure;
  EXPECT_NE(failure.find("the team has 1"), std::string::npos) << failure;
  std::vector<int> lost = s["lost_robots"].get<std::vector<int>>();
  std::sort(lost.begin(), lost.end());
  EXPECT_EQ(lost, (std::vector<int>{2, 3}));
  // Nothing of that run is left running.
  EXPECT_TRUE(shell("pgrep -f '[r]p_[a-z]* --domain 73 ' || true").empty());
}

TEST(System, KilledPhysicsServerEndsTheRunCleanly) {
  BackgroundRun run("killed_physics", "--scenario scenarios/exp6_maze.yaml --robots 3 --domain 87");
  ASSERT_TRUE(run.wait_for_start(60s));
  ASSERT_TRUE(kill_process("[r]p_physics --domain 87 "));
  const auto r = run.wait(60s);
  ASSERT_TRUE(r.has_value()) << "the run hung after the physics server was killed";
  EXPECT_NE(r->exit_code, 0);
  ASSERT_TRUE(r->summary.is_object()) << r->output;
  EXPECT_FALSE(r->summary["completed"].get<bool>());
  EXPECT_NE(r->summary["failure"].get<std::string>().find("physics server silent"), std::string::npos)
      << r->summary["failure"];
  // The results so far are on disk: the trace up to the physics server's last step.
  const std::string trace = read_file(fs::path(run.out()) / "trace.csv");
  EXPECT_GT(count_lines(trace), 10u);
  EXPECT_EQ(count_lines(trace), r->summary["time_steps"].get<std::size_t>() + 1) << "header + one row a step";
  EXPECT_TRUE(shell("pgrep -f '[r]p_[a-z]* --domain 87 ' || true").empty());
}

TEST(System, KilledControllerLeavesItsResultsSoFar) {
  // The controller SIGKILLed mid-run writes no summary: the launcher says
  // what happened, from the trace the controller kept on disk.
  BackgroundRun run("killed_controller", "--scenario scenarios/exp6_maze.yaml --robots 3 --domain 76");
  ASSERT_TRUE(run.wait_for_step(1000, 60s));
  ASSERT_TRUE(kill_process("[r]p_controller --domain 76 "));
  const auto r = run.wait(60s);
  ASSERT_TRUE(r.has_value()) << "the run hung after the controller was killed";
  EXPECT_NE(r->exit_code, 0);
  ASSERT_TRUE(r->summary.is_object()) << r->output;
  EXPECT_FALSE(r->summary["completed"].get<bool>());
  EXPECT_TRUE(r->summary.value("postmortem", false));
  const std::string failure = r->summary["failure"].get<std::string>();
  EXPECT_EQ(failure.rfind("the controller died (signal 9) at step ", 0), 0u) << failure;
  const std::string trace = read_file(fs::path(run.out()) / "trace.csv");
  // Flushed twice a second: at most half a second of steps is missing.
  EXPECT_GT(count_lines(trace), 500u);
  const std::size_t steps = r->summary["time_steps"].get<std::size_t>();
  EXPECT_NE(failure.find("holds steps 0 to " + std::to_string(steps - 1) + ")"), std::string::npos) << failure;
  EXPECT_NE(r->output.find("the controller died (signal 9)"), std::string::npos) << r->output;
  EXPECT_TRUE(shell("pgrep -f '[r]p_[a-z]* --domain 76 ' || true").empty());
}

TEST(System, KilledRobotOfALargerTeamLeavesAFinishingRun) {
  BackgroundRun run("killed_robot_6", "--scenario scenarios/exp6_maze.yaml --robots 6 --domain 82 --robot-timeout 2");
  ASSERT_TRUE(run.wait_for_start(60s));
  ASSERT_TRUE(kill_process("[r]p_robot --domain 82 .*--id 4$"));  // one of two pushers
  const auto r = run.wait(300s);
  ASSERT_TRUE(r.has_value()) << "the run hung after a robot was killed";
  ASSERT_EQ(r->exit_code, 0) << r->output;
  EXPECT_TRUE(r->summary["completed"].get<bool>());
  EXPECT_EQ(r->summary["lost_robots"], json::array({4}));
}

TEST(System, CtrlCStopsEveryProcessAndStillWritesTheSummary) {
  // A run long enough to be interrupted: exp1 at 3 robots now ends in
  // about 2 s (3245 steps), and once it finished before the interrupt came.
  BackgroundRun run("interrupted", "--scenario scenarios/exp6_maze.yaml --robots 3 --domain 83");
  ASSERT_TRUE(run.wait_for_start(60s));
  run.interrupt();
  const auto r = run.wait(60s);
  ASSERT_TRUE(r.has_value()) << "Ctrl-C did not stop the run";
  EXPECT_EQ(r->exit_code, 130);
  ASSERT_TRUE(r->summary.is_object()) << r->output;
  EXPECT_NE(r->summary["failure"].get<std::string>().find("interrupted"), std::string::npos);
  EXPECT_TRUE(shell("pgrep -f '[r]p_[a-z]* --domain 83 ' || true").empty());
}

// The launcher refuses `file` with exit 2 and the one line `said`, before
// it starts any process.
static void expect_refused(const std::string& name, const std::string& file, int domain, const std::string& said) {
  const std::string out = out_dir(name);
  const RunResult r = run_experiment(name, "--scenario " + file + " --domain " + std::to_string(domain));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(said), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fs::path(out) / "logs"));  // no process was started
}

TEST(System, BadScenarioIsRefusedBeforeAnythingStarts) {
  expect_refused("bad_scenario", "tests/integration/scenarios/bad_nonconvex.yaml", 74,
                 "bad_nonconvex.yaml: obstacles[0]: polygon is not convex");
}

// The run starts but fails before any time-step, its failure saying `reason`.
static void expect_fails_at_once(const std::string& name, const std::string& args, const std::string& reason) {
  const RunResult r = run_experiment(name, args);
  EXPECT_NE(r.exit_code, 0);
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_FALSE(r.summary["completed"].get<bool>());
  EXPECT_NE(r.summary["failure"].get<std::string>().find(reason), std::string::npos) << r.summary["failure"];
  EXPECT_EQ(r.summary["time_steps"].get<int>(), 0);
}

TEST(System, UnreachableGoalEndsTheRunBeforeAnyRobotMoves) {
  expect_fails_at_once("unreachable", "--scenario tests/integration/scenarios/unreachable.yaml --domain 75",
                       "unreachable");
}

TEST(System, WalledInEntranceIsRefusedBeforeAnythingStarts) {
  expect_refused("walled_in", "tests/integration/scenarios/walled_in.yaml", 77,
                 "walled_in.yaml: robots.entrance: no way for a 10-px robot from the entrance to M");
}

TEST(System, AHeavyMIsRefusedByThreeRobotsAndPushedByTwelve) {
  expect_fails_at_once("heavy3", "--scenario scenarios/exp7_heavy.yaml --robots 3 --domain 85",
                       "M needs 53.0 N to slide (18 kg, floor friction 0.3): 6 pusher(s) of 10.0 N and an adjuster, "
                       "7 robots; the team has 3 (30.0 N at most)");
  const RunResult r = run_experiment("heavy12", "--scenario scenarios/exp7_heavy.yaml --robots 12 --domain 85");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.summary["completed"].get<bool>()) << r.summary.dump(2);
  int pushers = 0;
  for (const json& m : r.summary["fleet"]) pushers += m["dealt"] == "pusher" ? 1 : 0;
  EXPECT_EQ(pushers, 8) << "sized for 53 N of friction and the acceleration to the top cruise";
}

TEST(System, FortyEightRobotsPushASixtyKgMAndTwentyFourAreRefused) {
  // 176.6 N of floor friction, 18 robots' MAX_FORCE: pushers stack in
  // columns behind a 72-px edge, robots pushing robots, and the rotation
  // takes a couple of 13 a side, more than 24 robots have.
  expect_fails_at_once("sixty24", "--scenario scenarios/exp7_sixty.yaml --robots 24 --domain 84",
                       "a couple of 13 robot(s) a side of 10.0 N, 26 robots; the team has 24");
  const RunResult r = run_experiment("sixty48", "--scenario scenarios/exp7_sixty.yaml --robots 48 --domain 84");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json& s = r.summary;
  EXPECT_TRUE(s["completed"].get<bool>()) << s.dump(2);
  const double diameter = s["object_diameter"].get<double>();
  EXPECT_LE(s["deviation"]["push"]["max"].get<double>(), 0.02 * diameter);
  EXPECT_LE(s["deviation"]["rotate"]["max"].get<double>(), 0.05 * diameter);
  EXPECT_LE(s["final_error"]["position"].get<double>(), 0.01 * diameter);
  EXPECT_LE(s["final_error"]["angle_deg"].get<double>(), 1.0);
}

TEST(System, ATeamOfTwoCompletesExperimentOne) {
  const RunResult r = run_experiment("two", "--scenario scenarios/exp1_rectangle.yaml --robots 2 --domain 86");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.summary["completed"].get<bool>()) << r.summary.dump(2);
  EXPECT_LE(r.summary["deviation"]["push"]["max"].get<double>(), 0.02 * r.summary["object_diameter"].get<double>());
}

TEST(System, StalledPushIsNoticedAndEndsOrRecoversLongBeforeTheStepLimit) {
  const RunResult r =
      run_experiment("stall", "--scenario tests/integration/scenarios/oblique_bar.yaml --robots 3 --domain 79");
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  const json& s = r.summary;
  ASSERT_FALSE(s["recoveries"].empty()) << s.dump(2);
  const json& first = s["recoveries"][0];
  EXPECT_EQ(first["rung"], "re-issue the task");
  EXPECT_NE(first["stall"].get<std::string>().find("(push"), std::string::npos) << first;
  EXPECT_NE(first["stall"].get<std::string>().find("made no progress for"), std::string::npos) << first;
  // Recovered, or failed naming the stall; either way far from the limit.
  if (!s["completed"].get<bool>()) {
    EXPECT_EQ(s["failure"].get<std::string>().rfind("stalled: task ", 0), 0u) << s["failure"];
  }
  EXPECT_LT(s["time_steps"].get<int>(), s["step_limit"].get<int>() / 2) << s.dump(2);
}

TEST(System, ARunThatRePlansGivesTheSameTraceEveryTime) {
  // The planner's answer takes wall time; where the new path starts must
  // not. Two runs that stall, re-issue and re-plan are the same run.
  const std::string args = "--scenario tests/integration/scenarios/oblique_bar.yaml --robots 3 --domain 74";
  const RunResult a = run_experiment("replan_a", args);
  const RunResult b = run_experiment("replan_b", args);
  ASSERT_TRUE(a.summary.is_object()) << a.output;
  ASSERT_TRUE(b.summary.is_object()) << b.output;
  bool replanned = false;
  for (const json& r : a.summary["recoveries"]) replanned |= r["rung"] == "re-plan from M's pose";
  ASSERT_TRUE(replanned) << a.summary["recoveries"].dump(2) << ": no re-plan, the test tests nothing";
  const std::string ta = read_file(fs::path(kRuns) / "replan_a" / "trace.csv");
  EXPECT_TRUE(ta == read_file(fs::path(kRuns) / "replan_b" / "trace.csv")) << "the re-planned runs differ";
  EXPECT_EQ(a.summary["recoveries"], b.summary["recoveries"]);
}

TEST(System, NodeWithNoRunToJoinLeavesWithAReason) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string said = shell("'" + std::string(RP_BIN_DIR) + "/rp_robot' --id 9 --scenario '" + kSource +
                                 "/scenarios/exp1_rectangle.yaml' --domain 80 --peer-timeout 2 2>&1; echo exit $?");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 10.0);
  EXPECT_NE(said.find("robot 9 leaves: no controller on domain 80 within 2 s: no run to join"), std::string::npos)
      << said;
  EXPECT_NE(said.find("exit 3"), std::string::npos) << said;
  const std::string physics = shell("'" + std::string(RP_BIN_DIR) + "/rp_physics' --scenario '" + kSource +
                                    "/scenarios/exp1_rectangle.yaml' --domain 80 --peer-timeout 2 2>&1; echo exit $?");
  EXPECT_NE(physics.find("physics leaves: no controller on domain 80"), std::string::npos) << physics;
  EXPECT_NE(physics.find("exit 3"), std::string::npos) << physics;
  // A planner restarted after its run ended (chaos: one left behind in CI).
  const std::string planner = shell("'" + std::string(RP_BIN_DIR) + "/rp_planner' --scenario '" + kSource +
                                    "/scenarios/exp1_rectangle.yaml' --domain 80 --peer-timeout 2 2>&1; echo exit $?");
  EXPECT_NE(planner.find("planner leaves: no controller on domain 80 within 2 s"), std::string::npos) << planner;
  EXPECT_NE(planner.find("exit 3"), std::string::npos) << planner;
}

TEST(System, RobotSpawnedAfterTheRunEndedLeavesWithinTheBound) {
  // The run ends; its controller is gone; a robot started against the
  // domain then has no run and must not wait for ever.
  const RunResult r = run_experiment("spawn_late", "--scenario scenarios/corridor.yaml --robots 3 --domain 81");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string said = shell("'" + std::string(RP_BIN_DIR) + "/rp_robot' --id 4 --scenario '" + kSource +
                                 "/scenarios/corridor.yaml' --domain 81 --peer-timeout 3 2>&1; echo exit $?");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 15.0);
  EXPECT_NE(said.find("robot 4 leaves:"), std::string::npos) << said;
}

namespace {
// The maze at 12 robots on `domain` (with `extra` launcher flags), and one
// robot spawned into it with spawn_robot.sh. Spawned as the run starts, a
// robot discovered before the first step is applied joins at step 0 (a
// fresh-clone CI run saw it): it is spawned once the run is under way, at
// the first reposition's new deal. The launcher's result, or none if the
// run did not start or end in time.
std::optional<RunResult> maze_with_a_spawned_robot(const std::string& name, int domain, const std::string& extra) {
  const std::string d = std::to_string(domain);
  BackgroundRun run(name, "--scenario scenarios/exp6_maze.yaml --robots 12 --domain " + d + extra);
  if (!run.wait_for_log("new deal for the reposition", 120s)) return std::nullopt;
  const std::string said = shell("cd '" + kSource + "' && launch_scripts/spawn_robot.sh --domain " + d + " 2>&1");
  EXPECT_NE(said.find("robot 13 started"), std::string::npos) << said;
  return run.wait(300s);
}
}  // namespace

TEST(System, SpawnedRobotJoinsARunningExperiment) {
  // The maze at 12 robots, about 10 s: a late joiner's discovery takes
  // seconds, not steps. At 6 robots exp1 ran on for 4560 steps while the
  // spawned robot was discovered and it only taxied before the end, and
  // the maze at 6 robots (7923 steps, 3 s on a fresh-clone CI machine)
  // ended before the robot spawned at its first new deal had registered.
  const std::optional<RunResult> r = maze_with_a_spawned_robot("spawned", 76, "");
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->exit_code, 0) << r->output;
  const json& s = r->summary;
  EXPECT_EQ(s["robots_joined"].get<int>(), 1);
  bool found = false;
  for (const json& m : s["fleet"]) {
    if (m["id"] != 13) continue;
    found = true;
    EXPECT_TRUE(m["specialty"].is_string());
    EXPECT_GT(m["joined_step"].get<int>(), 0);
    ASSERT_TRUE(m["steps"].is_number()) << "robot 13 sent no report";
    EXPECT_GT(m["steps"].get<int>(), 0);
    // It took part: it worked at M, not only taxied and waited.
    std::int64_t working = 0;
    for (const char* k : {"pushing", "rotating", "realignment", "reorientation", "repositioning"}) {
      working += m["behavior_steps"].value(k, 0);
    }
    EXPECT_GT(working, 0) << m.dump();
  }
  EXPECT_TRUE(found) << s["fleet"].dump();
}

TEST(System, ServerAndCoreDiscoveryRunsGiveTheSameTraceAndStopTheirServer) {
  // Discovery decides who meets whom, never what a step computes: the same
  // run through a Discovery Server and by simple discovery is the same.
  const std::string exp1 = "--scenario scenarios/exp1_rectangle.yaml --robots 3 --seed 5 --domain 70";
  const RunResult simple = run_experiment("discovery_simple", exp1);
  const RunResult server = run_experiment("discovery_server", exp1 + " --discovery server");
  const RunResult core = run_experiment("discovery_core", exp1 + " --discovery core");
  ASSERT_EQ(simple.exit_code, 0) << simple.output;
  ASSERT_EQ(server.exit_code, 0) << server.output;
  ASSERT_EQ(core.exit_code, 0) << core.output;
  EXPECT_NE(server.output.find("server discovery"), std::string::npos) << server.output;
  EXPECT_NE(core.output.find("core discovery"), std::string::npos) << core.output;
  const std::string ta = read_file(fs::path(kRuns) / "discovery_simple" / "trace.csv");
  ASSERT_GT(ta.size(), 1000u);
  EXPECT_TRUE(ta == read_file(fs::path(kRuns) / "discovery_server" / "trace.csv"));
  EXPECT_TRUE(ta == read_file(fs::path(kRuns) / "discovery_core" / "trace.csv"));
  EXPECT_TRUE(fs::exists(fs::path(kRuns) / "discovery_server" / "logs" / "discovery.log"));
  EXPECT_EQ(shell("pgrep -f 'fast-discovery-serve[r] -i 0 -l 127.0.0.1 -p 7070'"), "") << "the server outlived its run";
}

TEST(System, SpawnedRobotJoinsThroughTheDiscoveryServer) {
  // The maze at 12 robots, as SpawnedRobotJoinsARunningExperiment, with
  // every process a client of the run's Discovery Server: spawn_robot.sh
  // learns the server from the run and the robot joins through it (a
  // robot of simple discovery announces itself by multicast, which no
  // client listens to, and would never be registered).
  const std::optional<RunResult> r = maze_with_a_spawned_robot("spawned_server", 69, " --discovery server");
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->exit_code, 0) << r->output;
  EXPECT_EQ(r->summary["robots_joined"].get<int>(), 1) << r->summary["fleet"].dump();
}

TEST(System, BadSamplesAreDroppedCountedAndTheRunGoesOn) {
  // A run long enough for the injector, a late joiner, to match it: the
  // maze at 12 robots, about 10 s (exp1 at 12 robots lasts 3.4 s).
  BackgroundRun run("bad_samples", "--scenario scenarios/exp6_maze.yaml --robots 12 --domain 77");
  ASSERT_TRUE(run.wait_for_start(60s));
  const std::string said = shell(std::string(RP_INJECT) + " --domain 77 2>&1");
  EXPECT_NE(said.find("6 bad samples written"), std::string::npos) << said;
  const auto r = run.wait(300s);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->exit_code, 0) << r->output;
  const json& d = r->summary["dropped_samples"];
  EXPECT_GE(d["controller"].value("gc_request from an unregistered robot", 0), 1) << d.dump();
  EXPECT_GE(d["controller"].value("malformed gc_request", 0), 1) << d.dump();
  // physics: unknown id, past step, future step, another robot's writer
  EXPECT_GE(d["other_nodes"].get<int>(), 4) << d.dump();
  const std::string physics_log = read_file(fs::path(run.out()) / "logs" / "physics.log");
  EXPECT_NE(physics_log.find("dropped sample: unknown robot id"), std::string::npos);
  EXPECT_NE(physics_log.find("dropped sample: command for a past step"), std::string::npos);
  EXPECT_NE(physics_log.find("dropped sample: command for a future step"), std::string::npos);
  EXPECT_NE(physics_log.find("dropped sample: command from another robot's writer"), std::string::npos);
}

TEST(System, UdpTransportRunCompletes) {
  const RunResult r = run_experiment("udp", "--robots 3 --domain 78 --transport udp");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.summary["completed"].get<bool>());
}

namespace {
bool can_capture() { return getuid() == 0 && !shell("command -v tshark").empty(); }
}  // namespace

TEST(System, UdpTransportPutsEveryUserTopicOnTheWire) {
  if (!can_capture()) GTEST_SKIP() << "needs root and tshark";
  const RunResult r = run_experiment("udp_capture", "--robots 3 --domain 79 --transport udp --max-steps 200 --capture");
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  const json& wire = r.summary["traffic"]["rtps_bytes"];
  ASSERT_TRUE(wire.is_object()) << r.output;
  for (const char* topic :
       {"rp/world", "rp/robot_*/state", "rp/robot_command", "rp/gc_request", "rp/robot_*/gc_reply"}) {
    ASSERT_TRUE(wire["per_topic"].contains(topic)) << topic << " never reached the wire";
    EXPECT_GE(wire["per_topic"][topic]["frames"].get<int>(), 200) << topic;
  }
  EXPECT_GT(wire["robot_controller"].get<double>(),
            r.summary["traffic"]["payload_bytes"]["robot_controller"].get<double>());
}

TEST(System, ShmTransportKeepsUserDataOffTheWire) {
  if (!can_capture()) GTEST_SKIP() << "needs root and tshark";
  const std::string out = out_dir("shm_capture");
  fs::create_directories(out);
  const std::string pcap = out + ".pcapng";
  fs::remove(pcap);
  fs::remove(out + ".tshark.log");
  // Domain 80's ports: 7400 + 250 * 80 onwards.
  const std::string cap =
      "tshark -i lo -f 'udp portrange 27400-27649' -w '" + pcap + "' >'" + out + ".tshark.log' 2>&1 &";
  std::system(cap.c_str());
  for (int i = 0; i < 50 && read_file(out + ".tshark.log").find("Capturing on") == std::string::npos; ++i) {
    std::this_thread::sleep_for(100ms);
  }
  const RunResult r = run_experiment("shm_capture", "--robots 3 --domain 80 --transport shm --max-steps 200");
  std::this_thread::sleep_for(500ms);
  std::system(("pkill -INT -f '[t]shark -i lo -f udp portrange 27400-27649'; sleep 1"));
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  const std::string data = shell("tshark -r '" + pcap +
                                 "' -Y 'rtps.sm.id == 0x15 && !(rtps.sm.wrEntityId.entityKind & 0xc0)' -T fields "
                                 "-E occurrence=f -e rtps.param.topicName 2>/dev/null");
  const std::string all = shell("tshark -r '" + pcap + "' -Y rtps -T fields -e frame.number 2>/dev/null");
  EXPECT_GT(count_lines(all), 10u) << "the capture saw no discovery either: it did not work";
  EXPECT_EQ(data.find("rp/world"), std::string::npos) << "user data went over UDP with --transport shm";
  EXPECT_EQ(data.find("rp/robot_command"), std::string::npos);
}

TEST(System, TrafficToolShowsTheRunsTopics) {
  // The maze at 12 robots, about 10 s: the tool, a late joiner, matched
  // the world and state writers only 2 s in, and exp1 at 12 robots (3.4 s
  // on a fresh-clone CI machine) was nearly over by then.
  BackgroundRun run("traffic_tool", "--scenario scenarios/exp6_maze.yaml --robots 12 --domain 84");
  ASSERT_TRUE(run.wait_for_start(60s));
  const std::string out = shell(std::string(RP_BIN_DIR) + "/rp_traffic --domain 84 --seconds 4 2>&1");
  for (const char* topic :
       {"rp/world", "rp/robot_*/state", "rp/robot_command", "rp/gc_request", "rp/robot_*/gc_reply"}) {
    EXPECT_NE(out.find(topic), std::string::npos) << topic << "\n" << out;
  }
  EXPECT_NE(out.find("totals since start"), std::string::npos) << out;
  EXPECT_TRUE(run.wait(300s).has_value());
}

// A real rp_planner process on a private domain, asked over DDS by the
// real request tool, the way the controller asks.
class PlannerService {
 public:
  PlannerService(const std::string& scenario, int domain) : domain_(domain) {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string exe = std::string(RP_BIN_DIR) + "/rp_planner";
      const std::string file = kSource + "/" + scenario;
      const std::string dom = std::to_string(domain);
      execl(exe.c_str(), exe.c_str(), "--domain", dom.c_str(), "--scenario", file.c_str(), "--ompl-budget-ms", "120000",
            static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~PlannerService() {
    if (pid_ > 0) stop();
  }
  std::string ask(const std::string& scenario, const std::string& args) const {
    static int id = 100;
    return shell(std::string(RP_BIN_DIR) + "/rp_plan_request --domain " + std::to_string(domain_) + " --scenario '" +
                 kSource + "/" + scenario + "' --timeout-ms 120000 --request-id " + std::to_string(++id) + " " + args +
                 " 2>&1");
  }
  int stop() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  int domain_;
  pid_t pid_ = -1;
};

TEST(System, PlannerServiceAnswersEveryPlannerByName) {
  PlannerService service("scenarios/corridor.yaml", 85);
  for (const char* name : {"dijkstra", "astar", "ompl:rrtconnect", "ompl:rrtstar", "ompl:prmstar"}) {
    // An iteration cap, not the clock, ends RRT* and PRM*.
    const std::string cap = std::string(name).rfind("ompl:", 0) == 0 ? "--max-iterations 1500 " : "";
    const std::string out = service.ask("scenarios/corridor.yaml", cap + "--planner " + name);
    EXPECT_EQ(out.rfind(std::string("ok planner=") + name + " ", 0), 0u) << out;
  }
  // Bad requests get a structured error reply, and the service carries on.
  std::string out = service.ask("scenarios/corridor.yaml", "--planner nope");
  EXPECT_NE(out.find("error code=2 "), std::string::npos) << out;
  EXPECT_NE(out.find("unknown planner 'nope'"), std::string::npos) << out;
  out = service.ask("scenarios/corridor.yaml", "--start 330 300 0");
  EXPECT_NE(out.find("error code=4 "), std::string::npos) << out;
  out = service.ask("tests/integration/scenarios/unreachable.yaml", "");
  EXPECT_NE(out.find("error code=3 "), std::string::npos) << out;  // it serves another scenario
  out = service.ask("scenarios/corridor.yaml", "--planner astar --start 330 600 0");
  EXPECT_EQ(out.rfind("ok planner=astar ", 0), 0u) << out;
  EXPECT_EQ(service.stop(), 0);

  PlannerService walled("tests/integration/scenarios/unreachable.yaml", 86);
  out = walled.ask("tests/integration/scenarios/unreachable.yaml", "--planner astar");
  EXPECT_NE(out.find("error code=6 "), std::string::npos) << out;
  EXPECT_NE(out.find("unreachable"), std::string::npos) << out;
}

TEST(System, PlanCliPrintsThePlanAndWritesJsonAndSvg) {
  const std::string dir = out_dir("rp_plan");
  fs::create_directories(dir);
  const std::string bin = std::string(RP_BIN_DIR) + "/rp_plan";
  const std::string out = shell(bin + " --scenario '" + kSource + "/planner/bench/bench_1000x800.yaml' --json '" + dir +
                                "/plan.json' --svg '" + dir + "/plan.svg'; echo exit=$?");
  EXPECT_NE(out.find("rotate    at"), std::string::npos) << out;
  EXPECT_NE(out.find("translate"), std::string::npos) << out;
  EXPECT_NE(out.find("exit=0"), std::string::npos) << out;
  const json plan = json::parse(read_file(fs::path(dir) / "plan.json"));
  EXPECT_TRUE(plan["ok"].get<bool>());
  EXPECT_GE(plan["rotations"].get<int>(), 1);
  EXPECT_EQ(plan["poses"].size(), plan["moves"].size() + 1);
  EXPECT_NE(read_file(fs::path(dir) / "plan.svg").find("<polygon"), std::string::npos);
  // Bad input: one line on stderr naming what is wrong, and a non-zero exit.
  std::string bad = shell(bin + " --scenario /nonexistent.yaml 2>&1; echo exit=$?");
  EXPECT_NE(bad.find("/nonexistent.yaml"), std::string::npos) << bad;
  EXPECT_NE(bad.find("exit=2"), std::string::npos) << bad;
  EXPECT_EQ(count_lines(bad), 2u) << bad;
  bad = shell(bin + " --scenario '" + kSource + "/scenarios/corridor.yaml' --planner nope 2>&1; echo exit=$?");
  EXPECT_NE(bad.find("--planner: unknown planner 'nope'"), std::string::npos) << bad;
  EXPECT_NE(bad.find("exit=2"), std::string::npos) << bad;
  bad = shell(bin + " --scenario '" + kSource + "/tests/integration/scenarios/unreachable.yaml' 2>&1; echo exit=$?");
  EXPECT_NE(bad.find("goal unreachable"), std::string::npos) << bad;
  EXPECT_NE(bad.find("exit=1"), std::string::npos) << bad;
  EXPECT_EQ(count_lines(bad), 2u) << bad;
}

TEST(System, EveryExecutableHasHelp) {
  for (const char* exe : {"rp_planner", "rp_physics", "rp_controller", "rp_robot", "rp_scenario_check", "rp_traffic",
                          "rp_plan", "rp_plan_request", "rp_plan_bench", "rp_record", "rp_replay", "rp_view",
                          "rp_mcap_info"}) {
    const std::string out = shell(std::string(RP_BIN_DIR) + "/" + exe + " --help 2>&1");
    EXPECT_NE(out.find("--"), std::string::npos) << exe;
  }
  EXPECT_NE(shell("'" + kSource + "/launch_scripts/run_experiment.sh' --help").find("--scenario"), std::string::npos);
  EXPECT_NE(shell("'" + kSource + "/launch_scripts/spawn_robot.sh' --help").find("--domain"), std::string::npos);
}

namespace {
// Emulated hosts need network namespaces, which need root (CI runs as root).
bool can_make_hosts() { return getuid() == 0 && !shell("command -v ip").empty(); }

std::string namespaces_of(int domain) {
  return shell("ip netns list | awk '{print $1}' | grep -E '^rp" + std::to_string(domain) + "h[0-9]+$'");
}

// exp1 at 6 robots, about 3200 steps: a single-host reference and, on
// `domain`, the same run spread over 3 robot hosts.
const std::string kSixOnExp1 = "--scenario scenarios/exp1_rectangle.yaml --robots 6 --seed 3";

std::string partition(int domain, int host, const std::string& how) {
  return shell("cd '" + kSource + "' && launch_scripts/partition_host.sh --domain " + std::to_string(domain) +
               " --host " + std::to_string(host) + " " + how + " 2>&1");
}

// The physics server's count of steps it re-sent for silent robots.
int resent_steps(const std::string& out) {
  const std::string log = read_file(fs::path(out) / "logs" / "physics.log");
  const auto at = log.find(" stalled steps re-sent");
  if (at == std::string::npos) return -1;
  const auto from = log.rfind(' ', at - 1);
  return std::stoi(log.substr(from + 1, at - from - 1));
}
}  // namespace

TEST(System, ARunAcrossThreeHostsGivesTheSingleHostTrace) {
  if (!can_make_hosts()) GTEST_SKIP() << "needs root and iproute2 for network namespaces";
  const RunResult one = run_experiment("hosts_reference", kSixOnExp1 + " --domain 60");
  const RunResult three = run_experiment("hosts_three", kSixOnExp1 + " --domain 60 --hosts 3");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(three.exit_code, 0) << three.output;
  EXPECT_NE(three.output.find("core host 10.201.60.1 and 3 robot hosts"), std::string::npos) << three.output;
  const std::string trace = read_file(fs::path(kRuns) / "hosts_reference" / "trace.csv");
  ASSERT_GT(trace.size(), 1000u);
  EXPECT_TRUE(trace == read_file(fs::path(kRuns) / "hosts_three" / "trace.csv"));
  EXPECT_EQ(namespaces_of(60), "") << "the run left its namespaces behind";
  const RunResult core = run_experiment("hosts_three_core", kSixOnExp1 + " --domain 60 --hosts 3 --discovery core");
  ASSERT_EQ(core.exit_code, 0) << core.output;
  EXPECT_TRUE(trace == read_file(fs::path(kRuns) / "hosts_three_core" / "trace.csv"));
  EXPECT_EQ(shell("pgrep -f '[r]p_robot --domain 60 '"), "") << "a robot outlived its run";
}

TEST(System, AHostCutOffShorterThanTheLostRobotTimeoutChangesNothing) {
  if (!can_make_hosts()) GTEST_SKIP() << "needs root and iproute2 for network namespaces";
  const RunResult one = run_experiment("partition_short_reference", kSixOnExp1 + " --domain 61");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  BackgroundRun run("partition_short", kSixOnExp1 + " --domain 61 --hosts 3 --robot-timeout 5");
  ASSERT_TRUE(run.wait_for_start(60s));
  const std::string said = partition(61, 2, "--seconds 1.5");
  EXPECT_NE(said.find("link up"), std::string::npos) << said;
  const std::optional<RunResult> r = run.wait(120s);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->exit_code, 0) << r->output;
  EXPECT_GT(resent_steps(run.out()), 0) << "the cut did not stall the run: it fell outside it";
  EXPECT_TRUE(r->summary["lost_robots"].empty()) << r->summary["lost_robots"].dump();
  EXPECT_TRUE(read_file(fs::path(kRuns) / "partition_short_reference" / "trace.csv") ==
              read_file(fs::path(run.out()) / "trace.csv"));
  EXPECT_EQ(namespaces_of(61), "");
}

TEST(System, AHostCutOffLongerThanTheLostRobotTimeoutLosesItsRobotsAndTheRunGoesOn) {
  if (!can_make_hosts()) GTEST_SKIP() << "needs root and iproute2 for network namespaces";
  // Down for more than two timeouts: the host's robots that had answered
  // the step when the link went are lost one step after the others. The
  // maze at 12 robots (about 8000 steps, 13 s) runs on long after the link
  // is back, so the lost robots hear that they are lost (exp1 at 6 robots
  // once ended while the link was still down).
  BackgroundRun run("partition_long",
                    "--scenario scenarios/exp6_maze.yaml --robots 12 --domain 62 --hosts 3 --robot-timeout 2");
  // Once it steps: a cut during step 0's wait for the robots' first
  // commands only delays the start (seen once: no robot lost).
  ASSERT_TRUE(run.wait_for_step(100, 60s));
  const std::string said = partition(62, 2, "--seconds 5");
  EXPECT_NE(said.find("link up"), std::string::npos) << said;
  const std::optional<RunResult> r = run.wait(180s);
  ASSERT_TRUE(r.has_value());
  const json& s = r->summary;
  ASSERT_TRUE(s.is_object()) << r->output;
  // Robots 5 to 8 live on host 2 (blocks of consecutive ids): two left
  // adjusters, a right adjuster and a pusher, so every team keeps members
  // and the run goes on without them.
  std::vector<int> lost = s["lost_robots"].get<std::vector<int>>();
  std::sort(lost.begin(), lost.end());
  EXPECT_EQ(lost, (std::vector<int>{5, 6, 7, 8})) << s["lost_robots"].dump();
  EXPECT_EQ(r->exit_code, 0) << r->output;
  EXPECT_TRUE(s["completed"].get<bool>()) << s["failure"];
  for (int id = 5; id <= 8; ++id) {
    const std::string log = read_file(fs::path(run.out()) / "logs" / ("robot_" + std::to_string(id) + ".log"));
    EXPECT_NE(log.find("lost (no command from it within the physics server's lost-robot timeout)"),
              std::string::npos)
        << "robot " << id << " did not leave with the reason: " << log;
  }
  EXPECT_EQ(namespaces_of(62), "");
  EXPECT_EQ(shell("pgrep -f '[r]p_robot --domain 62 '"), "") << "a robot outlived its run";
}

TEST(System, CtrlCOnAMultiHostRunRemovesEveryNamespace) {
  if (!can_make_hosts()) GTEST_SKIP() << "needs root and iproute2 for network namespaces";
  BackgroundRun run("hosts_interrupted", kSixOnExp1 + " --domain 63 --hosts 2");
  ASSERT_TRUE(run.wait_for_start(60s));
  EXPECT_NE(namespaces_of(63), "");
  run.interrupt();
  const std::optional<RunResult> r = run.wait(60s);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->exit_code, 130) << r->output;
  EXPECT_EQ(namespaces_of(63), "") << "Ctrl-C left namespaces behind";
  EXPECT_EQ(shell("pgrep -f '[r]p_.* --domain 63 '"), "") << "Ctrl-C left processes behind";
}

TEST(System, RobotsStartedElsewhereJoinARunThroughItsServer) {
  // The real-machines form on one: the core with --remote-robots, the
  // robots by spawn_robot.sh --join, as on another machine.
  const std::string exp1 = "--scenario scenarios/exp1_rectangle.yaml --robots 3 --seed 4 --domain 64";
  const RunResult local = run_experiment("remote_reference", exp1);
  ASSERT_EQ(local.exit_code, 0) << local.output;
  BackgroundRun run("remote_robots", exp1 + " --remote-robots --transport udp --discovery server");
  const std::string robots_dir = out_dir("remote_robots_logs");
  const std::string said = shell("cd '" + kSource +
                                 "' && launch_scripts/spawn_robot.sh --join 127.0.0.1:7064 --domain 64 "
                                 "--scenario scenarios/exp1_rectangle.yaml --id 1 --count 3 --log-dir '" +
                                 robots_dir + "' 2>&1");
  EXPECT_NE(said.find("robot 3 started"), std::string::npos) << said;
  const std::optional<RunResult> r = run.wait(120s);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->exit_code, 0) << r->output;
  EXPECT_NE(r->output.find("robots to join from elsewhere through 127.0.0.1:7064"), std::string::npos) << r->output;
  EXPECT_TRUE(read_file(fs::path(kRuns) / "remote_reference" / "trace.csv") ==
              read_file(fs::path(run.out()) / "trace.csv"));
  EXPECT_TRUE(fs::exists(fs::path(robots_dir) / "robot_2.log"));
}

TEST(System, TheLauncherShowsTheRunsProgressUnlessQuiet) {
  // Not a terminal here: a plain line, the first as soon as the controller
  // wrote one, then every 10 s.
  const std::string maze = "--scenario scenarios/exp6_maze.yaml --robots 3 --domain 65";
  const RunResult shown = run_experiment("progress_shown", maze);
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  EXPECT_NE(shown.output.find("run_experiment: step "), std::string::npos) << shown.output;
  EXPECT_NE(shown.output.find("% of the path · deviation "), std::string::npos) << shown.output;
  EXPECT_NE(read_file(fs::path(kRuns) / "progress_shown" / "progress.txt").find(" of the path"), std::string::npos);
  const RunResult quiet = run_experiment("progress_quiet", maze + " --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("run_experiment: step "), std::string::npos) << quiet.output;
}
