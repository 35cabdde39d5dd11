#include "rigorpush/robot/robot_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_report.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/hop_log.hpp"
#include "rigorpush/common/join_watch.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/pose_filter.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/robot/boundary.hpp"
#include "rigorpush/robot/lockstep_follower.hpp"
#include "rigorpush/robot/robot_brain.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <thread>

namespace rp::robot {

using Clock = std::chrono::steady_clock;

namespace {
dds::ParticipantOptions robot_participant(const RobotNodeOptions& o) {
  dds::ParticipantOptions p = o.common.participant("rp_robot_" + std::to_string(o.id), false);
  p.participant_id = dds::participant_id_for(o.common.domain, o.id);
  p.robot = true;
  return p;
}

}  // namespace

// The robot's participant and endpoints: made again, whole, on a rejoin.
struct Link {
  explicit Link(const RobotNodeOptions& o)
      : id(static_cast<std::uint16_t>(o.id)),
        participant(robot_participant(o)),
        state_reader(participant, topics::robot_state(id), dds::Qos::Lockstep),
        reply_reader(participant, topics::robot_gc_reply(id), dds::Qos::Lockstep),
        status_reader(participant, topics::kRunStatus, dds::Qos::Latched),
        // In the robot's own partition: the one its permissions let it write
        // in, and the one the physics server and controller take its word from.
        request_writer(participant, topics::kGcRequest, dds::Qos::LockstepKeyed, "", robot_partition(id)),
        command_writer(participant, topics::kRobotCommand, dds::Qos::LockstepKeyed, "", robot_partition(id)),
        reporter(participant) {}

  /// Matched with the peers that exist before the robot registers: the
  /// controller (and `readers` readers of the requests in all) and the
  /// physics server. Not its state and reply writers: for a robot that joins
  /// a run, those are made only once it registered.
  bool linked(int readers) const {
    return request_writer.matched() >= readers && command_writer.matched() >= 1 && status_reader.matched() >= 1;
  }

  std::uint16_t id;
  dds::Participant participant;
  dds::Reader<msg::RobotState> state_reader;
  dds::Reader<msg::GcReply> reply_reader;
  dds::Reader<msg::RunStatus> status_reader;
  dds::Writer<msg::GcRequest> request_writer;
  dds::Writer<msg::RobotCommand> command_writer;
  dds::NodeReporter reporter;
};

struct RobotNode::Impl {
  RobotNodeOptions opts;
  std::uint16_t id;
  scenario::Scenario scenario;
  std::optional<PoseFilter> self_filter;  // where the camera's noise calls for one
  std::unique_ptr<Link> link;
  dds::Waiter waiter;  // after link: it detaches from the readers before they go
  DropCounter drops;
  std::optional<RobotBrain> brain;
  LockstepFollower lockstep;
  bool run_over = false;
  PeerWatch watch;
  std::string leave_reason;  ///< why the robot gave up on its run, if it did
  std::optional<msg::RobotCommand> last_command;
  Clock::time_point last_step_at = Clock::now();  // a new step, or the last probe
  HopLog& hops = HopLog::process("robot_" + std::to_string(opts.id));
  std::vector<std::uint32_t> behavior_steps = std::vector<std::uint32_t>(static_cast<std::size_t>(Behavior::Count), 0);

  explicit Impl(const RobotNodeOptions& o)
      : opts(o),
        id(static_cast<std::uint16_t>(o.id)),
        scenario(scenario::load_scenario(o.scenario_file)),
        self_filter(camera_filter(scenario)),
        link(std::make_unique<Link>(o)),
        lockstep(o.reply_timeout_s),
        watch("controller", "domain " + std::to_string(o.common.domain), o.common.peer_watch(), Clock::now()) {
    attach_link();
  }

  void attach_link() {
    waiter.attach(link->state_reader);
    waiter.attach(link->reply_reader);
    waiter.attach(link->status_reader);
  }

  // A new participant, new GUID: its authentication and matching start afresh.
  void rejoin() {
    dds::remake_link(waiter, link, opts);
    attach_link();
  }

