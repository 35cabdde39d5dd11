// A short fault campaign (issue 16): launch_scripts/chaos.sh's runs, each
// hit by random faults while it runs, and what must hold whatever they hit.

#include "system_helpers.hpp"

#include <vector>

// Seed 26's three runs inject 8 faults of five kinds (pauses short and
// long, a kill, three restarts, a planner restart), the same every time.
// On UDP: on shared memory, a robot killed inside Fast DDS 2.9's
// data-sharing notification lock cripples the writers that feed it
// (docs/security.md, "Known limits"); the long campaigns measure that.
TEST(Chaos, ShortCampaignHasNoHangNoMissingSummaryNoOrphan) {
  const std::string out = out_dir("chaos");
  const std::string said =
      shell("cd '" + kSource + "' && launch_scripts/chaos.sh --runs 3 --seed 26 --transport udp --domain 55 --out '" +
            out + "' 2>&1; echo \"exit $?\"");
  EXPECT_NE(said.find("exit 0"), std::string::npos) << said;
  // The table's row: runs, faults, completed, failed cleanly, violations,
  // hangs, without a summary, left processes.
  const auto row = said.find("\n| 3 | ");
  ASSERT_NE(row, std::string::npos) << said;
  std::vector<int> cells;
  std::istringstream in(said.substr(row + 2, said.find('\n', row + 1) - row - 2));
  for (std::string cell; std::getline(in, cell, '|');) {
    if (cell.find_first_not_of(' ') != std::string::npos) cells.push_back(std::stoi(cell));
  }
  ASSERT_EQ(cells.size(), 8u) << said;
  EXPECT_GE(cells[1], 3) << "at least one fault a run";
  EXPECT_EQ(cells[2] + cells[3], 3) << "every run completed or failed with a reason";
  for (std::size_t i = 4; i < 8; ++i) EXPECT_EQ(cells[i], 0) << "column " << i << ": " << said;
  const std::string tsv = read_file(fs::path(out) / "chaos.tsv");
  EXPECT_EQ(count_lines(tsv), 4u) << "a header and one line a run";
  // --seed replays the faults: each run's first one (always injected) is
  // the seed's, whatever the run's timing.
  for (const char* first : {"\n1\tpause_short robot 2 2s", "\n2\tkill robot 4", "\n3\tpause_short robot 2 1s"}) {
    EXPECT_NE(tsv.find(first), std::string::npos) << first << " in\n" << tsv;
  }
  EXPECT_TRUE(shell("pgrep -f '[r]p_[a-z]* --domain 55 ' || true").empty());
}

// A robot SIGKILLed while it holds its state reader's data-sharing lock
// (tools/gdb/kill_in_lock.py stops it there): the physics server's next
// write to it waits out Fast DDS's 1-s lock timeout and fails, and the
// writer is made again without data-sharing, so that no later write waits.
// Before that, every write to a dead reader's writer waited 1 s until its
// lease ran out, and a robot restarted with the same id stalled the run.
TEST(Chaos, RobotKilledInsideItsDataSharingLockCostsOneWrite) {
  BackgroundRun run("kill_in_lock", "--scenario scenarios/exp6_maze.yaml --robots 6 --domain 56 --robot-timeout 3");
  ASSERT_TRUE(run.wait_for_step(50, std::chrono::seconds(120))) << read_file(run.out() + ".launcher.log");
  const std::string pid = shell("pgrep -f 'rp_robot --domain 56 .*--id 3( |$)' | head -1");
  ASSERT_FALSE(pid.empty());
  // The state reader is the first endpoint a robot makes: entity 0.0.1.4.
  const std::string said = shell("cd '" + kSource + "' && KIL_TARGET=fast_datasharing KIL_ENTITY=0.0.1.4 timeout 60 " +
                                 "gdb -q -p " + pid.substr(0, pid.find('\n')) +
                                 " -batch -x tools/gdb/kill_in_lock.py 2>&1");
  ASSERT_NE(said.find("kill_in_lock: "), std::string::npos) << said;
  const auto r = run.wait(std::chrono::seconds(240));
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->summary.is_object()) << r->output;
  EXPECT_TRUE(r->summary["completed"].get<bool>()) << r->summary.dump(2);
  EXPECT_EQ(r->summary["lost_robots"], json::array({3}));
  const std::string physics = read_file(fs::path(run.out()) / "logs" / "physics.log");
  EXPECT_NE(physics.find("rp/robot_3/state: a reader's process died holding its data-sharing lock; this writer goes on "
                         "without data-sharing"),
            std::string::npos)
      << physics;
}
