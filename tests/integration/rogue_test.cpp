// DDS Security against rogue participants (issue 16): real processes, a
// secure maze run at 3 robots attacked while it runs, each attack judged by
// what the rogue achieved and by the legitimate run, which must finish with
// the trace of the same run unattacked (a plain one: secure runs keep the
// trace byte for byte).

#include "system_helpers.hpp"

namespace {

const std::string kScenario = "--scenario scenarios/exp6_maze.yaml --robots 3";

std::string certs() { return (fs::path(kRuns) / "certs").string(); }

struct Attack {
  RunResult run;
  std::string rogue;  ///< the rogue's output
  std::string reference_trace;
};

// The maze on `domain`, secure, and the rogue (args) started once the run
// is past step 100; then the same run plain on the next domain.
std::optional<Attack> attack(const std::string& name, int domain, const std::string& rogue_args) {
  const std::string d = " --domain " + std::to_string(domain);
  BackgroundRun run(name, kScenario + d + " --secure --certs '" + certs() + "'");
  if (!run.wait_for_step(100, 120s)) return std::nullopt;
  Attack a;
  a.rogue = shell(std::string(RP_ROGUE) + d + " --seconds 3 " + rogue_args + " 2>&1");
  auto r = run.wait(300s);
  if (!r) return std::nullopt;
  a.run = *r;
  const RunResult plain = run_experiment(name + "_plain", kScenario + " --domain " + std::to_string(domain + 1));
  if (plain.exit_code != 0) return std::nullopt;
  a.reference_trace = read_file(fs::path(kRuns) / (name + "_plain") / "trace.csv");
  a.run.output += "\n" + read_file(fs::path(kRuns) / name / "logs" / "physics.log");
  return a;
}

void expect_unharmed(const Attack& a, const std::string& name) {
  EXPECT_EQ(a.run.exit_code, 0) << a.run.output;
  EXPECT_TRUE(a.run.summary.value("completed", false)) << a.run.summary.dump();
  const std::string trace = read_file(fs::path(kRuns) / name / "trace.csv");
  EXPECT_GT(trace.size(), 1000u);
  EXPECT_TRUE(trace == a.reference_trace) << "the attacked run's trace differs from the same run unattacked";
}

}  // namespace

TEST(Rogue, ParticipantWithoutCertificateSeesNothingAndCannotCommand) {
  const auto a = attack("rogue_plain", 50, "--as none --target 1");
  ASSERT_TRUE(a.has_value()) << "the secure run did not get going, or its plain twin failed";
  EXPECT_NE(a->rogue.find("rogue: heard 0 world, 0 state samples; commands matched 0 readers"), std::string::npos)
      << a->rogue;
  expect_unharmed(*a, "rogue_plain");
}

TEST(Rogue, RobotCertificateCannotCommandAnotherRobot) {
  // Robot 2's valid identity: its own permissions refuse robot 1's
  // partition and topics; the commands it then writes from its own
  // partition, naming robot 1, reach the physics server and are refused there.
  const auto a = attack("rogue_robot", 51, "--as robot_2 --certs '" + certs() + "' --target 1");
  ASSERT_TRUE(a.has_value()) << "the secure run did not get going, or its plain twin failed";
  EXPECT_NE(a->rogue.find("rogue: refused writer in partition robot_1"), std::string::npos) << a->rogue;
  EXPECT_NE(a->rogue.find("rogue: refused reader of rp/robot_1/state"), std::string::npos) << a->rogue;
  EXPECT_NE(a->rogue.find("rogue: refused reader of rp/world"), std::string::npos) << a->rogue;
  EXPECT_NE(a->rogue.find("commands matched 1 readers"), std::string::npos) << a->rogue;  // the physics server
  EXPECT_NE(a->run.output.find("dropped sample: command from another robot's writer"), std::string::npos)
      << a->run.output;
  expect_unharmed(*a, "rogue_robot");
}

TEST(Rogue, ForgedCertificateIsRefused) {
  // A CA of the rogue's own, named as ours, and a physics identity it signed.
  const std::string forged = (fs::path(kRuns) / "forged_certs").string();
  fs::remove_all(forged);
  ASSERT_NE(shell("'" + kSource + "/launch_scripts/make_certs.sh' --dir '" + forged + "' --robots 0 2>&1")
                .find("new"),
            std::string::npos);
  const auto a = attack("rogue_forged", 52, "--as physics --certs '" + forged + "' --target 1");
  ASSERT_TRUE(a.has_value()) << "the secure run did not get going, or its plain twin failed";
  EXPECT_NE(a->rogue.find("rogue: heard 0 world, 0 state samples"), std::string::npos) << a->rogue;
  expect_unharmed(*a, "rogue_forged");
}

TEST(Rogue, SecureWireCarriesNoUserDataInTheClear) {
  // A secure run over UDP captured on lo: every user DATA submessage is
  // inside an encrypted RTPS message. In the clear there are only the
  // participant announcements (SPDP, writer 0x000100c2) and the
  // authentication handshake (0x000201c3), which carries the identity
  // certificate and the signed permissions, public by design.
  if (getuid() != 0 || shell("command -v tshark").empty()) GTEST_SKIP() << "needs root and tshark";
  const RunResult r = run_experiment(
      "secure_wire", "--robots 3 --domain 53 --transport udp --max-steps 300 --capture --secure --certs '" + certs() + "'");
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_GE(r.summary["time_steps"].get<int>(), 300) << r.output;
  const std::string pcap = (fs::path(kRuns) / "secure_wire" / "capture.pcapng").string();
  const auto frames = [&](const std::string& filter, const std::string& field = "frame.number") {
    return shell("tshark -r '" + pcap + "' -Y '" + filter + "' -T fields -e " + field + " 2>/dev/null");
  };
  EXPECT_EQ(frames("rtps.sm.id == 0x15 && !(rtps.sm.wrEntityId.entityKind & 0xc0)"), "")
      << "user DATA submessages in the clear";
  std::istringstream clear(frames("rtps.sm.id == 0x15", "rtps.sm.wrEntityId"));
  std::set<std::string> writers;
  for (std::string w; std::getline(clear, w);) writers.insert(w);
  for (const std::string& w : writers) {
    EXPECT_TRUE(w.find("0x000100c2") != std::string::npos || w.find("0x000201c3") != std::string::npos)
        << "a DATA submessage in the clear from writer " << w;
  }
  // Not a test that cannot fail: the run's traffic was captured, and encrypted.
  EXPECT_GT(count_lines(frames("rtps.sm.id == 0x33")), 900u) << "too few SRTPS (encrypted) messages captured";
  EXPECT_GT(r.summary["traffic"]["rtps_bytes"]["all_frames"].get<double>(), 1e5);
}
