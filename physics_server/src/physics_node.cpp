#include "rigorpush/physics/physics_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_report.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/physics/physics_world.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <set>

namespace rp::physics {

using Clock = std::chrono::steady_clock;

struct PhysicsNode::Impl {
  PhysicsNodeOptions opts;
  scenario::Scenario scenario;
  PhysicsWorld world;
  dds::Participant participant;
  dds::Reader<msg::Fleet> fleet_reader;
  dds::Reader<msg::RunStatus> status_reader;
  dds::Reader<msg::RobotCommand> command_reader;
  dds::Writer<msg::World> world_writer;
  dds::Writer<msg::Contacts> contact_writer;
  std::map<std::uint16_t, dds::Writer<msg::RobotState>> state_writers;
  dds::NodeReporter reporter;
  dds::Waiter waiter;
  DropCounter drops;

  bool started = false;
  bool run_over = false;
  std::map<std::uint16_t, msg::FleetMember> fleet;       // latest fleet
  std::set<std::uint16_t> answered;                      // robots whose command for the current step is in
  std::map<std::uint16_t, std::uint32_t> last_answered;  // per robot: the last step it answered
  std::map<std::uint16_t, std::uint8_t> behavior;        // per robot: behaviour of its last command
  msg::World last_world;                                 // the step's samples, kept to re-send
  std::map<std::uint16_t, msg::RobotState> last_states;
  std::uint64_t resent = 0;
  Clock::time_point step_published{};
  Clock::time_point last_send{};
  Clock::time_point start_requested{};

  explicit Impl(const PhysicsNodeOptions& o)
      : opts(o),
        scenario(scenario::load_scenario(o.scenario_file)),
        world(scenario),
        participant(o.common.participant("rp_physics", true)),
        fleet_reader(participant, topics::kFleet, dds::Qos::Latched),
        status_reader(participant, topics::kRunStatus, dds::Qos::Latched),
        command_reader(participant, topics::kRobotCommand, dds::Qos::LockstepKeyed),
        world_writer(participant, topics::kWorld, dds::Qos::Lockstep),
        contact_writer(participant, topics::kContact, dds::Qos::Step),
        reporter(participant) {
    waiter.attach(fleet_reader);
    waiter.attach(status_reader);
    waiter.attach(command_reader);
  }

  void drop(const std::string& reason, const std::string& detail) { dds::drop_sample(drops, reason, detail); }

  // Adds bodies for fleet members the world does not have yet.
  void add_new_members() {
    for (const auto& [id, m] : fleet) {
      if (world.has_robot(id)) continue;
      world.add_robot(id, dds::from_msg(m.spawn()));
      state_writers.emplace(id, dds::Writer<msg::RobotState>(participant, topics::robot_state(id), dds::Qos::Lockstep,
                                                             topics::kRobotStateClass));
      behavior[id] = static_cast<std::uint8_t>(Behavior::Waiting);
      spdlog::info("robot {} added at ({:.1f}, {:.1f}) at step {}", id, m.spawn().x(), m.spawn().y(),
                   world.step_count());
    }
  }

  std::vector<std::uint16_t> active_robots() const {
    std::vector<std::uint16_t> ids;
    for (std::uint16_t id : world.robot_ids()) {
      if (!world.is_lost(id)) ids.push_back(id);
    }
    return ids;
  }

  // The one place this boundary turns world state into samples.
  void publish_step() {
    const std::uint32_t k = world.step_count();
    msg::World w;
    w.step(k);
    const BodyState o = world.object();
    w.object_position(dds::to_msg(o.position));
    w.object_theta(static_cast<float>(o.theta));
    w.object_velocity(dds::to_msg(o.velocity));
    w.object_omega(static_cast<float>(o.omega));
    for (std::uint16_t id : world.robot_ids()) {
      const BodyState r = world.robot(id);
      msg::RobotKinematics rk;
      rk.id(id);
      rk.behavior(behavior[id]);
      rk.lost(world.is_lost(id));
      rk.position(dds::to_msg(r.position));
      rk.velocity(dds::to_msg(r.velocity));
      w.robots().push_back(rk);
    }
    world_writer.write(w);
    last_world = w;
    if (!world.contacts().empty()) {
      msg::Contacts c;
      c.step(k);
      for (const Contact& e : world.contacts()) {
        if (c.events().size() >= 512) break;
        msg::ContactEvent ev;
        ev.kind(static_cast<std::uint8_t>(e.kind));
        ev.a(e.a);
        ev.b(e.b);
        ev.behavior_a(e.a == kNoRobot ? 0 : behavior[e.a]);
        ev.behavior_b(e.b == kNoRobot ? 0 : behavior[e.b]);
        c.events().push_back(ev);
      }
      contact_writer.write(c);
    }
    for (std::uint16_t id : active_robots()) {
      const BodyState r = world.robot(id);
      msg::RobotState s;
      s.step(k);
      s.position(dds::to_msg(r.position));
      s.velocity(dds::to_msg(r.velocity));
      s.omega(static_cast<float>(r.omega));
      state_writers.at(id).write(s);
      last_states[id] = s;
    }
    answered.clear();
    step_published = last_send = Clock::now();
  }

