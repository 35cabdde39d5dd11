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
