#include "rigorpush/controller/controller_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/hop_log.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/boundary.hpp"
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
    // The trace on disk up to now: if this process dies, its results so far
    // are not lost (rp_postmortem writes the summary from it).
    results.flush();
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
