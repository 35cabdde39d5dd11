#include "rigorpush/controller/controller_node.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_report.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/metrics.hpp"
#include "rigorpush/controller/navigation.hpp"
#include "rigorpush/controller/path_monitor.hpp"
#include "rigorpush/controller/report.hpp"
#include "rigorpush/controller/target_provider.hpp"
#include "rigorpush/controller/task_list.hpp"
#include "rigorpush/controller/traffic_model.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

namespace rp::controller {

using Clock = std::chrono::steady_clock;
using geom::Vec2;
using json = nlohmann::json;

namespace {
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---- the one place this node converts samples <-> core types -------------
Query to_query(const msg::GcRequest& r) {
  Query q;
  q.robot_id = r.robot_id();
  q.step = r.step();
  q.queries = r.queries();
  q.position = dds::from_msg(r.position());
  for (std::uint8_t t : r.target_types()) q.targets.push_back(static_cast<PointType>(t));
  q.visibility_target = static_cast<PointType>(r.visibility_target());
  return q;
}

bool query_valid(const msg::GcRequest& r) {
  if (!std::isfinite(r.position().x()) || !std::isfinite(r.position().y())) return false;
  for (std::uint8_t t : r.target_types()) {
    if (t >= static_cast<std::uint8_t>(PointType::Count)) return false;
  }
  return r.visibility_target() < static_cast<std::uint8_t>(PointType::Count);
}

msg::GcReply to_reply(const msg::GcRequest& r, const Answer& a) {
  msg::GcReply m;
  m.step(r.step());
  m.seq(r.seq());
  m.status(static_cast<std::uint8_t>(a.status));
  m.specialty(a.specialty ? static_cast<std::uint8_t>(*a.specialty) : 0xFF);
  m.spawn(dds::to_msg(a.spawn));
  m.task_index(a.task_index);
  m.task_type(static_cast<std::uint8_t>(a.task_type));
  m.subtask(static_cast<std::uint8_t>(a.subtask));
  m.rotation_dir(static_cast<std::int8_t>(a.rotation_dir));
  m.object_theta(static_cast<float>(a.object_theta));
  m.axis_angle(static_cast<float>(a.axis_angle));
  m.speed_scale(static_cast<float>(a.speed_scale));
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
}  // namespace

struct ControllerNode::Impl {
  ControllerNodeOptions opts;
  scenario::Scenario scenario;
  dds::Participant participant;
  dds::Reader<msg::PlanReply> plan_reader;
  dds::Reader<msg::World> world_reader;
  dds::Reader<msg::Contacts> contact_reader;
  dds::Reader<msg::GcRequest> request_reader;
  dds::Reader<msg::NodeReport> report_reader;
  dds::Writer<msg::PlanRequest> plan_writer;
  dds::Writer<msg::Fleet> fleet_writer;
  dds::Writer<msg::RunStatus> status_writer;
  std::map<std::uint16_t, dds::Writer<msg::GcReply>> reply_writers;
  dds::Waiter waiter;
  DropCounter drops;

  Fleet fleet;
  Navigator navigator;
  std::optional<PathMonitor> monitor;
  std::optional<TargetProvider> provider;
  RunMetrics metrics;
  std::optional<msg::PlanReply> plan;

  RunPhase phase = RunPhase::Planning;
  std::string failure;
  bool interrupted = false;
  Clock::time_point launched = Clock::now();
  Clock::time_point started_at{};
  Clock::time_point last_world_at{};  // when the physics server was last heard
  Clock::time_point plan_sent{};
  double discovery_s = 0.0;
  double wall_s = 0.0;
  std::optional<std::uint32_t> applied_step;  // last world applied
  std::uint32_t taxi_steps = 0;
  std::uint32_t final_step = 0;
  geom::Pose object_pose{};
  geom::Polygon object_poly;
  RobotPositions positions;
  std::map<std::uint16_t, msg::GcRequest> pending;  // requests for a step not applied yet
  std::vector<std::uint16_t> lost_robots;
  std::map<std::uint16_t, std::uint32_t> joined_step;  // robots that joined a running experiment
  std::map<std::string, msg::NodeReport> reports;      // "physics", "planner", "robot_7"
  std::ofstream trace;
  std::ofstream robot_trace;
  ThesisTrafficModel thesis_model;
  std::vector<TraceSample> samples;  // for the plots
  std::vector<geom::Pose> plan_poses;

