// Test helper: joins a running experiment's domain and writes malformed and
// out-of-range samples (unknown robot id, a step from the past and from the
// future, a NaN position, a request from an unregistered robot), to check
// that nodes drop and count them and the run carries on.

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
  rp::dds::Writer<rp::msg::RobotCommand> commands(p, rp::topics::kRobotCommand, rp::dds::Qos::LockstepKeyed);
  rp::dds::Writer<rp::msg::GcRequest> requests(p, rp::topics::kGcRequest, rp::dds::Qos::LockstepKeyed);
  // Wait until the run is well under way, so step 0 is in the past, and
  // until both writers found their readers (discovery matches each
  // endpoint on its own).
  std::uint32_t step = 0;
  auto ready = [&] { return step >= 30 && commands.matched() > 0 && requests.matched() > 0; };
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
  auto command = [&](std::uint16_t id, std::uint32_t s, float fx) {
    rp::msg::RobotCommand c;
    c.robot_id(id);
    c.step(s);
    rp::msg::Vec2 f;
    f.x(fx);
    f.y(0);
    c.force(f);
    commands.write(c);
  };
  auto request = [&](std::uint16_t id, float x) {
    rp::msg::GcRequest q;
    q.robot_id(id);
    q.step(step);
    q.queries(rp::query::kTask);
    rp::msg::Vec2 pos;
    pos.x(x);
    pos.y(0);
    q.position(pos);
    requests.write(q);
  };
  // Lockstep topics are best-effort and a reader may not have matched this
  // new writer yet: each bad sample goes out a few times.
  for (int round = 0; round < 5; ++round) {
    command(999, step, 1.0f);         // unknown robot id
    command(1, 0, 1.0f);              // a step from the past
    command(1, step + 100000, 1.0f);  // a step from the future
    request(998, 10.0f);              // never registered
    request(1, std::nanf(""));        // NaN position
    std::this_thread::sleep_for(50ms);
  }
  commands.wait_for_acks(std::chrono::milliseconds(2000));
  requests.wait_for_acks(std::chrono::milliseconds(2000));
  std::cout << "inject_bad_samples: 5 bad samples written at step " << step << "\n";
  return 0;
}
