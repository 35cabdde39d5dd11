#include "rigorpush/controller/controller_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/hop_log.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/results.hpp"
#include "rigorpush/controller/run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

namespace rp::controller {

using Clock = std::chrono::steady_clock;
using geom::Vec2;

namespace {
// ---- the one place this node converts samples <-> core types -------------
bool request_valid(const msg::GcRequest& r) {
  if (!std::isfinite(r.position().x()) || !std::isfinite(r.position().y())) return false;
  for (std::uint8_t t : r.target_types()) {
    if (t >= static_cast<std::uint8_t>(PointType::Count)) return false;
  }
  return r.visibility_target() < static_cast<std::uint8_t>(PointType::Count);
}

Request from_msg(const msg::GcRequest& r) {
  Request out;
  Query& q = out.query;
  q.robot_id = r.robot_id();
  q.step = r.step();
  q.queries = r.queries();
  q.position = dds::from_msg(r.position());
  for (std::uint8_t t : r.target_types()) q.targets.push_back(static_cast<PointType>(t));
  q.visibility_target = static_cast<PointType>(r.visibility_target());
  out.seq = r.seq();
  return out;
}

PlanResult from_msg(const msg::PlanReply& r) {
  PlanResult p{
      r.request_id(), r.ok(),   r.error().to_string(), r.planner().to_string(), {}, r.segments(), r.rotations(),
      r.length(),     r.cost(), r.planning_ms()};
  for (const auto& pose : r.poses()) p.poses.push_back(dds::from_msg(pose));
  return p;
}

WorldView from_msg(const msg::World& w) {
  WorldView v;
  v.step = w.step();
  v.object = {w.object_position().x(), w.object_position().y(), w.object_theta()};
  v.object_velocity = dds::from_msg(w.object_velocity());
  v.object_omega = w.object_omega();
  for (const auto& rk : w.robots()) {
    v.robots.push_back({rk.id(), dds::from_msg(rk.position()), rk.lost(), static_cast<Behavior>(rk.behavior())});
  }
  return v;
}

std::vector<ContactRecord> from_msg(const msg::Contacts& c) {
  std::vector<ContactRecord> out;
  for (const auto& e : c.events()) {
    out.push_back({static_cast<ContactKind>(e.kind()), static_cast<Behavior>(e.behavior_a()),
                   static_cast<Behavior>(e.behavior_b())});
  }
  return out;
}

NodeTraffic from_msg(const msg::NodeReport& r) {
  NodeTraffic t;
  t.node = r.node().to_string();
  t.robot_id = r.robot_id();
  for (const auto& tb : r.topics()) t.topics[tb.topic().to_string()] = {tb.samples(), tb.bytes()};
  t.dropped = r.dropped_samples();
  t.behavior_steps.assign(r.behavior_steps().begin(), r.behavior_steps().end());
  return t;
}

msg::GcReply to_msg(const Reply& rep) {
  const Answer& a = rep.answer;
  msg::GcReply m;
  m.step(rep.step);
  m.seq(rep.seq);
  m.status(static_cast<std::uint8_t>(a.status));
  m.specialty(a.specialty ? static_cast<std::uint8_t>(*a.specialty) : 0xFF);
  m.spawn(dds::to_msg(a.spawn));
  if (rep.registration) return m;
  m.task_index(a.task_index);
  m.task_type(static_cast<std::uint8_t>(a.task_type));
  m.subtask(static_cast<std::uint8_t>(a.subtask));
  m.rotation_dir(static_cast<std::int8_t>(a.rotation_dir));
  m.object_theta(static_cast<float>(a.object_theta));
  m.axis_angle(static_cast<float>(a.axis_angle));
  m.speed_scale(static_cast<float>(a.speed_scale));
  m.standby(a.standby);
  for (const auto& [type, p] : a.points) {
    if (m.targets().size() >= 8) break;
    msg::TargetPoint tp;
    tp.type(static_cast<std::uint8_t>(type));
    tp.point(dds::to_msg(p));
    m.targets().push_back(tp);
  }
  m.visible(a.visible);
  m.collision(a.collision);
  for (const Vec2& p : a.path) {
    if (m.path().size() >= 64) break;
    m.path().push_back(dds::to_msg(p));
  }
  return m;
}

msg::RunStatus to_msg(const StatusView& s) {
  msg::RunStatus st;
  st.phase(static_cast<std::uint8_t>(s.phase));
  st.step(s.step);
  st.task_index(s.task_index);
  st.task_count(s.task_count);
  st.task_type(static_cast<std::uint8_t>(s.task_type));
  st.progress(static_cast<float>(s.progress));
  st.reason(s.reason);
  return st;
}

msg::Fleet to_msg(const FleetView& f) {
  msg::Fleet out;
  out.revision(f.revision);
  out.started(f.started);
  for (const Member& m : f.members) {
    msg::FleetMember fm;
    fm.id(m.id);
    fm.specialty(static_cast<std::uint8_t>(*m.specialty));
    fm.spawn(dds::to_msg(m.spawn));
    out.members().push_back(fm);
  }
  return out;
}

scenario::Scenario load(const ControllerNodeOptions& o) {
  scenario::Scenario s = scenario::load_scenario(o.scenario_file);
  if (o.robots > 0) scenario::override_robot_count(s, o.robots);
  if (!o.planner.empty()) s.planner.algorithm = o.planner;
  if (o.max_steps > 0) s.controller.max_steps = o.max_steps;
  return s;
}

RunParams run_params(const ControllerNodeOptions& o) {
  RunParams p;
  p.seed = o.seed;
  p.plan_timeout_s = o.plan_timeout_s;
  p.register_timeout_s = o.register_timeout_s;
  p.physics_timeout_s = o.physics_timeout_s;
  return p;
}
}  // namespace

struct ControllerNode::Impl {
  ControllerNodeOptions opts;
  Run run;
  ResultsWriter results;
  dds::Participant participant;
  dds::Reader<msg::PlanReply> plan_reader;
  dds::Reader<msg::World> world_reader;
  dds::Reader<msg::Contacts> contact_reader;
  dds::Reader<msg::GcRequest> request_reader;
  dds::Reader<msg::NodeReport> report_reader;
  dds::Writer<msg::PlanRequest> plan_writer;
  dds::Writer<msg::Fleet> fleet_writer;
  dds::Writer<msg::RunStatus> status_writer;
  dds::PerRobotWriters<msg::GcReply> reply_writers;
  dds::Waiter waiter;
  HopLog& hops = HopLog::process("controller");
  Clock::time_point progress_at{};