  explicit Impl(const ControllerNodeOptions& o)
      : opts(o),
        scenario(load(o)),
        participant(o.common.participant("rp_controller", true)),
        plan_reader(participant, topics::kPlanReply, dds::Qos::Latched),
        world_reader(participant, topics::kWorld, dds::Qos::Lockstep),
        contact_reader(participant, topics::kContact, dds::Qos::Step),
        request_reader(participant, topics::kGcRequest, dds::Qos::LockstepKeyed),
        report_reader(participant, topics::kNodeReport, dds::Qos::Collect),
        plan_writer(participant, topics::kPlanRequest, dds::Qos::Latched),
        fleet_writer(participant, topics::kFleet, dds::Qos::Latched),
        status_writer(participant, topics::kRunStatus, dds::Qos::Latched),
        fleet(scenario),
        navigator(scenario.obstacles, nav_params(scenario)) {
    waiter.attach(plan_reader);
    waiter.attach(world_reader);
    waiter.attach(contact_reader);
    waiter.attach(request_reader);
    waiter.attach(report_reader);
    std::filesystem::create_directories(opts.out_dir);
    trace.open(std::filesystem::path(opts.out_dir) / "trace.csv");
    if (!trace) throw std::runtime_error(opts.out_dir + "/trace.csv: cannot be written");
    trace << trace_header();
    if (opts.robot_trace) {
      robot_trace.open(std::filesystem::path(opts.out_dir) / "robots.csv");
      if (!robot_trace) throw std::runtime_error(opts.out_dir + "/robots.csv: cannot be written");
      robot_trace << "step,id,specialty,x,y,behavior\n";
    }
  }

  static scenario::Scenario load(const ControllerNodeOptions& o) {
    scenario::Scenario s = scenario::load_scenario(o.scenario_file);
    if (o.robots > 0) scenario::override_robot_count(s, o.robots);
    if (!o.planner.empty()) s.planner.algorithm = o.planner;
    if (o.max_steps > 0) s.controller.max_steps = o.max_steps;
    return s;
  }

  static NavigationParams nav_params(const scenario::Scenario& s) {
    NavigationParams p;
    p.robot_radius = 0.5 * s.robots.diameter;
    p.obstacle_clearance = 0.3 * s.robots.diameter;
    p.reposition_clearance = 1.4 * s.robots.diameter;
    p.width = s.workspace.width;
    p.height = s.workspace.height;
    return p;
  }

  void drop(const std::string& reason, const std::string& detail) { dds::drop_sample(drops, reason, detail); }

  void publish_status() {
    msg::RunStatus st;
    st.phase(static_cast<std::uint8_t>(phase));
    st.step(applied_step.value_or(0));
    if (monitor) {
      st.task_index(static_cast<std::uint16_t>(monitor->task_index()));
      st.task_count(static_cast<std::uint16_t>(monitor->task_count()));
      st.task_type(static_cast<std::uint8_t>(monitor->task().type));
      st.progress(static_cast<float>(monitor->progress()));
    }
    st.reason(failure.substr(0, 255));
    status_writer.write(st);
  }

  void publish_fleet() {
    msg::Fleet f;
    f.revision(fleet.revision());
    f.started(fleet.started());
    for (const auto& [id, m] : fleet.members()) {
      if (!m.specialty || f.members().size() >= 256) continue;
      msg::FleetMember fm;
      fm.id(id);
      fm.specialty(static_cast<std::uint8_t>(*m.specialty));
      fm.spawn(dds::to_msg(m.spawn));
      f.members().push_back(fm);
    }
    fleet_writer.write(f);
  }

  void send_plan_request() {
    plan_writer.write(dds::plan_request(1, scenario.name, scenario.planner.algorithm, scenario.start, scenario.goal,
                                        static_cast<std::uint32_t>(opts.seed)));
    plan_sent = Clock::now();
  }

  void fail(const std::string& reason) {
    if (is_terminal(phase)) return;
    failure = reason;
    phase = RunPhase::Failed;
    spdlog::error("run failed: {}", reason);
    publish_status();
  }

