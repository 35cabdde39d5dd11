// The results unit: the files of a run directory and summary.json's fields.
#include "rigorpush/controller/results.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace rp;
using namespace rp::controller;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Record {
  scenario::Scenario scenario;
  std::string failure = "step limit of 9 reached before the goal";
  RunMetrics metrics;
  ThesisTrafficModel model;
  std::optional<PlanResult> plan;
  std::vector<std::uint16_t> lost{2};
  Fleet fleet{scenario};
  std::map<std::uint16_t, std::uint32_t> joined;
  std::map<std::string, NodeTraffic> reports;
  std::vector<std::string> expected{"planner", "physics"};
  std::map<std::string, TopicTraffic> own;
  DropCounter drops;
  RunRecord record(std::optional<std::uint32_t> applied) const {
    return RunRecord{scenario, 4,     RunPhase::Failed, failure, applied,  3,   2.0,  0.5, metrics, model, {}, plan,
                     lost,     fleet, joined,           reports, expected, own, drops};
  }
};
}  // namespace

TEST(Results, SummaryCarriesEveryContractFieldAndNullsWhatDidNotHappen) {
  Record r;
  r.scenario.name = "unit";
  r.scenario.goal = {3, 4, 0};
  const auto none = summary_json(r.record(std::nullopt));
  for (const char* k : {"scenario",
                        "robots",
                        "seed",
                        "completed",
                        "failure",
                        "time_steps",
                        "taxi_steps",
                        "wall_seconds",
                        "steps_per_second",
                        "discovery_seconds",
                        "object_diameter",
                        "deviation",
                        "final_error",
                        "collisions_reposition",
                        "behavior_pct",
                        "traffic",
                        "plan",
                        "lost_robots",
                        "fleet",
                        "robots_joined",
                        "dropped_samples"}) {
    EXPECT_TRUE(none.contains(k)) << k;
  }
  EXPECT_EQ(none["time_steps"], 0);
  EXPECT_TRUE(none["final_error"]["position"].is_null());
  EXPECT_TRUE(none["plan"]["planner"].is_null());
  EXPECT_EQ(none["failure"], r.failure);
  const auto ran = summary_json(r.record(9));
  EXPECT_EQ(ran["time_steps"], 10);
  EXPECT_DOUBLE_EQ(ran["steps_per_second"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(ran["final_error"]["position"].get<double>(), 5.0);
  EXPECT_EQ(ran["seed"], 4);
  EXPECT_EQ(ran["lost_robots"], std::vector<int>{2});
}

TEST(Results, AFailedPlanKeepsItsError) {
  Record r;
  r.plan = PlanResult{1, false, "unreachable", "astar", {}, 0, 0, 0.0, 0.0, 1.5};
  const auto s = summary_json(r.record(std::nullopt));
  EXPECT_EQ(s["plan"]["planner"], "astar");
  EXPECT_EQ(s["plan"]["error"], "unreachable");
}

TEST(Results, TheWriterLaysOutTheRunDirectory) {
  const auto dir = std::filesystem::temp_directory_path() / "rp_results_test";
  std::filesystem::remove_all(dir);
  {
    ResultsWriter w(dir.string(), true);
    TraceRow row;
    row.step = 3;
    row.task_type = TaskType::Push;
    w.trace(row);
    w.robot({3, 7, Specialty::LeftAdjuster, {1.234, 5.0}, Behavior::Avoiding});
    Record r;
    w.flush();
    w.write(summary_json(r.record(3)), r.scenario, {}, {});
  }
  EXPECT_EQ(slurp(dir / "trace.csv").rfind(trace_header(), 0), 0u);
  EXPECT_NE(slurp(dir / "trace.csv").find("3,0,push,none,"), std::string::npos);
  EXPECT_EQ(slurp(dir / "robots.csv"), "step,id,specialty,x,y,behavior\n3,7,left_adjuster,1.23,5.00,avoiding\n");
  for (const char* f : {"summary.json", "plot_path.svg", "plot_deviation.svg", "report.md"}) {
    EXPECT_TRUE(std::filesystem::file_size(dir / f) > 0) << f;
  }
  std::filesystem::remove_all(dir);
}

TEST(Results, AnUnwritableDirectoryIsNamed) {
  try {
    ResultsWriter w("/proc/rp_cannot_write_here", false);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/rp_cannot_write_here"), std::string::npos) << e.what();
  }
}

TEST(Results, ThePostmortemSaysWhereTheTraceEnds) {
  const std::string header = "step,task_index,task_type,subtask,x,y,theta_deg,deviation\n";
  const std::string rows = "0,0,reposition,none,1,2,3,0\n1,0,reposition,none,1,2,3,0\n17,2,push,none,1,2,3,0\n";
  EXPECT_EQ(last_trace_step(header + rows), std::optional<std::uint32_t>(17));
  // A row cut short by the dying writer does not count; nor half a field count.
  EXPECT_EQ(last_trace_step(header + rows + "18,2,pu"), std::optional<std::uint32_t>(17));
  EXPECT_EQ(last_trace_step(header + rows + "18,2,push\n"), std::optional<std::uint32_t>(17));
  EXPECT_FALSE(last_trace_step(header).has_value());
  EXPECT_FALSE(last_trace_step("").has_value());
  EXPECT_FALSE(last_trace_step("no newline at all").has_value());
  EXPECT_FALSE(last_trace_step(header + "x,0,push,none,1,2,3,0\n").has_value());

  const auto s = postmortem_summary(header + rows, "the controller died (signal 9)", "exp6_maze", 3, 1);
  EXPECT_FALSE(s["completed"].get<bool>());
  EXPECT_TRUE(s["postmortem"].get<bool>());
  EXPECT_EQ(s["time_steps"].get<int>(), 18);
  EXPECT_EQ(s["failure"].get<std::string>(),
            "the controller died (signal 9) at step 17 (trace.csv holds steps 0 to 17)");
  EXPECT_EQ(s["scenario"].get<std::string>(), "exp6_maze");
  const auto empty = postmortem_summary(header, "the controller died (signal 6)", "exp1", 3, 2);
  EXPECT_EQ(empty["time_steps"].get<int>(), 0);
  EXPECT_NE(empty["failure"].get<std::string>().find("before step 0"), std::string::npos);
}