  explicit Impl(const ControllerNodeOptions& o)
      : opts(o),
        run(load(o), run_params(o), Clock::now()),
        results(o.out_dir, o.robot_trace),
        participant(o.common.participant("rp_controller", true, dds::kControllerParticipantId)),
        plan_reader(participant, topics::kPlanReply, dds::Qos::Latched),
        world_reader(participant, topics::kWorld, dds::Qos::Lockstep),
        contact_reader(participant, topics::kContact, dds::Qos::Step),
        request_reader(participant, topics::kGcRequest, dds::Qos::LockstepKeyed, topics::kRobotPartitions),
        report_reader(participant, topics::kNodeReport, dds::Qos::Collect),
        plan_writer(participant, topics::kPlanRequest, dds::Qos::Latched),
        fleet_writer(participant, topics::kFleet, dds::Qos::Latched),
        status_writer(participant, topics::kRunStatus, dds::Qos::Latched),
        reply_writers(participant, topics::robot_gc_reply, dds::Qos::Lockstep, topics::kRobotGcReplyClass) {
    waiter.attach(plan_reader);
    waiter.attach(world_reader);
    waiter.attach(contact_reader);
    waiter.attach(request_reader);
    waiter.attach(report_reader);
    run.record_robots(results.robot_trace());
    // The reply writers of the robots the run expects, now: their discovery
    // then overlaps the robots' start instead of following each one's first
    // request (made then, a writer's first reply found no reader yet and a
    // registration waited a further discovery round). A robot that joins
    // later gets its writer at its first reply.
    for (int id = 1; id <= run.scenario().robots.count; ++id) reply_writers[static_cast<std::uint16_t>(id)];
  }