  void on_plan(const msg::PlanReply& r) {
    if (plan || r.request_id() != 1) return;
    plan = r;
    if (!r.ok()) {
      fail("planner: " + r.error().to_string());
      return;
    }
    std::vector<geom::Pose> poses;
    for (const auto& p : r.poses()) poses.push_back(dds::from_msg(p));
    plan_poses = poses;
    std::vector<Task> tasks = build_tasks(poses);
    StabilizerParams sp;
    sp.robot_diameter = scenario.robots.diameter;
    sp.rest_distance = scenario.rest_distance();
    sp.gamma = scenario.controller.rotation_gamma;
    monitor.emplace(std::move(tasks), scenario.object.vertices, sp, MonitorParams::from_scenario(scenario));
    monitor->set_free_space([this](const geom::Vec2& from, const geom::Vec2& p) {
      return navigator.point_free(p) && navigator.line_free(from, p);
    });
    provider.emplace(fleet, *monitor, navigator, scenario.robots.diameter);
    spdlog::info("plan: {} segments, {} rotations, length {:.1f}, {} tasks", r.segments(), r.rotations(), r.length(),
                 monitor->task_count());
    phase = RunPhase::WaitingRobots;
    publish_status();
  }

  std::vector<Vec2> occupied() const {
    std::vector<Vec2> out;
    for (const auto& [id, p] : positions) out.push_back(p);
    return out;
  }

  dds::Writer<msg::GcReply>& reply_writer(std::uint16_t id) {
    auto it = reply_writers.find(id);
    if (it == reply_writers.end()) {
      it = reply_writers
               .emplace(id, dds::Writer<msg::GcReply>(participant, topics::robot_gc_reply(id), dds::Qos::Lockstep,
                                                      topics::kRobotGcReplyClass))
               .first;
    }
    return it->second;
  }

  void answer(const msg::GcRequest& r) {
    // Built in one expression: GCC 12 falsely warns that a default-made
    // Answer's optional specialty is read uninitialized when reassigned.
    const Query query = to_query(r);
    Answer a = provider ? provider->answer(query, object_poly, object_pose, positions) : Answer{};
    if (!provider) {
      a.status = ReplyStatus::NotRegistered;
      const Member* m = fleet.find(r.robot_id());
      if (m) a.specialty = m->specialty;
    }
    if (is_terminal(phase)) a.status = ReplyStatus::RunOver;
    if (a.status == ReplyStatus::Ok) thesis_model.add(r.robot_id(), thesis_model_bytes(query, a));
    reply_writer(r.robot_id()).write(to_reply(r, a));
  }

  void on_request(const msg::GcRequest& r) {
    const std::uint16_t id = r.robot_id();
    if (!query_valid(r)) {
      drop("malformed gc_request", "robot " + std::to_string(id));
      return;
    }
    if (r.queries() & query::kRegister) {
      const bool known = fleet.find(id) != nullptr;
      if (!known && fleet.started() && phase != RunPhase::Running) return;  // too late to join
      const Member& m = fleet.register_robot(id, occupied());
      if (!known) {
        spdlog::info("robot {} registered ({} of {}){}", id, fleet.size(), scenario.robots.count,
                     m.specialty ? " as " + std::string(to_string(*m.specialty)) : "");
        if (fleet.started()) {
          joined_step[id] = applied_step.value_or(0);
          publish_fleet();
        }
      }
      msg::GcReply rep;
      rep.step(r.step());
      rep.seq(r.seq());
      rep.status(static_cast<std::uint8_t>(m.specialty ? ReplyStatus::Ok : ReplyStatus::NotRegistered));
      rep.specialty(m.specialty ? static_cast<std::uint8_t>(*m.specialty) : 0xFF);
      rep.spawn(dds::to_msg(m.spawn));
      reply_writer(id).write(rep);
      return;
    }
    if (!fleet.find(id)) {
      drop("gc_request from an unregistered robot", "robot " + std::to_string(id));
      return;
    }
    if (!applied_step || r.step() > *applied_step) {
      pending[id] = r;  // answered once the world of that step is applied
      return;
    }
    if (r.step() < *applied_step) {
      drop("gc_request for a past step", "robot " + std::to_string(id) + " step " + std::to_string(r.step()));
      return;
    }
    answer(r);
  }

  void start_run() {
    fleet.start(opts.seed);
    discovery_s = seconds_since(launched);
    started_at = Clock::now();
    phase = RunPhase::Running;
    spdlog::info("all {} robots registered after {:.2f} s; run starts", fleet.size(), discovery_s);
    publish_fleet();
    publish_status();
  }

