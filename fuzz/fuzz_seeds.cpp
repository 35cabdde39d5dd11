// Writes fuzz_samples's seed corpus: one file per sample type, a sample of
// that type serialized through its generated type support after the type
// byte fuzz_samples reads first. Usage: fuzz_seeds DIR

#include <rigorpushPubSubTypes.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

template <typename T, typename PubSub>
void seed(const std::filesystem::path& dir, unsigned char kind, const char* name, T sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  type.serialize(&sample, &payload);
  std::ofstream out(dir / name, std::ios::binary);
  out.put(static_cast<char>(kind));
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
    return 2;
  }
  namespace msg = rp::msg;
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  msg::GcRequest q;
  q.robot_id(1);
  q.step(3);
  q.queries(0xFF);
  q.target_types().push_back(1);
  seed<msg::GcRequest, msg::GcRequestPubSubType>(dir, 0, "gc_request", q);
  msg::World w;
  w.step(3);
  msg::RobotKinematics rk;
  rk.id(1);
  w.robots().push_back(rk);
  seed<msg::World, msg::WorldPubSubType>(dir, 1, "world", w);
  msg::PlanReply pr;
  pr.request_id(1);
  pr.ok(true);
  pr.poses().push_back(msg::Pose2D());
  pr.poses().push_back(msg::Pose2D());
  seed<msg::PlanReply, msg::PlanReplyPubSubType>(dir, 2, "plan_reply", pr);
  msg::Contacts c;
  c.events().push_back(msg::ContactEvent());
  seed<msg::Contacts, msg::ContactsPubSubType>(dir, 3, "contacts", c);
  msg::NodeReport nr;
  nr.node("robot");
  nr.behavior_steps().push_back(1);
  seed<msg::NodeReport, msg::NodeReportPubSubType>(dir, 4, "node_report", nr);
  msg::RobotCommand cmd;
  cmd.robot_id(1);
  seed<msg::RobotCommand, msg::RobotCommandPubSubType>(dir, 5, "robot_command", cmd);
  seed<msg::RobotState, msg::RobotStatePubSubType>(dir, 6, "robot_state", msg::RobotState());
  msg::Fleet f;
  f.members().push_back(msg::FleetMember());
  seed<msg::Fleet, msg::FleetPubSubType>(dir, 7, "fleet", f);
  seed<msg::RunStatus, msg::RunStatusPubSubType>(dir, 8, "run_status", msg::RunStatus());
  msg::GcReply reply;
  reply.targets().push_back(msg::TargetPoint());
  reply.path().push_back(msg::Vec2());
  seed<msg::GcReply, msg::GcReplyPubSubType>(dir, 9, "gc_reply", reply);
  msg::PlanRequest plan;
  plan.scenario("exp1_rectangle");
  plan.planner("dijkstra");
  seed<msg::PlanRequest, msg::PlanRequestPubSubType>(dir, 10, "plan_request", plan);
  return 0;
}
