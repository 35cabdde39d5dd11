// Integration tests of recording, replay and the viewer: the real
// executables and launcher on private domains, checked by independent
// tools (@mcap/core's reader, headless Chromium driven by playwright-core).

#include "system_helpers.hpp"

namespace {

const std::string kBin = RP_BIN_DIR;
const std::string kJs = RP_JS_DIR;

// @mcap/core's reading of a file (tests/js/mcap_check.mjs), as JSON.
json mcap_check(const std::string& file) {
  const std::string modules = kJs + "/node_modules/@mcap/core";
  EXPECT_TRUE(fs::exists(modules)) << modules << " missing: launch_scripts/test.sh installs tests/js's packages";
  const std::string out = shell("cd '" + kJs + "' && node mcap_check.mjs '" + file + "' 2>&1");
  try {
    return json::parse(out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "mcap_check: " << out;
    return json::object();
  }
}

// Foxglove's reading of a file (tests/js/foxglove_check.mjs), as JSON.
json foxglove_check(const std::string& file) {
  const std::string out = shell("cd '" + kJs + "' && node foxglove_check.mjs '" + file + "' 2>&1");
  try {
    return json::parse(out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "foxglove_check: " << out;
    return json::object();
  }
}

// The samples a run counted per topic (its summary's traffic), per-robot
// classes as they are.
std::map<std::string, std::uint64_t> counted(const json& summary) {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [topic, t] : summary["traffic"]["payload_bytes_per_topic"].items()) out[topic] = t["samples"];
  return out;
}

// The recording's messages per topic, per-robot topics summed into their class.
std::map<std::string, std::uint64_t> recorded(const json& check) {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [topic, n] : check["perTopic"].items()) {
    std::string cls = topic;
    const std::size_t slash = topic.find('/', 9);
    if (topic.rfind("rp/robot_", 0) == 0 && slash != std::string::npos) cls = "rp/robot_*" + topic.substr(slash);
    out[cls] += n.get<std::uint64_t>();
  }
  return out;
}

}  // namespace

