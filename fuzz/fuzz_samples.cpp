// libFuzzer target: every DDS sample type, fed arbitrary CDR bytes through
// its generated type support (as a reader would deserialize them), then
// handed to the code that takes that sample in our nodes: the controller's
// boundary and its run core, the physics server's barrier and world, the
// robot's boundary, brain and lockstep follower, the planner's boundary and
// planner. The first byte picks the type.

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/checked_type.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/boundary.hpp"
#include "rigorpush/controller/run.hpp"
#include "rigorpush/physics/lockstep_barrier.hpp"
#include "rigorpush/physics/physics_world.hpp"
#include "rigorpush/planner/boundary.hpp"
#include "rigorpush/robot/boundary.hpp"
#include "rigorpush/robot/lockstep_follower.hpp"
#include "rigorpush/robot/robot_brain.hpp"

#include <rigorpushPubSubTypes.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

struct Nodes {
  rp::scenario::Scenario scenario = rp::scenario::load_scenario(RP_FUZZ_SCENARIO);
  rp::physics::PhysicsWorld world{scenario};
  rp::physics::LockstepBarrier barrier{rp::physics::LockstepParams{}};
  rp::controller::Run run{scenario, rp::controller::RunParams{}, Clock::now()};
  rp::robot::LockstepFollower follower{0.2};
  rp::robot::RobotBrain brain{rp::Specialty::Pusher, rp::robot::RobotParams::from_scenario(scenario)};
  Nodes() {
    world.add_robot(1, {100.0, 100.0});
    barrier.join(1);
    barrier.begin_step(0, Clock::now());
    run.begin(Clock::now());
  }
};

Nodes& nodes() {
  static Nodes n;
  return n;
}

// Deserializes `bytes` as T through its type support as our readers use it
// (the generated one, Checked); false if the bytes are not a T (what a
// reader then drops).
template <typename T, typename PubSub>
bool decode(const std::uint8_t* bytes, std::size_t size, T& out) {
  rp::dds::Checked<PubSub> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, bytes, size);  // an empty payload has no buffer
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &out);
}

template <typename T, typename PubSub, typename Handle>
void feed(const std::uint8_t* bytes, std::size_t size, Handle handle) {
  T sample;
  if (decode<T, PubSub>(bytes, size, sample)) handle(sample);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  namespace msg = rp::msg;
  namespace ctl = rp::controller;
  Nodes& n = nodes();
  const std::uint8_t* b = data + 1;
  const std::size_t s = size - 1;
  const auto now = Clock::now();
  switch (data[0] % 11) {
    case 0:
      feed<msg::GcRequest, msg::GcRequestPubSubType>(b, s, [&](const msg::GcRequest& q) {
        if (ctl::request_valid(q)) n.run.on_request(ctl::from_msg(q));
      });
      break;
    case 1:
      feed<msg::World, msg::WorldPubSubType>(b, s, [&](const msg::World& w) { n.run.on_world(ctl::from_msg(w), now); });
      break;
    case 2:
      feed<msg::PlanReply, msg::PlanReplyPubSubType>(b, s, [&](const msg::PlanReply& r) { n.run.on_plan(ctl::from_msg(r)); });
      break;
    case 3:
      feed<msg::Contacts, msg::ContactsPubSubType>(b, s, [&](const msg::Contacts& c) { n.run.on_contacts(ctl::from_msg(c)); });
      break;
    case 4:
      feed<msg::NodeReport, msg::NodeReportPubSubType>(b, s, [&](const msg::NodeReport& r) { n.run.on_report(ctl::from_msg(r)); });
      break;
    case 5:
      feed<msg::RobotCommand, msg::RobotCommandPubSubType>(b, s, [&](const msg::RobotCommand& c) {
        if (n.barrier.offer(c.robot_id(), c.step()) == rp::physics::LockstepBarrier::Verdict::Answer) {
          n.world.set_command(c.robot_id(), rp::dds::from_msg(c.force()), c.flags());
        }
      });
      break;
    case 6:
      feed<msg::RobotState, msg::RobotStatePubSubType>(b, s, [&](const msg::RobotState& st) { n.follower.on_state(st.step()); });
      break;
    case 7:
      feed<msg::Fleet, msg::FleetPubSubType>(b, s, [](const msg::Fleet&) {});
      break;
    case 9:
      feed<msg::GcReply, msg::GcReplyPubSubType>(b, s, [&](const msg::GcReply& r) {
        rp::robot::ControllerInfo info;
        rp::robot::Needs asked = n.brain.initial_needs();
        asked.queries = 0xFF;  // as if every question was asked
        rp::robot::merge_reply(r, asked, info);
        n.brain.decide(rp::robot::SelfState{r.step(), {120.0, 120.0}, {0.0, 0.0}}, info);
      });
      break;
    case 10:
      feed<msg::PlanRequest, msg::PlanRequestPubSubType>(b, s, [&](const msg::PlanRequest& q) {
        rp::planner::answer(n.scenario, q, 200, 50);
      });
      break;
    default:
      feed<msg::RunStatus, msg::RunStatusPubSubType>(b, s, [](const msg::RunStatus&) {});
      break;
  }
  n.run.take_outbox();
  n.run.take_trace();
  n.run.take_robot_rows();
  return 0;
}
