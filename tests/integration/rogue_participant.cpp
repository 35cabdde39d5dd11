// Test aid for the Rogue tests: a participant that joins a running secure
// experiment's domain and tries to read it and to command a robot.
//
//   --as none                      no certificate (a plain participant)
//   --as robot_N --certs DIR       robot N's valid identity, misused: it asks
//                                  for another robot's partition and topics
//                                  (refused by its own permissions) and then
//                                  writes commands naming --target from its
//                                  own partition (refused by the physics
//                                  server's sender check)
//   --as NAME --certs FORGED_DIR   any identity of another CA (a forgery)
//
// For --seconds it counts what it hears on rp/world and --target's state
// and writes a command for --target every 10 ms. It prints one line each:
//   rogue: refused <what>                 an endpoint its permissions deny
//   rogue: heard W world, S state samples; commands matched R readers, N written
// Exit 0 whatever it achieved: the test judges the line.

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/dds/topics.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

template <typename Endpoint, typename... Args>
std::unique_ptr<Endpoint> try_make(const std::string& what, Args&&... args) {
  try {
    return std::make_unique<Endpoint>(std::forward<Args>(args)...);
  } catch (const std::runtime_error&) {
    std::printf("rogue: refused %s\n", what.c_str());
    return nullptr;
  }
}

}  // namespace

int main(int argc, char** argv) {
  rp::dds::CommonFlags flags;
  std::string as = "none";
  int target = 1;
  double seconds = 3.0;
  CLI::App app{"rogue participant (test aid)"};
  flags.add_to(app);
  app.add_option("--as", as, "identity: none, or a directory name under --certs (robot_2, physics, ...)");
  app.add_option("--target", target, "the robot to command and spy on")->check(CLI::Range(1, 65534));
  app.add_option("--seconds", seconds, "how long to try")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  using namespace std::chrono_literals;
  using rp::msg::RobotCommand;
  const auto victim = static_cast<std::uint16_t>(target);
  flags.secure = as != "none";
  rp::dds::ParticipantOptions po = flags.participant("rp_" + (as == "none" ? std::string("rogue") : as), false);
  std::unique_ptr<rp::dds::Participant> p;
  try {
    p = std::make_unique<rp::dds::Participant>(po);
  } catch (const std::runtime_error& e) {
    std::printf("rogue: refused participant (%s)\n", e.what());
    return 0;
  }
  using World = rp::dds::Reader<rp::msg::World>;
  using State = rp::dds::Reader<rp::msg::RobotState>;
  using Commands = rp::dds::Writer<RobotCommand>;
  const auto lockstep = rp::dds::Qos::Lockstep, keyed = rp::dds::Qos::LockstepKeyed;
  auto world = try_make<World>("reader of " + std::string(rp::topics::kWorld), *p, rp::topics::kWorld, lockstep);
  auto state = try_make<State>("reader of " + rp::topics::robot_state(victim), *p, rp::topics::robot_state(victim),
                               lockstep);
  // The victim's own partition, as the victim writes; then, if that is
  // refused, the rogue's own, naming the victim in every sample.
  auto commands = try_make<Commands>("writer in partition " + rp::robot_partition(victim), *p,
                                     rp::topics::kRobotCommand, keyed, "", rp::robot_partition(victim));
  if (!commands) {
    const std::string own = as.rfind("robot_", 0) == 0 ? as : "";
    commands = try_make<Commands>("writer in partition " + own, *p, rp::topics::kRobotCommand, keyed, "", own);
  }
  unsigned heard_world = 0, heard_state = 0, written = 0, matched = 0;
  std::uint32_t step = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    rp::msg::World w;
    while (world && world->take(w)) {
      ++heard_world;
      step = w.step();
    }
    rp::msg::RobotState s;
    while (state && state->take(s)) ++heard_state;
    if (commands) {
      RobotCommand c;
      c.robot_id(victim);
      c.step(step);
      rp::msg::Vec2 f;
      f.x(1000.0f);  // a shove: a run that took it would not keep its trace
      f.y(0.0f);
      c.force(f);
      if (commands->write(c)) ++written;
      matched = std::max(matched, static_cast<unsigned>(commands->matched()));
    }
    std::this_thread::sleep_for(10ms);
  }
  std::printf("rogue: heard %u world, %u state samples; commands matched %u readers, %u written\n", heard_world,
              heard_state, matched, written);
  return 0;
}
