// Test helper: joins a running experiment's domain and writes malformed and
// out-of-range samples (unknown robot id, a step from the past and from the
// future, a NaN position, a request from an unregistered robot), to check
// that nodes drop and count them and the run carries on. Each id's samples
// are written in that robot's partition, as a robot writes them, so they
// reach the nodes' checks beyond the sender's; one command names robot 2
// from robot 1's partition, which the sender check refuses.

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/protocol.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

int main(int argc, char** argv) {
  rp::dds::CommonFlags flags;
  CLI::App app{"inject_bad_samples"};
  flags.add_to(app);
  CLI11_PARSE(app, argc, argv);
  using namespace std::chrono_literals;
  rp::dds::Participant p(flags.participant("rp_inject", false));
  rp::dds::Reader<rp::msg::World> world(p, rp::topics::kWorld, rp::dds::Qos::Lockstep);
  using Commands = rp::dds::Writer<rp::msg::RobotCommand>;
  using Requests = rp::dds::Writer<rp::msg::GcRequest>;
  const auto in = [](std::uint16_t id) { return rp::robot_partition(id); };
  Commands commands(p, rp::topics::kRobotCommand, rp::dds::Qos::LockstepKeyed, "", in(1));
  Commands stranger(p, rp::topics::kRobotCommand, rp::dds::Qos::LockstepKeyed, "", in(999));
  Requests requests(p, rp::topics::kGcRequest, rp::dds::Qos::LockstepKeyed, "", in(1));
  Requests unregistered(p, rp::topics::kGcRequest, rp::dds::Qos::LockstepKeyed, "", in(998));
  // Wait until the run is well under way, so step 0 is in the past, and
  // until both writers found their readers (discovery matches each
  // endpoint on its own).
  std::uint32_t step = 0;
  auto ready = [&] {
    return step >= 30 && commands.matched() > 0 && stranger.matched() > 0 && requests.matched() > 0 &&
           unregistered.matched() > 0;
  };
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!ready() && std::chrono::steady_clock::now() < deadline) {
    rp::msg::World w;
    while (world.take(w)) step = w.step();
    std::this_thread::sleep_for(5ms);
  }
  if (!ready()) {
    std::cerr << "inject_bad_samples: the run did not start\n";
    return 1;
  }
  rp::msg::World w;
  while (world.take(w)) step = w.step();  // the latest step
  auto command = [&](Commands& writer, std::uint16_t id, std::uint32_t s, float fx) {
    rp::msg::RobotCommand c;
    c.robot_id(id);
    c.step(s);
    rp::msg::Vec2 f;
    f.x(fx);
    f.y(0);
    c.force(f);
    writer.write(c);
  };
  auto request = [&](Requests& writer, std::uint16_t id, float x) {
    rp::msg::GcRequest q;
    q.robot_id(id);
    q.step(step);
    q.queries(rp::query::kTask);
    rp::msg::Vec2 pos;
    pos.x(x);
    pos.y(0);
    q.position(pos);
    writer.write(q);
  };
  // Lockstep topics are best-effort and a reader may not have matched this
  // new writer yet: each bad sample goes out a few times.
  for (int round = 0; round < 5; ++round) {
    command(stranger, 999, step, 1.0f);         // unknown robot id
    command(commands, 1, 0, 1.0f);              // a step from the past
    command(commands, 1, step + 100000, 1.0f);  // a step from the future
    command(commands, 2, step, 1.0f);           // robot 2's command from robot 1's writer
    request(unregistered, 998, 10.0f);          // never registered
    request(requests, 1, std::nanf(""));        // NaN position
    std::this_thread::sleep_for(50ms);
  }
  std::this_thread::sleep_for(500ms);  // best-effort writers: nothing to acknowledge
  std::cout << "inject_bad_samples: 6 bad samples written at step " << step << "\n";
  return 0;
}
