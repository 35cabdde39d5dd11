#include "rigorpush/physics/physics_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_report.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/hop_log.hpp"
#include "rigorpush/common/noise.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/physics/lockstep_barrier.hpp"
#include "rigorpush/physics/physics_world.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <map>

namespace rp::physics {

using Clock = std::chrono::steady_clock;

// The IDL's bound on a step's contact events (a crowd of 1000 robots begins
// far fewer contacts than that in one step).
constexpr std::size_t kMaxContactsPerStep = 4096;

// The physics server's participant and endpoints: made again, whole, on a
// rejoin (before the lockstep starts).
struct Link {
  Link(const PhysicsNodeOptions& o, int expected)
      : participant(o.common.participant("rp_physics", true, dds::kPhysicsParticipantId)),
        fleet_reader(participant, topics::kFleet, dds::Qos::Latched),
        status_reader(participant, topics::kRunStatus, dds::Qos::Latched),
        command_reader(participant, topics::kRobotCommand, dds::Qos::LockstepKeyed, topics::kRobotPartitions),
        world_writer(participant, topics::kWorld, dds::Qos::Lockstep),
        contact_writer(participant, topics::kContact, dds::Qos::Step),
        state_writers(participant, topics::robot_state, dds::Qos::Lockstep, topics::kRobotStateClass),
        reporter(participant) {
    // The state writers of the robots the run expects, now, so that their
    // discovery overlaps the robots' start rather than following the deal
    // (where every one of them then waited a discovery round before step 0).
    for (int id = 1; id <= expected; ++id) state_writers[static_cast<std::uint16_t>(id)];
  }
  /// Matched both ways with the controller.
  bool linked() const { return fleet_reader.matched() >= 1 && status_reader.matched() >= 1 && world_writer.matched() >= 1; }

  dds::Participant participant;
  dds::Reader<msg::Fleet> fleet_reader;
  dds::Reader<msg::RunStatus> status_reader;
  dds::Reader<msg::RobotCommand> command_reader;
  dds::Writer<msg::World> world_writer;
  dds::Writer<msg::Contacts> contact_writer;
  dds::PerRobotWriters<msg::RobotState> state_writers;
  dds::NodeReporter reporter;
};

struct PhysicsNode::Impl {
  PhysicsNodeOptions opts;
  scenario::Scenario scenario;
  PhysicsWorld world;
  noise::Camera camera;  // what each robot is told of where it is
  int expected;  // robots the run expects
  std::unique_ptr<Link> link;
  dds::Waiter waiter;  // after link: it detaches from the readers before they go
  JoinKeeper keeper;
  DropCounter drops;

  LockstepBarrier barrier;
  StartGate gate;
  bool fleet_dealt = false;  // the controller dealt the team: the lockstep may start
  bool started = false;
  bool run_over = false;
  PeerWatch watch;
  std::string leave_reason;  ///< why physics gave up on its run, if it did
  std::map<std::uint16_t, msg::FleetMember> fleet;  // latest fleet
  std::map<std::uint16_t, std::uint8_t> behavior;   // per robot: behaviour of its last command
  msg::World last_world;                            // the step's samples, kept to re-send
  std::map<std::uint16_t, msg::RobotState> last_states;
  HopLog& hops = HopLog::process("physics");

  explicit Impl(const PhysicsNodeOptions& o)
      : opts(o),
        scenario(scenario::load_scenario(o.scenario_file)),
        world(scenario, PhysicsWorldDef::from_scenario(scenario, o.seed)),
        camera(noise::Camera::of(scenario, o.seed)),
        expected(o.robots > 0 ? o.robots : scenario.robots.count),
        link(std::make_unique<Link>(o, expected)),
        keeper(o.common.join_watch(), Clock::now()),
        barrier(LockstepParams{o.robot_timeout_s, o.resend_s, LockstepParams{}.first_resend_s, o.start_timeout_s}),
        gate(o.start_timeout_s),
        watch("controller", "domain " + std::to_string(o.common.domain), o.common.peer_watch(),
              std::chrono::steady_clock::now()) {
    attach_link();
  }

