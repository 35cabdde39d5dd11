#include "rigorpush/planner/planner_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_report.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/peer_watch.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/planner/boundary.hpp"
#include "rigorpush/planner/planner.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <optional>

namespace rp::planner {

// The planner's participant and endpoints: made again, whole, on a rejoin.
struct Link {
  explicit Link(const PlannerNodeOptions& o)
      : participant(o.common.participant("rp_planner", true, dds::kPlannerParticipantId)),
        requests(participant, topics::kPlanRequest, dds::Qos::Latched),
        status(participant, topics::kRunStatus, dds::Qos::Latched),
        replies(participant, topics::kPlanReply, dds::Qos::Latched),
        reporter(participant) {}
  /// Matched both ways with the controller.
  bool linked() const { return requests.matched() >= 1 && status.matched() >= 1 && replies.matched() >= 1; }

  dds::Participant participant;
  dds::Reader<msg::PlanRequest> requests;
  dds::Reader<msg::RunStatus> status;
  dds::Writer<msg::PlanReply> replies;
  dds::NodeReporter reporter;
};

struct PlannerNode::Impl {
  PlannerNodeOptions opts;
  scenario::Scenario scenario;
  std::unique_ptr<Link> link;
  dds::Waiter waiter;  // after link: it detaches from the readers before they go
  JoinKeeper keeper;
  std::optional<PeerWatch> watch;  // with --peer-timeout: a planner of one run
  std::string leave_reason;
  std::map<std::uint32_t, msg::PlanReply> answered;

  explicit Impl(const PlannerNodeOptions& o)
      : opts(o),
        scenario(scenario::load_scenario(o.scenario_file)),
        link(std::make_unique<Link>(o)),
        keeper(o.common.join_watch(), std::chrono::steady_clock::now()) {
    if (o.common.peer_timeout_s > 0) {
      watch.emplace("controller", "domain " + std::to_string(o.common.domain), o.common.peer_watch(),
                    std::chrono::steady_clock::now());
    }
    attach_link();
  }

  void attach_link() {
    waiter.attach(link->requests);
    waiter.attach(link->status);
  }

  // Until the controller is linked: a wedged secure pair is started afresh.
  void keep_link() {
    keeper.step(link->linked(), std::chrono::steady_clock::now(), [this] {
      dds::remake_link(waiter, link, opts);
      attach_link();
    }, [this] {
      return "requests: " + std::to_string(link->requests.matched()) + " writers, status: " +
             std::to_string(link->status.matched()) + ", replies: " + std::to_string(link->replies.matched()) +
             " readers";
    });
  }

  // Over on the run's terminal status, or, with --peer-timeout, when the
  // controller (the status writer) never came or left: a planner restarted
  // after its run ended, or whose controller died, would otherwise serve
  // nobody for ever. Without it the planner is a service (rp_plan_request).
  bool watch_run() {
    bool over = false;
    msg::RunStatus st;
    while (link->status.take(st)) over = over || is_terminal(static_cast<RunPhase>(st.phase()));
    if (!watch) return over;
    const auto now = std::chrono::steady_clock::now();
    watch->observe(link->status.matched() > 0, now);
    if (auto why = watch->give_up(now); why && !over) {
      leave_reason = *why;
      over = true;
    }
    return over;
  }

  int run() {
    spdlog::info("serving plans for scenario '{}' on domain {} ({})", scenario.name, opts.common.domain,
                 opts.common.transport);
    bool run_over = false;
    while (!run_over && waiter.wait(std::chrono::milliseconds(200))) {
      keep_link();
      run_over = watch_run();
      msg::PlanRequest q;
      while (link->requests.take(q)) {
        auto it = answered.find(q.request_id());
        if (it == answered.end()) {
          const PlanResult r = answer(scenario, q, opts.budget_ms, opts.ompl_budget_ms);
          if (r.ok) {
            spdlog::info("request {}: {} segments, {} rotations, length {:.1f}, cost {:.1f}, {:.1f} ms", q.request_id(),
                         r.segments, r.rotations, r.length, r.cost, r.planning_ms);
          } else {
            spdlog::warn("request {}: {}", q.request_id(), r.error);
          }
          it = answered.emplace(q.request_id(), to_reply(q.request_id(), r)).first;
        }
        link->replies.write(it->second);  // a retried request gets the same answer again
      }
    }
    // Nothing a planner receives is dropped: a bad request gets an error reply.
    link->reporter.publish(dds::make_node_report("planner", kNoRobot, link->participant.traffic(), 0));
    spdlog::info("stopped");
    if (!leave_reason.empty() && !waiter.stopped()) {
      spdlog::error("planner leaves: {}", leave_reason);
      return 3;
    }
    return 0;
  }
};

PlannerNode::PlannerNode(const PlannerNodeOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
PlannerNode::~PlannerNode() = default;
int PlannerNode::run() { return impl_->run(); }
void PlannerNode::stop() { impl_->waiter.stop(); }

}  // namespace rp::planner