  // A stalled step: its samples again to whoever has not answered (a lost
  // state, command or world sample is repaired this way; repeats are
  // ignored by everyone who already has them).
  void resend_step() {
    world_writer.write(last_world);
    for (std::uint16_t id : active_robots()) {
      if (!answered.count(id)) state_writers.at(id).write(last_states.at(id));
    }
    ++resent;
    last_send = Clock::now();
  }

  void take_commands() {
    msg::RobotCommand c;
    while (command_reader.take(c)) {
      const std::uint16_t id = c.robot_id();
      if (!world.has_robot(id)) {
        drop("unknown robot id", "robot " + std::to_string(id));
        continue;
      }
      if (c.step() < world.step_count()) {
        // A repeat of the robot's answer to a re-sent step is no fault.
        const auto last = last_answered.find(id);
        if (last == last_answered.end() || last->second != c.step()) {
          drop("command for a past step", "robot " + std::to_string(id) + " step " + std::to_string(c.step()));
        }
        continue;
      }
      if (c.step() > world.step_count()) {
        drop("command for a future step", "robot " + std::to_string(id) + " step " + std::to_string(c.step()));
        continue;
      }
      if (answered.count(id)) continue;  // a repeat after a re-sent state
      const CommandError err = world.set_command(id, dds::from_msg(c.force()), c.flags());
      if (err == CommandError::LostRobot) {
        drop("command from a lost robot", "robot " + std::to_string(id));
        continue;
      }
      if (err != CommandError::None) {
        // The robot is alive and answered this step, but its command is
        // refused: it applies no force now (it never moves a body).
        drop(to_string(err), "robot " + std::to_string(id));
      }
      behavior[id] = c.behavior() < static_cast<std::uint8_t>(Behavior::Count) ? c.behavior() : 0;
      answered.insert(id);
      last_answered[id] = c.step();
    }
  }

  bool all_matched() const {
    for (const auto& [id, w] : state_writers) {
      if (!world.is_lost(id) && w.matched() == 0) return false;
    }
    return true;
  }

  int run() {
    spdlog::info("physics for scenario '{}' on domain {} ({}), robot timeout {:.1f} s", scenario.name,
                 opts.common.domain, opts.common.transport, opts.robot_timeout_s);
    const auto timeout =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opts.robot_timeout_s));
    const auto resend = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opts.resend_s));
    const auto first_resend = std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(20));
    while (!run_over) {
      if (!waiter.wait(std::chrono::milliseconds(started ? 2 : 50))) break;
      msg::RunStatus st;
      while (status_reader.take(st)) run_over = run_over || is_terminal(static_cast<RunPhase>(st.phase()));
      msg::Fleet f;
      bool fleet_started = false;
      while (fleet_reader.take(f)) {
        for (const auto& m : f.members()) fleet[m.id()] = m;
        fleet_started = fleet_started || f.started();
      }
      if (!started) {
        if (fleet_started && start_requested == Clock::time_point{}) {
          add_new_members();
          start_requested = Clock::now();
        }
        // Step 0 goes out once every robot's state reader matched, so none
        // starts a step late; a robot that never matches is lost later.
        if (start_requested != Clock::time_point{} && (all_matched() || Clock::now() - start_requested > timeout)) {
          started = true;
          spdlog::info("lockstep starts with {} robots", active_robots().size());
          publish_step();
        }
        continue;
      }
      take_commands();
      const auto active = active_robots();
      bool complete = true;
      for (std::uint16_t id : active) complete = complete && answered.count(id);
      if (!complete && Clock::now() - step_published > timeout) {
        for (std::uint16_t id : active) {
          if (!answered.count(id)) {
            world.mark_lost(id);
            spdlog::warn("robot {} lost: no command for step {} within {:.1f} s", id, world.step_count(),
                         opts.robot_timeout_s);
          }
        }
        complete = true;
      }
      if (!complete) {
        // Step 0 follows discovery: a robot's reader may not know the
        // physics writer yet when the writer already knows it, so the first
        // step is repeated sooner.
        const auto interval = world.step_count() == 0 ? std::min(resend, first_resend) : resend;
        if (Clock::now() - last_send > interval) resend_step();
        continue;
      }
      world.step();
      add_new_members();  // robots that joined mid-run enter at a step boundary
      publish_step();
    }
    reporter.publish(dds::make_node_report("physics", kNoRobot, participant.traffic(), drops.total()));
    spdlog::info("stopped at step {} ({} samples dropped, {} stalled steps re-sent)", world.step_count(), drops.total(),
                 resent);
    return 0;
  }
};

PhysicsNode::PhysicsNode(const PhysicsNodeOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
PhysicsNode::~PhysicsNode() = default;
int PhysicsNode::run() { return impl_->run(); }
void PhysicsNode::stop() { impl_->waiter.stop(); }

}  // namespace rp::physics