  void on_world(const msg::World& w) {
    const std::uint32_t k = w.step();
    if (applied_step && k == *applied_step) return;  // physics re-sent a stalled step
    if (applied_step && k < *applied_step) {
      drop("world sample for an old step", "step " + std::to_string(k));
      return;
    }
    applied_step = k;
    object_pose = {w.object_position().x(), w.object_position().y(), w.object_theta()};
    object_poly = geom::transform(scenario.object.vertices, object_pose);
    positions.clear();
    std::vector<RobotView> views;
    bool taxiing = false;
    for (const auto& rk : w.robots()) {
      const Member* m = fleet.find(rk.id());
      if (!m || !m->specialty) continue;
      if (rk.lost() && !m->lost) {
        const auto spec = fleet.mark_lost(rk.id());
        lost_robots.push_back(rk.id());
        spdlog::warn("robot {} ({}) reported lost by physics at step {}", rk.id(),
                     spec ? std::string(to_string(*spec)) : "?", k);
        publish_fleet();
        if (const auto missing = fleet.missing_specialty()) {
          fail("robot " + std::to_string(rk.id()) + " lost at step " + std::to_string(k) + "; no " +
               std::string(to_string(*missing)) + " left");
        }
      }
      RobotView v;
      v.id = rk.id();
      v.specialty = *m->specialty;
      v.position = dds::from_msg(rk.position());
      v.lost = rk.lost();
      views.push_back(v);
      if (!rk.lost()) {
        positions[rk.id()] = v.position;
        const auto b = static_cast<Behavior>(rk.behavior());
        metrics.add_behavior(b);
        thesis_model.commit(rk.id(), b);
        if (robot_trace.is_open()) {
          robot_trace << fmt::format("{},{},{},{:.2f},{:.2f},{}\n", k, rk.id(), to_string(v.specialty), v.position.x(),
                                     v.position.y(), to_string(b));
        }
        taxiing = taxiing || b == Behavior::Taxiing;
      }
    }
    if (taxiing) taxi_steps = k + 1;
    monitor->update(k, object_pose, dds::from_msg(w.object_velocity()), views);
    if (const auto late = monitor->take_timed_out(); !late.empty()) {
      std::string who;
      for (const auto& [id, off] : late) who += fmt::format(" {} ({:.0f} px)", id, off);
      spdlog::warn("step {}: reposition gave up waiting for robots{}", k, who);
    }
    metrics.add_deviation(monitor->deviation(), monitor->deviation_is_rotate());
    TraceRow row;
    row.step = k;
    row.task_index = monitor->task_index();
    row.task_type = monitor->task().type;
    row.subtask = monitor->subtask();
    row.x = object_pose.x;
    row.y = object_pose.y;
    row.theta = object_pose.theta;
    row.deviation = monitor->deviation();
    trace << format_trace_row(row);
    samples.push_back({k, object_pose, row.deviation, monitor->deviation_is_rotate()});
    final_step = k;
    if (is_terminal(phase)) return;
    if (monitor->finished()) {
      phase = RunPhase::Completed;
      spdlog::info("run completed at step {}", k);
      publish_status();
      return;
    }
    if (k >= static_cast<std::uint32_t>(scenario.controller.max_steps)) {
      fail("step limit of " + std::to_string(scenario.controller.max_steps) + " reached before the goal");
      return;
    }
    if (k % 60 == 0) publish_status();
    // Requests that waited for this world.
    for (auto it = pending.begin(); it != pending.end();) {
      if (it->second.step() == k) {
        answer(it->second);
        it = pending.erase(it);
      } else if (it->second.step() < k) {
        drop("gc_request for a past step", "robot " + std::to_string(it->first));
        it = pending.erase(it);
      } else {
        ++it;
      }
    }
  }

  void on_contacts(const msg::Contacts& c) {
    for (const auto& e : c.events()) {
      ContactRecord r;
      r.kind = static_cast<ContactKind>(e.kind());
      r.behavior_a = static_cast<Behavior>(e.behavior_a());
      r.behavior_b = static_cast<Behavior>(e.behavior_b());
      metrics.add_contact(r);
    }
  }

  void on_report(const msg::NodeReport& r) {
    const std::string node = r.node().to_string();
    const std::string key = node == "robot" ? "robot_" + std::to_string(r.robot_id()) : node;
    reports[key] = r;
  }

  std::vector<std::string> expected_reports() const {
    std::vector<std::string> keys{"planner", "physics"};
    for (const auto& [id, m] : fleet.members()) {
      if (!m.lost) keys.push_back("robot_" + std::to_string(id));
    }
    return keys;
  }

  bool all_reports_in() const {
    for (const auto& k : expected_reports()) {
      if (!reports.count(k)) return false;
    }
    return true;
  }