  // Sends what the run put out, in its order, and writes its trace rows.
  void flush() {
    for (const Outgoing& out : run.take_outbox()) {
      if (const auto* s = std::get_if<StatusView>(&out)) status_writer.write(to_msg(*s));
      if (const auto* f = std::get_if<FleetView>(&out)) fleet_writer.write(to_msg(*f));
      if (const auto* r = std::get_if<Reply>(&out)) reply_writers[r->robot_id].write(to_msg(*r));
      if (const auto* p = std::get_if<PlanRequestOut>(&out)) {
        const scenario::Scenario& s = run.scenario();
        plan_writer.write(dds::plan_request(p->request_id, s.name, s.planner.algorithm, p->start, p->goal,
                                            static_cast<std::uint32_t>(opts.seed), 0, p->buffer));
      }
    }
    for (const TraceRow& row : run.take_trace()) results.trace(row);
    for (const RobotRow& row : run.take_robot_rows()) results.robot(row);
  }

  void take_reports() {
    msg::NodeReport nr;
    while (report_reader.take(nr)) run.on_report(from_msg(nr));
  }

  void drain() {
    msg::PlanReply pr;
    while (plan_reader.take(pr)) run.on_plan(from_msg(pr));
    take_reports();
    msg::World w;
    while (world_reader.take(w)) {
      run.on_world(from_msg(w), Clock::now());
      hops.record(Hop::ControllerWorld, w.step());
      flush();  // each step's replies go out before the next world is applied
    }
    msg::Contacts c;
    while (contact_reader.take(c)) run.on_contacts(from_msg(c));
    msg::GcRequest q;
    dds::fdds::SampleInfo info;
    while (request_reader.take(q, info)) {
      if (const auto why = refused_sender(participant.sender(info, q.robot_id()))) {
        run.drop(std::string("gc_request ") + why, "robot " + std::to_string(q.robot_id()));
        continue;
      }
      if (!request_valid(q)) {
        run.drop("malformed gc_request", "robot " + std::to_string(q.robot_id()));
        continue;
      }
      run.on_request(from_msg(q));
      flush();
    }
  }

  void write_results() {
    results.flush();
    results.write(run.summary(participant.traffic().snapshot()), run.scenario(), run.plan_poses(), run.samples());
  }

  // DIR/progress.txt, the line run_experiment.sh shows, twice a second; a
  // rename, so the launcher never reads half a line.
  void write_progress(Clock::time_point now) {
    if (now - progress_at < std::chrono::milliseconds(500)) return;
    progress_at = now;
    const auto p = run.progress(now);
    if (!p) return;
    const std::filesystem::path file = std::filesystem::path(opts.out_dir) / "progress.txt";
    const std::filesystem::path tmp = file.string() + ".tmp";
    std::ofstream(tmp) << progress_line(*p) << '\n';
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
  }

  int run_node() {
    const scenario::Scenario& s = run.scenario();
    spdlog::info("controller for '{}' with {} robots (seed {}) on domain {} ({}), results in {}", s.name,
                 s.robots.count, opts.seed, opts.common.domain, opts.common.transport, opts.out_dir);
    run.begin(Clock::now());
    flush();
    while (!run.over()) {
      if (!waiter.wait(std::chrono::milliseconds(20))) {
        run.interrupt();
        flush();
        break;
      }
      drain();
      run.tick(Clock::now());
      flush();
      write_progress(Clock::now());
    }
    run.end(Clock::now());
    // The results first, so nothing is lost if the teardown goes wrong (with
    // 48 participants leaving at once Fast DDS 2.9's discovery has aborted
    // on an internal assertion); rewritten below with the traffic reports.
    write_results();
    // The other nodes stop on the terminal status and report their traffic.
    const auto wait_from = Clock::now();
    while (!run.all_reports_in() &&
           std::chrono::duration<double>(Clock::now() - wait_from).count() < opts.report_timeout_s) {
      if (waiter.stopped()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      } else {
        waiter.wait(std::chrono::milliseconds(50));
      }
      take_reports();
    }
    write_results();
    return run.phase() == RunPhase::Completed ? 0 : 1;
  }
};

ControllerNode::ControllerNode(const ControllerNodeOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
ControllerNode::~ControllerNode() = default;
int ControllerNode::run() { return impl_->run_node(); }
void ControllerNode::stop() { impl_->waiter.stop(); }

}  // namespace rp::controller