TEST(System, ARecordedRunHoldsEverySampleTheRunCountedReadByAnIndependentReader) {
  const RunResult r = run_experiment(
      "recorded", "--scenario scenarios/exp1_rectangle.yaml --robots 3 --domain 66 --record --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string file = kRuns + "/recorded/run.mcap";
  ASSERT_TRUE(fs::exists(file)) << r.output;
  EXPECT_NE(r.output.find("run_experiment: recorded "), std::string::npos) << r.output;
  const json c = mcap_check(file);
  ASSERT_TRUE(c.contains("perTopic")) << c.dump();
  EXPECT_TRUE(c["streamAgrees"].get<bool>());
  const auto rec = recorded(c);
  for (const auto& [topic, n] : counted(r.summary)) {
    ASSERT_TRUE(rec.count(topic)) << topic << " not recorded";
    EXPECT_EQ(rec.at(topic), n) << topic;
  }
  EXPECT_EQ(rec.at("/scene"), rec.at("rp/world"));  // a scene update per world sample
  EXPECT_EQ(rec.at("rp/node_report"), 5u);          // planner, physics, 3 robots
  // Raw CDR (little-endian encapsulation 00 01) under our IDL; JSON scenes.
  EXPECT_EQ(c["firstBytes"]["rp/world"], "00010000");
  bool omgidl = false, scene_schema = false;
  for (const auto& s : c["schemas"]) {
    omgidl |= s["name"] == "rp::msg::World" && s["encoding"] == "omgidl";
    scene_schema |= s["name"] == "foxglove.SceneUpdate" && s["encoding"] == "jsonschema";
  }
  EXPECT_TRUE(omgidl && scene_schema) << c["schemas"].dump();
  EXPECT_GT(c["statistics"]["chunkCount"].get<int>(), 1);
  for (const auto& z : c["chunks"]) EXPECT_EQ(z, "zstd");
  std::set<std::string> attached;
  for (const auto& a : c["attachments"]) attached.insert(a["name"]);
  EXPECT_EQ(attached, (std::set<std::string>{"exp1_rectangle.yaml", "plan.json"}));
  // Foxglove's own decoder reads every DDS message from our IDL, and every
  // scene update is valid against Foxglove's published schema.
  const json fx = foxglove_check(file);
  ASSERT_TRUE(fx.contains("decoded")) << fx.dump();
  EXPECT_TRUE(fx["errors"].empty()) << fx.dump();
  for (const auto& [topic, n] : c["perTopic"].items()) {
    if (topic == "/scene") continue;
    EXPECT_EQ(fx["decoded"].value(topic, 0), n.get<int>()) << topic;
  }
  EXPECT_EQ(fx["scenes"], c["perTopic"]["/scene"]);
  EXPECT_EQ(fx["scenesValid"], fx["scenes"]);
  EXPECT_EQ(fx["worldStep"].get<int>() + 1, r.summary["time_steps"].get<int>());
  EXPECT_EQ(fx["worldRobots"], 3);
  // Our own reading agrees, and says it as `mcap info` would.
  const std::string info = shell(kBin + "/rp_mcap_info '" + file + "' 2>&1; echo rc=$?");
  EXPECT_NE(info.find("messages:    " + std::to_string(c["statistics"]["messageCount"].get<long>()) + " on 16 channels"),
            std::string::npos) << info;
  EXPECT_NE(info.find("rp::msg::World (cdr / omgidl)"), std::string::npos) << info;
  EXPECT_NE(info.find("rc=0"), std::string::npos) << info;
}

TEST(System, AReplayedRecordingGivesAFreshReaderTheSameWorldSamplesInOrder) {
  const RunResult r = run_experiment("replayed", "--scenario scenarios/exp1_rectangle.yaml --robots 3 --domain 67 --record --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string original = kRuns + "/replayed/run.mcap", again = kRuns + "/replayed/again.mcap",
                    late = kRuns + "/replayed/late.mcap";
  // A recorder with no controller, no physics, no robot: only the replay,
  // at the run's own pace (the lockstep topics are best-effort: a replay
  // many times faster than the run can outrun a reader on a slow machine,
  // which the recorder then reports as missed steps).
  auto replay_into = [&](const std::string& file, const std::string& from) {
    std::ofstream(file + ".sh") << kBin << "/rp_record --domain 68 --robots 3 --out '" << file << "' > '" << file
                                << ".log' 2>&1 &\nrec=$!\nsleep 1\n"
                                << kBin << "/rp_replay '" << original << "' --domain 68 --rate 1 " << from
                                << " 2>&1\nkill -INT $rec\nwait $rec\ncat '" << file << ".log'\n";
    return shell("timeout 120 bash '" + file + ".sh'");
  };
  const std::string out = replay_into(again, "");
  EXPECT_NE(out.find("rp_replay: "), std::string::npos) << out;
  const json a = mcap_check(original), b = mcap_check(again);
  ASSERT_TRUE(b.contains("digests")) << out;
  EXPECT_EQ(b["perTopic"]["rp/world"], a["perTopic"]["rp/world"]) << out;
  EXPECT_EQ(b["digests"]["rp/world"], a["digests"]["rp/world"]) << out;
  EXPECT_EQ(b["perTopic"]["rp/plan_reply"], 1);
  // From a later step: the plan and fleet first, then the world from there.
  // (A step's world sample is sent twice where the lockstep repaired it,
  // so the steps are compared, not the counts.)
  const std::string log = read_file(kRuns + "/replayed/logs/record.log");
  const std::size_t at = log.find("world steps 0-");
  ASSERT_NE(at, std::string::npos) << log;
  const std::string last = log.substr(at + 14, log.find(',', at) - at - 14);
  const std::string out2 = replay_into(late, "--from 2000");
  EXPECT_NE(out2.find("world steps 2000-" + last + ", 0 missed"), std::string::npos) << out2;
  const json l = mcap_check(late);
  EXPECT_EQ(l["perTopic"]["rp/plan_reply"], 1) << out2;
  EXPECT_EQ(l["perTopic"]["rp/fleet"], 1) << out2;
}

TEST(System, ReplayRefusesABadFileOrStepWithOneLine) {
  const std::string bad = kRuns + "/not_an_mcap.mcap";
  std::ofstream(bad) << "name: hello\n";
  const std::string out = shell(kBin + "/rp_replay '" + bad + "' --domain 69 2>&1; echo rc=$?");
  EXPECT_NE(out.find("bad magic"), std::string::npos) << out;
  EXPECT_NE(out.find("rc=2"), std::string::npos) << out;
  EXPECT_EQ(count_lines(out), 2u) << out;
  const std::string info = shell(kBin + "/rp_mcap_info '" + bad + "' 2>&1; echo rc=$?");
  EXPECT_NE(info.find("rp_mcap_info: " + bad + ": offset 0: not an MCAP file (bad magic)"), std::string::npos) << info;
  EXPECT_NE(info.find("rc=2"), std::string::npos) << info;
}

namespace {

// rp_view in the background: its log names its port; SIGINT stops it.
class Viewer {
 public:
  Viewer(const std::string& args, const std::string& log) : log_(log) {
    fs::remove(log);  // an earlier run's address is not this one's
    const std::string cmd = "exec " + kBin + "/rp_view --port 0 " + args + " > '" + log + "' 2>&1";
    pid_ = fork();
    if (pid_ == 0) {
      execl("/bin/bash", "bash", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Viewer() { stop(); }
  /// The page's address once rp_view serves it (waits up to 20 s), or "".
  std::string url() {
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < end) {
      const std::string text = read_file(log_);
      const std::size_t at = text.find("http://127.0.0.1:");
      if (at != std::string::npos && text.find('\n', at) != std::string::npos) return text.substr(at, text.find('\n', at) - at);
      std::this_thread::sleep_for(50ms);
    }
    return "";
  }
  /// SIGINT; true if it exited within 10 s.
  bool stop() {
    if (pid_ <= 0) return true;
    kill(pid_, SIGINT);
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return true;
      }
      std::this_thread::sleep_for(100ms);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    return false;
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
};

// The page in headless Chromium (tests/js/view_check.mjs), as JSON.
json view_check(const std::string& url, const std::string& args) {
  const std::string out = shell("cd '" + kJs + "' && timeout 400 node view_check.mjs '" + url + "' " + args + " 2>&1");
  try {
    return json::parse(out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "view_check: " << out;
    return json::object();
  }
}

::testing::AssertionResult advancing(const json& steps) {
  std::set<int> distinct;
  int last = -1;
  for (const auto& s : steps) {
    if (s.get<int>() < last) return ::testing::AssertionFailure() << "the step went back: " << steps.dump();
    last = s.get<int>();
    distinct.insert(last);
  }
  if (distinct.size() < 5) return ::testing::AssertionFailure() << "the step hardly moved: " << steps.dump();
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(System, TheViewerPlaysARecordingInChromiumAndSeeksIt) {
  const RunResult r = run_experiment("view_replay", "--scenario scenarios/exp1_rectangle.yaml --robots 3 --domain 57 --record --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string dir = kRuns + "/view_replay";
  Viewer viewer("--replay '" + dir + "/run.mcap'", dir + "/view.log");
  const std::string url = viewer.url();
  ASSERT_FALSE(url.empty()) << read_file(dir + "/view.log");
  const json v = view_check(url, "--seconds 2 --seek 0.5 --shot '" + dir + "/viewer_replay.png'");
  EXPECT_TRUE(v["errors"].empty()) << v.dump();
  EXPECT_EQ(v["mode"], "recording");
  EXPECT_EQ(v["robots"], 3) << v.dump();
  EXPECT_TRUE(advancing(v["steps"]));  // it plays from the start at the run's pace
  // A frame a step, and one more where the status changed after a step's
  // world sample (the start, the end).
  EXPECT_GE(v["frames"].get<int>(), r.summary["time_steps"].get<int>() + 1) << v.dump();
  EXPECT_LE(v["frames"].get<int>(), r.summary["time_steps"].get<int>() + 3) << v.dump();
  EXPECT_GT(v["deviationPoints"].get<int>(), 100);
  // Seeking to the middle while paused shows the middle, and stays there.
  EXPECT_NEAR(v["seekStep"].get<double>(), r.summary["time_steps"].get<double>() / 2, 2.0) << v.dump();
  EXPECT_EQ(v["seekStep"], v["seekStepLater"]);
  ASSERT_TRUE(fs::exists(dir + "/viewer_replay.png"));
  EXPECT_GT(fs::file_size(dir + "/viewer_replay.png"), 10000u);
  EXPECT_TRUE(viewer.stop());
}

TEST(System, TheViewerFollowsALiveRunInChromium) {
  const std::string dir = out_dir("view_live");
  fs::create_directories(dir);
  Viewer viewer("--domain 58 --scenario '" + kSource + "/scenarios/exp6_maze.yaml' --robots 3", dir + ".view.log");
  const std::string url = viewer.url();
  ASSERT_FALSE(url.empty()) << read_file(dir + ".view.log");
  // The page first, then the run it watches.
  const std::string run = launcher("--scenario scenarios/exp6_maze.yaml --robots 3 --domain 58 --quiet", dir) + " > '" +
                          dir + ".launcher.log' 2>&1";
  const json v = view_check(url, "--start \"" + run + "\" --shot '" + dir + ".viewer_live.png'");
  EXPECT_TRUE(v["errors"].empty()) << v.dump();
  EXPECT_EQ(v["runExit"], 0) << read_file(dir + ".launcher.log");
  EXPECT_EQ(v["mode"], "live");
  EXPECT_EQ(v["robots"], 3) << v.dump();
  EXPECT_TRUE(advancing(v["steps"]));  // while the run went
  const json summary = json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(v["finalStep"].get<int>() + 1, summary["time_steps"].get<int>()) << v.dump();
  EXPECT_GE(v["frames"].get<int>(), summary["time_steps"].get<int>() + 1) << v.dump();  // none lost
  EXPECT_LE(v["frames"].get<int>(), summary["time_steps"].get<int>() + 3) << v.dump();
  EXPECT_GT(fs::file_size(dir + ".viewer_live.png"), 10000u);
  EXPECT_TRUE(viewer.stop());
}

TEST(System, TheViewerRefusesAFileWithoutAScenarioAndALiveViewWithoutOne) {
  const std::string empty = kRuns + "/no_scene.mcap";
  shell(kBin + "/rp_record --domain 59 --seconds 0.2 --out '" + empty + "' 2>&1");
  std::string out = shell(kBin + "/rp_view --replay '" + empty + "' --port 0 2>&1; echo rc=$?");
  EXPECT_NE(out.find("no scenario attached"), std::string::npos) << out;
  EXPECT_NE(out.find("rc=2"), std::string::npos) << out;
  out = shell(kBin + "/rp_view --domain 59 --port 0 2>&1; echo rc=$?");
  EXPECT_NE(out.find("--scenario FILE is required"), std::string::npos) << out;
  EXPECT_EQ(out.find("rc=0"), std::string::npos) << out;
}