  void attach_link() {
    waiter.attach(link->fleet_reader);
    waiter.attach(link->status_reader);
    waiter.attach(link->command_reader);
  }

  // Until the controller is linked: a wedged secure pair is started afresh.
  void keep_link() {
    keeper.step(link->linked(), Clock::now(), [this] {
      dds::remake_link(waiter, link, opts, expected);
      attach_link();
    }, [this] {
      return "fleet, status: " + std::to_string(link->fleet_reader.matched()) + ", " +
             std::to_string(link->status_reader.matched()) + " writers, world: " +
             std::to_string(link->world_writer.matched()) + " readers";
    });
  }

  void drop(const std::string& reason, const std::string& detail) { drop_sample(drops, reason, detail); }


  // Adds bodies for fleet members the world does not have yet.
  void add_new_members() {
    for (const auto& [id, m] : fleet) {
      if (world.has_robot(id)) continue;
      world.add_robot(id, dds::from_msg(m.spawn()));
      barrier.join(id);  // enters at this step boundary
      link->state_writers[id];
      behavior[id] = static_cast<std::uint8_t>(Behavior::Waiting);
      spdlog::info("robot {} added at ({:.1f}, {:.1f}) at step {}", id, m.spawn().x(), m.spawn().y(),
                   world.step_count());
    }
  }

  // The one place this boundary turns world state into samples.
  void publish_step() {
    const std::uint32_t k = world.step_count();
    hops.record(Hop::PhysicsPublish, k);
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
    link->world_writer.write(w);
    last_world = w;
    if (!world.contacts().empty()) {
      msg::Contacts c;
      c.step(k);
      for (const Contact& e : world.contacts()) {
        if (c.events().size() >= kMaxContactsPerStep) break;
        msg::ContactEvent ev;
        ev.kind(static_cast<std::uint8_t>(e.kind));
        ev.a(e.a);
        ev.b(e.b);
        ev.behavior_a(e.a == kNoRobot ? 0 : behavior[e.a]);
        ev.behavior_b(e.b == kNoRobot ? 0 : behavior[e.b]);
        c.events().push_back(ev);
      }
      link->contact_writer.write(c);
    }
    barrier.begin_step(k, Clock::now());
    for (std::uint16_t id : barrier.active()) {
      const BodyState r = world.robot(id);
      msg::RobotState s;
      s.step(k);
      // A robot knows where it is from the overhead camera; World keeps
      // the truth (the controller draws the same camera error itself).
      s.position(dds::to_msg(camera.robot(k, id, r.position)));
      s.velocity(dds::to_msg(r.velocity));
      s.omega(static_cast<float>(r.omega));
      link->state_writers[id].write(s);
      last_states[id] = s;
    }
  }

  // A stalled step: its samples again to whoever has not answered (a lost
  // state, command or world sample is repaired this way; repeats are
  // ignored by everyone who already has them).
  void resend_step(const std::vector<std::uint16_t>& silent) {
    link->world_writer.write(last_world);
    for (std::uint16_t id : silent) link->state_writers[id].write(last_states.at(id));
  }

  void take_commands() {
    using V = LockstepBarrier::Verdict;
    msg::RobotCommand c;
    dds::fdds::SampleInfo info;
    while (link->command_reader.take(c, info)) {
      const std::uint16_t id = c.robot_id();
      const std::string who = "robot " + std::to_string(id);
      if (const auto why = refused_sender(link->participant.sender(info, id))) {
        drop(std::string("command ") + why, who);
        continue;
      }
      switch (barrier.offer(id, c.step())) {
        case V::Unknown:
          drop("unknown robot id", who);
          continue;
        case V::Past:
          drop("command for a past step", who + " step " + std::to_string(c.step()));
          continue;
        case V::Future:
          drop("command for a future step", who + " step " + std::to_string(c.step()));
          continue;
        case V::Lost:
          drop("command from a lost robot", who);
          continue;
        case V::Repeat:
          continue;
        case V::Answer:
          break;
      }
      const CommandError err = world.set_command(id, dds::from_msg(c.force()), c.flags());
      if (err != CommandError::None) {
        // The robot is alive and answered this step, but its command is
        // refused: it applies no force now (it never moves a body).
        drop(to_string(err), who);
      }
      behavior[id] = c.behavior() < static_cast<std::uint8_t>(Behavior::Count) ? c.behavior() : 0;
    }
  }