  void drain() {
    msg::PlanReply pr;
    while (plan_reader.take(pr)) on_plan(pr);
    msg::NodeReport nr;
    while (report_reader.take(nr)) on_report(nr);
    msg::World w;
    while (world_reader.take(w)) {
      last_world_at = Clock::now();
      if (monitor && fleet.started()) on_world(w);
    }
    msg::Contacts c;
    while (contact_reader.take(c)) on_contacts(c);
    msg::GcRequest q;
    while (request_reader.take(q)) on_request(q);
  }

  json traffic_json() const {
    std::map<std::string, TopicTraffic> by_topic;
    auto add = [&](const std::string& topic, std::uint64_t n, std::uint64_t bytes) {
      by_topic[topic].samples += n;
      by_topic[topic].bytes += bytes;
    };
    for (const auto& [topic, t] : participant.traffic().snapshot()) add(topic, t.samples, t.bytes);
    for (const auto& [key, r] : reports) {
      for (const auto& tb : r.topics()) add(tb.topic().to_string(), tb.samples(), tb.bytes());
    }
    auto bytes = [&](const std::string& topic) { return by_topic.count(topic) ? by_topic[topic].bytes : 0; };
    std::uint64_t total = 0;
    json per_topic = json::object();
    for (const auto& [topic, t] : by_topic) {
      total += t.bytes;
      per_topic[topic] = {{"samples", t.samples}, {"bytes", t.bytes}};
    }
    json j;
    j["payload_bytes"] = {
        {"robot_controller", bytes(topics::kGcRequest) + bytes(topics::kRobotGcReplyClass)},
        {"robot_physics", bytes(topics::kRobotCommand) + bytes(topics::kRobotStateClass)},
        {"total", total},
    };
    j["payload_bytes_per_topic"] = per_topic;
    j["thesis_model"] = thesis_model.to_json(fleet.size(), applied_step ? final_step + 1 : 0);
    j["rtps_bytes"] = nullptr;
    std::size_t received = 0;
    for (const auto& k : expected_reports()) received += reports.count(k);
    j["reports_received"] = received;
    j["reports_expected"] = expected_reports().size();
    return j;
  }

  void write_summary() {
    json s;
    s["scenario"] = scenario.name;
    s["robots"] = scenario.robots.count;
    s["seed"] = opts.seed;
    s["completed"] = phase == RunPhase::Completed;
    s["failure"] = phase == RunPhase::Completed ? json(nullptr) : json(failure);
    s["time_steps"] = applied_step ? final_step + 1 : 0;
    s["taxi_steps"] = taxi_steps;
    s["wall_seconds"] = wall_s;
    s["steps_per_second"] = wall_s > 0.0 && applied_step ? (final_step + 1) / wall_s : 0.0;
    s["discovery_seconds"] = discovery_s;
    s["object_diameter"] = scenario.object_diameter();
    s["deviation"] = {{"push", metrics.push_deviation().to_json()}, {"rotate", metrics.rotate_deviation().to_json()}};
    if (applied_step) {
      s["final_error"] = {
          {"position", (object_pose.position() - scenario.goal.position()).norm()},
          {"angle_deg", std::abs(geom::rad_to_deg(geom::wrap_angle(object_pose.theta - scenario.goal.theta)))}};
    } else {
      s["final_error"] = {{"position", nullptr}, {"angle_deg", nullptr}};
    }
    s["collisions_reposition"] = {{"robot_robot", metrics.reposition_robot_robot()},
                                  {"robot_object", metrics.reposition_robot_object()}};
    s["behavior_pct"] = metrics.behavior_pct();
    s["traffic"] = traffic_json();
    if (plan) {
      s["plan"] = {{"planner", plan->planner().to_string()},
                   {"segments", plan->segments()},
                   {"rotations", plan->rotations()},
                   {"length", plan->length()},
                   {"cost", plan->cost()},
                   {"planning_ms", plan->planning_ms()}};
      if (!plan->ok()) s["plan"]["error"] = plan->error().to_string();
    } else {
      s["plan"] = {{"planner", nullptr}, {"segments", nullptr}, {"rotations", nullptr},
                   {"length", nullptr},  {"cost", nullptr},     {"planning_ms", nullptr}};
    }
    s["lost_robots"] = lost_robots;
    json members = json::array();
    for (const auto& [id, m] : fleet.members()) {
      json e = {{"id", id},
                {"specialty", m.specialty ? json(std::string(to_string(*m.specialty))) : json(nullptr)},
                {"spawn", {m.spawn.x(), m.spawn.y()}},
                {"lost", m.lost},
                {"joined_step", joined_step.count(id) ? json(joined_step.at(id)) : json(0)}};
      const auto rep = reports.find("robot_" + std::to_string(id));
      if (rep != reports.end()) {
        json steps = json::object();
        std::uint64_t total = 0;
        for (std::size_t b = 0; b < rep->second.behavior_steps().size(); ++b) {
          steps[std::string(to_string(static_cast<Behavior>(b)))] = rep->second.behavior_steps()[b];
          total += rep->second.behavior_steps()[b];
        }
        e["behavior_steps"] = steps;
        e["steps"] = total;
      } else {
        e["behavior_steps"] = nullptr;
        e["steps"] = nullptr;
      }
      members.push_back(e);
    }
    s["fleet"] = members;
    s["robots_joined"] = joined_step.size();
    json dropped = json::object();
    for (const auto& [reason, n] : drops.by_reason()) dropped[reason] = n;
    std::uint64_t others = 0;
    for (const auto& [key, r] : reports) others += r.dropped_samples();
    s["dropped_samples"] = {{"controller", dropped}, {"other_nodes", others}};
    const std::filesystem::path dir(opts.out_dir);
    std::ofstream(dir / "summary.json") << s.dump(2) << "\n";
    std::ofstream(dir / "plot_path.svg") << path_svg(scenario, plan_poses, samples);
    std::ofstream(dir / "plot_deviation.svg") << deviation_svg(samples, scenario.object_diameter());
    std::ofstream(dir / "report.md") << report_markdown(s);
    spdlog::info("results in {}", (dir / "summary.json").string());
  }