  void drop(const std::string& reason, const std::string& detail) { drop_sample(drops, reason, detail); }

  void poll_status() {
    msg::RunStatus st;
    while (link->status_reader.take(st)) {
      if (is_terminal(static_cast<RunPhase>(st.phase()))) run_over = true;
    }
    // The controller is the run_status writer: no match, no run.
    const auto now = Clock::now();
    watch.observe(link->status_reader.matched() > 0, now);
    if (auto why = watch.give_up(now); why && !run_over) {
      leave_reason = *why;
      run_over = true;
    }
  }

  // Sends a request and waits for its reply (resending if unanswered).
  std::optional<msg::GcReply> ask(std::uint32_t step, const Needs& n, const geom::Vec2& pos) {
    const msg::GcRequest q = to_request(id, step, lockstep.send(Clock::now()), n, pos);
    link->request_writer.write(q);
    while (!run_over) {
      if (!waiter.wait(std::chrono::milliseconds(100))) return std::nullopt;
      msg::GcReply r;
      while (link->reply_reader.take(r)) {
        if (lockstep.answers(r.seq())) return r;
      }
      poll_status();
      if (lockstep.resend_due(Clock::now())) link->request_writer.write(q);
    }
    return std::nullopt;
  }

  // Every endpoint matched before the first request: a request written
  // before a reader matched reaches nobody (it is re-sent, but a recorder
  // would miss it), and a wedged secure participant is made again (JoinWatch).
  void await_link() {
    const JoinWatchParams p = opts.common.join_watch();
    const auto begun = Clock::now();
    JoinKeeper keeper(p, begun);
    const auto detail = [this] {
      return fmt::format("requests: {} readers, commands: {}; state, replies, status: {}, {}, {} writers",
                         link->request_writer.matched(), link->command_writer.matched(), link->state_reader.matched(),
                         link->reply_reader.matched(), link->status_reader.matched());
    };
    // The peer bounds hold here too: a controller that was seen and left
    // ends the wait after its idle bound, not the whole join bound.
    while (!waiter.stopped() && !run_over &&
           keeper.step(link->linked(opts.expect_readers), Clock::now(), [this] { rejoin(); }, detail)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      poll_status();
    }
    const double s = std::chrono::duration<double>(Clock::now() - begun).count();
    if (link->linked(opts.expect_readers)) {
      spdlog::info("linked to its peers after {:.2f} s", s);
    } else {
      spdlog::warn("not linked to its peers after {:.2f} s ({})", s, detail());
    }
  }

  bool register_with_controller() {
    await_link();
    Needs n;
    n.queries = query::kRegister;
    while (!run_over && !waiter.stopped()) {
      auto r = ask(kNoStep, n, geom::Vec2{0, 0});
      if (!r) return false;
      if (r->status() == static_cast<std::uint8_t>(ReplyStatus::RunOver)) {
        leave_reason = "the run on domain " + std::to_string(opts.common.domain) + " is over; nothing to join";
        return false;
      }
      if (r->status() == static_cast<std::uint8_t>(ReplyStatus::Lost)) {
        leave_as_lost();
        return false;
      }
      if (r->status() == static_cast<std::uint8_t>(ReplyStatus::FleetFull)) {
        leave_reason = "the run on domain " + std::to_string(opts.common.domain) + " already has " +
                       std::to_string(scenario::kMaxRobots) + " robots, the most a run takes; not joined";
        return false;
      }
      if (r->status() == static_cast<std::uint8_t>(ReplyStatus::Ok) && r->specialty() < 3) {
        brain.emplace(static_cast<Specialty>(r->specialty()), RobotParams::from_scenario(scenario));
        spdlog::info("registered as {} (spawn {:.1f}, {:.1f})", to_string(brain->specialty()), r->spawn().x(),
                     r->spawn().y());
        return true;
      }
      // Registered but the team is not dealt yet: ask again shortly.
      waiter.wait(std::chrono::milliseconds(100));
      poll_status();
    }
    return false;
  }