  // Every robot's state reader matched, and as many command writers as
  // robots: a command from a writer not yet matched is never taken, and a
  // 192-robot run over UDP lost robots at step 0 for their discovery alone.
  bool all_matched() const {
    int robots = 0;
    for (std::uint16_t id : world.robot_ids()) {
      if (world.is_lost(id)) continue;
      if (link->state_writers.at(id).matched() == 0) return false;
      ++robots;
    }
    return link->command_reader.matched() >= robots;
  }

  // Before step 0: the fleet dealt, its bodies added, every robot matched both ways.
  void try_start() {
    if (!fleet_dealt) return;
    if (!gate.requested()) {
      add_new_members();
      gate.request(Clock::now());
    }
    if (gate.open(all_matched(), Clock::now())) {
      started = true;
      spdlog::info("lockstep starts with {} robots", barrier.active().size());
      publish_step();
    }
  }

  void lockstep() {
    take_commands();
    const LockstepBarrier::Decision d = barrier.poll(Clock::now());
    switch (d.kind) {
      case LockstepBarrier::Decision::Kind::Wait:
        return;
      case LockstepBarrier::Decision::Kind::Resend:
        resend_step(d.silent);
        return;
      case LockstepBarrier::Decision::Kind::Step:
        break;
    }
    for (std::uint16_t id : d.lost) {
      world.mark_lost(id);
      spdlog::warn("robot {} lost: no command for step {} within {:.1f} s", id, world.step_count(), d.timeout_s);
    }
    hops.record(Hop::PhysicsCommands, world.step_count());
    world.step();
    add_new_members();  // robots that joined mid-run enter at a step boundary
    publish_step();
  }

  void take_control() {
    msg::RunStatus st;
    while (link->status_reader.take(st)) run_over = run_over || is_terminal(static_cast<RunPhase>(st.phase()));
    // The controller is the run_status writer: no match, no run.
    const auto now = std::chrono::steady_clock::now();
    watch.observe(link->status_reader.matched() > 0, now);
    if (auto why = watch.give_up(now); why && !run_over) {
      leave_reason = *why;
      run_over = true;
    }
    msg::Fleet f;
    while (link->fleet_reader.take(f)) {
      for (const auto& m : f.members()) fleet[m.id()] = m;
      fleet_dealt = fleet_dealt || f.started();
    }
  }

  int run() {
    spdlog::info("physics for scenario '{}' on domain {} ({}), robot timeout {:.1f} s", scenario.name,
                 opts.common.domain, opts.common.transport, opts.robot_timeout_s);
    while (!run_over) {
      if (!waiter.wait(std::chrono::milliseconds(started ? 2 : 50))) break;
      take_control();
      if (started) {
        lockstep();
      } else {
        keep_link();
        try_start();
      }
    }
    link->reporter.publish(dds::make_node_report("physics", kNoRobot, link->participant.traffic(), drops.total()));
    spdlog::info("stopped at step {} ({} samples dropped, {} stalled steps re-sent)", world.step_count(), drops.total(),
                 barrier.resends());
    if (!leave_reason.empty() && !waiter.stopped()) {
      spdlog::error("physics leaves: {}", leave_reason);
      return 3;
    }
    return 0;
  }
};

PhysicsNode::PhysicsNode(const PhysicsNodeOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
PhysicsNode::~PhysicsNode() = default;
int PhysicsNode::run() { return impl_->run(); }
void PhysicsNode::stop() { impl_->waiter.stop(); }

}  // namespace rp::physics