  int run() {
    spdlog::info("controller for '{}' with {} robots (seed {}) on domain {} ({}), results in {}", scenario.name,
                 scenario.robots.count, opts.seed, opts.common.domain, opts.common.transport, opts.out_dir);
    publish_status();
    send_plan_request();
    while (!is_terminal(phase)) {
      if (!waiter.wait(std::chrono::milliseconds(20))) {
        interrupted = true;
        fail("interrupted (SIGINT/SIGTERM)");
        break;
      }
      drain();
      if (is_terminal(phase)) break;
      if (!plan) {
        if (seconds_since(launched) > opts.plan_timeout_s) {
          fail("planner did not answer within " + std::to_string(static_cast<int>(opts.plan_timeout_s)) + " s");
        } else if (seconds_since(plan_sent) > 1.0) {
          send_plan_request();  // a VOLATILE match can miss the first one
        }
        continue;
      }
      // A physics server that died (or hangs) stops the world: fail the run
      // rather than wait for a step that never comes.
      if (started_at != Clock::time_point{} && last_world_at != Clock::time_point{} &&
          seconds_since(last_world_at) > opts.physics_timeout_s) {
        fail("physics server silent for " + std::to_string(static_cast<int>(opts.physics_timeout_s)) +
             " s (no rp/world sample)");
        break;
      }
      if (phase == RunPhase::WaitingRobots) {
        if (static_cast<int>(fleet.size()) >= scenario.robots.count) {
          start_run();
        } else if (seconds_since(launched) > opts.register_timeout_s) {
          fail("only " + std::to_string(fleet.size()) + " of " + std::to_string(scenario.robots.count) +
               " robots registered within " + std::to_string(static_cast<int>(opts.register_timeout_s)) + " s");
        }
      }
    }
    wall_s = started_at == Clock::time_point{} ? 0.0 : seconds_since(started_at);
    trace.flush();
    robot_trace.flush();
    // The results first, so nothing is lost if the teardown goes wrong (with
    // 48 participants leaving at once Fast DDS 2.9's discovery has aborted
    // on an internal assertion); rewritten below with the traffic reports.
    write_summary();
    // The other nodes stop on the terminal status and report their traffic.
    const auto wait_from = Clock::now();
    while (!all_reports_in() && seconds_since(wait_from) < opts.report_timeout_s) {
      if (waiter.stopped()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      } else {
        waiter.wait(std::chrono::milliseconds(50));
      }
      msg::NodeReport nr;
      while (report_reader.take(nr)) on_report(nr);
    }
    write_summary();
    return phase == RunPhase::Completed ? 0 : 1;
  }
};

ControllerNode::ControllerNode(const ControllerNodeOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
ControllerNode::~ControllerNode() = default;
int ControllerNode::run() { return impl_->run(); }
void ControllerNode::stop() { impl_->waiter.stop(); }

}  // namespace rp::controller