  void leave_as_lost() {
    leave_reason = "the run declared robot " + std::to_string(id) +
                   " lost (no command from it within the physics server's lost-robot timeout) and went on without it";
    run_over = true;
  }

  // Registering again is idempotent for a member: the answer is Ok while
  // the robot is in the run, Lost once the run has gone on without it.
  void probe_if_silent() {
    const auto now = Clock::now();
    if (now - last_step_at < std::chrono::duration<double>(opts.probe_after_s)) return;
    last_step_at = now;
    Needs n;
    n.queries = query::kRegister;
    const auto r = ask(kNoStep, n, geom::Vec2{0, 0});
    if (r && r->status() == static_cast<std::uint8_t>(ReplyStatus::Lost)) leave_as_lost();
  }

  void on_state(const msg::RobotState& s) {
    switch (lockstep.on_state(s.step())) {
      case LockstepFollower::State::Repeat:
        // Physics re-sent a stalled step: our command may have been lost.
        if (last_command) link->command_writer.write(*last_command);
        return;
      case LockstepFollower::State::Old:
        drop("state for an old step", "step " + std::to_string(s.step()));
        return;
      case LockstepFollower::State::New:
        last_step_at = Clock::now();
        hops.record(Hop::RobotState, s.step());
        break;
    }
    // The camera's position of us, filtered against our own velocity as the
    // controller filters M (pose_filter.hpp); exact cameras pass through.
    const geom::Vec2 seen = dds::from_msg(s.position()), velocity = dds::from_msg(s.velocity());
    const SelfState self{s.step(), self_filter ? self_filter->update(seen, velocity) : seen, velocity};
    ControllerInfo info;
    Needs needs = brain->initial_needs();
    std::optional<Decision> decision;
    for (int round = 0; round < 4 && !run_over; ++round) {
      if (round == 0) hops.record(Hop::RobotRequest, s.step());
      auto r = ask(s.step(), needs, self.position);
      if (!r) return;
      if (r->status() == static_cast<std::uint8_t>(ReplyStatus::RunOver)) {
        run_over = true;
        return;
      }
      if (r->status() == static_cast<std::uint8_t>(ReplyStatus::Lost)) {
        leave_as_lost();
        return;
      }
      merge_reply(*r, needs, info);
      auto out = brain->decide(self, info);
      if (auto* d = std::get_if<Decision>(&out)) {
        hops.record(Hop::RobotReply, s.step());
        decision = *d;
        break;
      }
      needs = std::get<Needs>(out);
    }
    if (!decision) decision = Decision{};  // no answer settled: stand still this step
    msg::RobotCommand c;
    c.robot_id(id);
    c.step(s.step());
    c.force(dds::to_msg(decision->force));
    c.flags(decision->flags);
    c.behavior(static_cast<std::uint8_t>(decision->behavior));
    link->command_writer.write(c);
    hops.record(Hop::RobotCommand, s.step());
    last_command = c;
    behavior_steps[static_cast<std::size_t>(decision->behavior)] += 1;
  }

  int run() {
    spdlog::info("robot {} on domain {} ({})", id, opts.common.domain, opts.common.transport);
    if (register_with_controller()) {
      while (!run_over && waiter.wait(std::chrono::milliseconds(100))) {
        poll_status();
        msg::RobotState s;
        while (!run_over && link->state_reader.take(s)) on_state(s);
        if (!run_over) probe_if_silent();
      }
    }
    link->reporter.publish(dds::make_node_report("robot", id, link->participant.traffic(), drops.total(), behavior_steps));
    spdlog::info("stopped after step {}", lockstep.step().value_or(0));
    if (!leave_reason.empty() && !waiter.stopped()) {
      spdlog::error("robot {} leaves: {}", id, leave_reason);
      return 3;
    }
    return 0;
  }
};

RobotNode::RobotNode(const RobotNodeOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
RobotNode::~RobotNode() = default;
int RobotNode::run() { return impl_->run(); }
void RobotNode::stop() { impl_->waiter.stop(); }

}  // namespace rp::robot
