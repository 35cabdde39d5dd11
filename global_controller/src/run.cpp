#include "rigorpush/controller/run.hpp"

#include "rigorpush/controller/role_switch.hpp"
#include "rigorpush/controller/task_list.hpp"
#include "rigorpush/controller/team_sizing.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

namespace rp::controller {

using geom::Vec2;

Run::Run(scenario::Scenario scenario, RunParams params, TimePoint launched)
    : scenario_(std::move(scenario)),
      params_(params),
      fleet_(scenario_),
      navigator_(scenario_.obstacles, NavigationParams::from_scenario(scenario_)),
      launched_(launched),
      camera_(noise::Camera::of(scenario_, params.seed)),
      filter_(camera_filter(scenario_)) {}

void Run::begin(TimePoint now) {
  publish_status();
  outbox_.emplace_back(PlanRequestOut{1, scenario_.start, scenario_.goal});
  plan_sent_ = now;
}

StatusView Run::status() const {
  StatusView st;
  st.phase = phase_;
  st.step = applied_step_.value_or(0);
  if (monitor_) {
    st.task_index = static_cast<std::uint16_t>(monitor_->task_index());
    st.task_count = static_cast<std::uint16_t>(monitor_->task_count());
    st.task_type = monitor_->task().type;
    st.progress = monitor_->progress();
  }
  st.reason = failure_.substr(0, 255);
  return st;
}

void Run::publish_fleet() {
  FleetView f;
  f.revision = fleet_.revision();
  f.started = fleet_.started();
  for (const auto& [id, m] : fleet_.members()) {
    if (m.specialty) f.members.push_back(m);
  }
  outbox_.emplace_back(std::move(f));
}

void Run::drop(const std::string& reason, const std::string& detail) { drop_sample(drops_, reason, detail); }

void Run::fail(const std::string& reason) {
  if (over()) return;
  failure_ = reason;
  phase_ = RunPhase::Failed;
  spdlog::error("run failed: {}", reason);
  publish_status();
}

void Run::interrupt() { fail("interrupted (SIGINT/SIGTERM)"); }

void Run::end(TimePoint now) { wall_s_ = started_at_ ? seconds(*started_at_, now) : 0.0; }

void Run::on_plan(const PlanResult& r) {
  if (replan_pending_ != 0 && r.request_id == replan_pending_) {
    replan_answer_ = r;
    if (holding()) apply_replan();
    return;
  }
  if (plan_ || r.request_id != 1) return;
  plan_ = r;
  if (!r.ok) {
    fail("planner: " + r.error);
    return;
  }
  plan_poses_ = r.poses;
  monitor_.emplace(tasks_for(r.poses), scenario_.object.vertices, StabilizerParams::from_scenario(scenario_),
                   MonitorParams::from_scenario(scenario_));
  monitor_->set_free_space(
      [this](const Vec2& from, const Vec2& p) { return navigator_.point_free(p) && navigator_.line_free(from, p); });
  monitor_->set_stall_params(StallParams::from_scenario(scenario_));
  set_step_limit(r, 0);
  provider_.emplace(fleet_, *monitor_, navigator_, scenario_.robots.diameter);
  spdlog::info("plan: {} segments, {} rotations, length {:.1f}, {} tasks", r.segments, r.rotations, r.length,
               monitor_->task_count());
  phase_ = RunPhase::WaitingRobots;
  publish_status();
}

void Run::refuse(const Request& r, ReplyStatus why) {
  Reply no;
  no.robot_id = r.query.robot_id;
  no.step = r.query.step;
  no.seq = r.seq;
  no.registration = r.register_only();
  no.answer.status = why;
  outbox_.emplace_back(std::move(no));
}

void Run::register_robot(const Request& r) {
  const std::uint16_t id = r.query.robot_id;
  const Member* member = fleet_.find(id);
  const bool known = member != nullptr;
  if (known && member->lost) {
    refuse(r, ReplyStatus::Lost);  // it asks whether it is still in: no
    return;
  }
  if (!known && over()) {
    // Too late to join: say so, so the robot leaves now instead of waiting.
    refuse(r, ReplyStatus::RunOver);
    return;
  }
  if (!known && fleet_.started() && phase_ != RunPhase::Running) return;  // too late to join
  if (!known && fleet_.size() >= static_cast<std::size_t>(scenario::kMaxRobots)) {
    // Every per-robot sequence on the wire holds kMaxRobots: one more
    // would break the fleet and world samples for everyone.
    drop("registration beyond the most robots a run takes", "robot " + std::to_string(id));
    refuse(r, ReplyStatus::FleetFull);
    return;
  }
  std::vector<Vec2> occupied;
  for (const auto& [other, p] : positions_) occupied.push_back(p);
  const Member& m = fleet_.register_robot(id, occupied);
  if (!known) {
    spdlog::info("robot {} registered ({} of {}){}", id, fleet_.size(), scenario_.robots.count,
                 m.specialty ? " as " + std::string(to_string(*m.specialty)) : "");
    if (fleet_.started()) {
      joined_step_[id] = applied_step_.value_or(0);
      publish_fleet();
    }
  }
  Reply rep;
  rep.robot_id = id;
  rep.step = r.query.step;
  rep.seq = r.seq;
  rep.registration = true;
  rep.answer.status = m.specialty ? ReplyStatus::Ok : ReplyStatus::NotRegistered;
  rep.answer.specialty = m.specialty;
  rep.answer.spawn = m.spawn;
  outbox_.emplace_back(std::move(rep));
}

void Run::answer(const Request& r) {
  // Only a request for an applied world is answered, and a world is applied
  // only once the plan made the monitor and the provider.
  Answer a = provider_->answer(r.query, object_poly_, estimate_, positions_);
  if (over()) a.status = ReplyStatus::RunOver;
  if (a.status == ReplyStatus::Ok) thesis_model_.add(r.query.robot_id, thesis_model_bytes(r.query, a));
  outbox_.emplace_back(Reply{r.query.robot_id, r.query.step, r.seq, std::move(a), false});
}

void Run::on_request(const Request& r) {
  const std::uint16_t id = r.query.robot_id;
  if (r.register_only()) {
    register_robot(r);
    return;
  }
  const Member* m = fleet_.find(id);
  if (!m) {
    drop("gc_request from an unregistered robot", "robot " + std::to_string(id));
    return;
  }
  if (m->lost) {
    // Back from a partition longer than the lost-robot timeout: the run
    // has gone on without it (its body is out of the world), so it leaves.
    refuse(r, ReplyStatus::Lost);
    return;
  }
  if (!applied_step_ || r.query.step > *applied_step_ || (r.query.step == *applied_step_ && holding())) {
    pending_[id] = r;  // answered once the world of that step is applied (and a due re-plan)
    return;
  }
  if (r.query.step < *applied_step_) {
    drop("gc_request for a past step", "robot " + std::to_string(id) + " step " + std::to_string(r.query.step));
    return;
  }
  answer(r);
}

void Run::start(TimePoint now) {
  fleet_.start(params_.seed);
  discovery_s_ = seconds(launched_, now);
  started_at_ = now;
  phase_ = RunPhase::Running;
  spdlog::info("all {} robots registered after {:.2f} s; run starts", fleet_.size(), discovery_s_);
  publish_fleet();
  if (const auto problem = push_force_problem()) {
    fail(*problem);
    return;
  }
  publish_status();
}

void Run::tick(TimePoint now) {
  if (over()) return;
  if (!plan_) {
    if (seconds(launched_, now) > params_.plan_timeout_s) {
      fail("planner did not answer within " + std::to_string(static_cast<int>(params_.plan_timeout_s)) + " s");
    } else if (seconds(plan_sent_, now) > params_.plan_resend_s) {
      outbox_.emplace_back(PlanRequestOut{1, scenario_.start, scenario_.goal});
      plan_sent_ = now;
    }
    return;
  }
  // A physics server that died (or hangs) stops the world: fail the run
  // rather than wait for a step that never comes.
  if (started_at_ && last_world_at_ && seconds(*last_world_at_, now) > params_.physics_timeout_s) {
    fail("physics server silent for " + std::to_string(static_cast<int>(params_.physics_timeout_s)) +
         " s (no rp/world sample)");
    return;
  }
  if (held_since_ && holding() && seconds(*held_since_, now) > params_.replan_hold_s) {
    fail(fmt::format("planner did not answer re-plan request {} within {} steps and {:.0f} s", replan_pending_,
                     params_.replan_wait_steps, params_.replan_hold_s));
    return;
  }
  if (phase_ != RunPhase::WaitingRobots) return;
  if (static_cast<int>(fleet_.size()) >= scenario_.robots.count) {
    start(now);
  } else if (seconds(launched_, now) > params_.register_timeout_s) {
    fail("only " + std::to_string(fleet_.size()) + " of " + std::to_string(scenario_.robots.count) +
         " robots registered within " + std::to_string(static_cast<int>(params_.register_timeout_s)) + " s");
  }
}

void Run::on_contacts(const std::vector<ContactRecord>& contacts) {
  for (const ContactRecord& c : contacts) metrics_.add_contact(c);
}

void Run::on_report(const NodeTraffic& r) { reports_[r.key()] = r; }

std::vector<std::string> Run::expected_reports() const {
  std::vector<std::string> keys{"planner", "physics"};
  for (const auto& [id, m] : fleet_.members()) {
    if (!m.lost) keys.push_back(robot_report_key(id));
  }
  return keys;
}

bool Run::all_reports_in() const {
  for (const auto& k : expected_reports()) {
    if (!reports_.count(k)) return false;
  }
  return true;
}

nlohmann::json Run::summary(const std::map<std::string, TopicTraffic>& own_traffic) const {
  const std::vector<std::string> expected = expected_reports();
  nlohmann::json j =
      summary_json(RunRecord{scenario_, params_.seed, phase_, failure_, applied_step_, taxi_steps_, wall_s_,
                             discovery_s_, metrics_, thesis_model_, object_pose_, plan_, lost_robots_, fleet_,
                             joined_step_, reports_, expected, own_traffic, drops_});
  j["step_limit"] = step_limit_;
  j["sensing"] = sensing_json();
  // Against the first plan: the task the user set, not a re-plan's remainder.
  if (physical_bound_ > 0.0) {
    j["physical_bound_steps"] = std::ceil(physical_bound_);
    j["steps_over_bound"] = std::round(100.0 * j["time_steps"].get<double>() / std::ceil(physical_bound_)) / 100.0;
  } else {
    j["physical_bound_steps"] = nullptr;
    j["steps_over_bound"] = nullptr;
  }
  j["recoveries"] = nlohmann::json::array();
  for (const Recovery& r : recoveries_) {
    j["recoveries"].push_back({{"step", r.step}, {"rung", rung_name(r.rung)}, {"stall", r.stall}});
  }
  return j;
}

std::optional<Progress> Run::progress(TimePoint now) {
  if (!monitor_ || !plan_ || !applied_step_ || !started_at_) return std::nullopt;
  if (!path_progress_ || progress_plan_ != plan_->request_id) {
    path_progress_.emplace(plan_->poses);
    progress_plan_ = plan_->request_id;
  }
  Progress p;
  p.step = *applied_step_;
  p.task = std::min(monitor_->task_index() + 1, monitor_->task_count());
  p.tasks = monitor_->task_count();
  p.path_fraction = path_progress_->update({object_pose_.x, object_pose_.y});
  p.deviation_px = monitor_->deviation_at(object_pose_.position()).first;
  p.diameter_px = scenario_.object_diameter();
  const double s = seconds(*started_at_, now);
  p.steps_per_second = s > 0.0 ? (p.step + 1) / s : 0.0;
  return p;
}

void Run::on_world(const WorldView& w, TimePoint now) {
  last_world_at_ = now;
  if (!monitor_ || !fleet_.started()) return;
  const std::uint32_t k = w.step;
  if (applied_step_ && k == *applied_step_) return;  // physics re-sent a stalled step
  if (applied_step_ && k < *applied_step_) {
    drop("world sample for an old step", "step " + std::to_string(k));
    return;
  }
  applied_step_ = k;
  sense(w);
  std::vector<RobotView> views = robot_views(w);
  monitor_->update(k, estimate_, w.object_velocity, views, w.object_omega);
  call_couple_now(k);
  redeal_for_reposition(k);
  switch_roles_now(k);
  if (monitor_->moves_completed() != moves_seen_) {
    moves_seen_ = monitor_->moves_completed();
    ladder_.task_completed();
  }
  last_views_ = views;
  if (monitor_->stalled() && !over()) recover(k, views);
  if (const auto late = monitor_->take_timed_out(); !late.empty()) {
    std::string who;
    for (const auto& [id, off] : late) who += fmt::format(" {} ({:.0f} px)", id, off);
    spdlog::warn("step {}: reposition gave up waiting for robots{}", k, who);
  }
  record_step(k);
  if (over()) return;
  if (monitor_->finished()) {
    phase_ = RunPhase::Completed;
    spdlog::info("run completed at step {}", k);
    publish_status();
    return;
  }
  if (k >= step_limit_) {
    fail("step limit of " + std::to_string(step_limit_) +
         (scenario_.controller.max_steps > 0 ? "" : " (20x the plan's lower bound)") + " reached before the goal" +
         (recoveries_.empty() ? "" : "; last stall: " + recoveries_.back().stall));
    return;
  }
  if (k % static_cast<std::uint32_t>(params_.status_every_steps) == 0) publish_status();
  if (holding()) {
    if (replan_answer_) {
      apply_replan();
    } else {
      held_since_ = now;
      spdlog::info("step {}: the lockstep holds for re-plan request {}", k, replan_pending_);
    }
    return;
  }
  answer_pending(k);
}

nlohmann::json Run::sensing_json() const {
  const scenario::SensingSpec& se = scenario_.sensing;
  return {{"position_noise", se.position_noise},
          {"heading_noise_deg", geom::rad_to_deg(se.heading_noise)},
          {"force_noise", scenario_.robots.force_noise},
          {"filter", filter_.has_value()},
          {"filter_gain", filter_ ? nlohmann::json{{"position", filter_->position_gain()},
                                                   {"heading", filter_->heading_gain()}}
                                  : nlohmann::json(nullptr)},
          {"subtask_switches", subtask_switches_},
          {"prediction_rms", {{"position_px", residual_.position_rms()},
                              {"heading_deg", geom::rad_to_deg(residual_.heading_rms())}}}};
}

void Run::sense(const WorldView& w) {
  object_pose_ = w.object;
  residual_.observe(w.object, w.object_velocity, w.object_omega, kStepSeconds);
  const geom::Pose seen = camera_.object(w.step, w.object);
  estimate_ = filter_ ? filter_->update(seen, w.object_velocity, w.object_omega) : seen;
  object_poly_ = geom::transform(scenario_.object.vertices, estimate_);
}

std::vector<RobotView> Run::robot_views(const WorldView& w) {
  positions_.clear();
  std::vector<RobotView> views;
  bool taxiing = false;
  for (const WorldRobot& rk : w.robots) {
    const Member* m = fleet_.find(rk.id);
    if (!m || !m->specialty) continue;
    if (rk.lost && !m->lost) lose(rk.id, w.step);
    // Where the camera sees it: the position the physics server told the
    // robot itself (one camera, one draw).
    const RobotView v{rk.id, *m->specialty, camera_.robot(w.step, rk.id, rk.position), rk.lost,
                      rk.behavior == Behavior::Taxiing};
    views.push_back(v);
    if (rk.lost) continue;
    positions_[rk.id] = v.position;
    metrics_.add_behavior(rk.behavior);
    thesis_model_.commit(rk.id, rk.behavior);
    if (record_robots_) robot_rows_.push_back({w.step, rk.id, v.specialty, rk.position, rk.behavior});
    taxiing = taxiing || rk.behavior == Behavior::Taxiing;
  }
  if (taxiing) taxi_steps_ = w.step + 1;
  return views;
}

void Run::redeal_for_reposition(std::uint32_t k) {
  if (monitor_->tasks_begun() == redealt_at_) return;
  redealt_at_ = monitor_->tasks_begun();
  if (monitor_->task().type != TaskType::Reposition) return;
  // Not the first: the teams still stand at the entrance, where no deal
  // is nearer than another.
  if (redealt_at_ > 1) deal_nearest(k);
  std::vector<RobotView> views;
  for (const auto& [id, m] : fleet_.members()) {
    const auto at = positions_.find(id);
    if (!m.lost && m.specialty && at != positions_.end()) views.push_back({id, *m.specialty, at->second, false});
  }
  monitor_->rank_teams(views);
}

void Run::deal_nearest(std::uint32_t k) {
  std::array<std::vector<Vec2>, 3> teams;
  for (const auto& [id, m] : fleet_.members()) {
    const auto at = positions_.find(id);
    if (!m.lost && m.specialty && at != positions_.end()) teams[static_cast<std::size_t>(*m.specialty)].push_back(at->second);
  }
  std::array<Vec2, 3> rest;
  for (Specialty s : kSpecialties) rest[static_cast<std::size_t>(s)] = monitor_->stabilizer().point(rest_point_of(s));
  const auto to = nearest_deal(teams, rest, force_needs(scenario_).min_pushers);
  if (to == kSpecialties) return;
  spdlog::info("step {}: new deal for the reposition: {} -> {}, {} -> {}, {} -> {}", k, to_string(kSpecialties[0]),
               to_string(to[0]), to_string(kSpecialties[1]), to_string(to[1]), to_string(kSpecialties[2]),
               to_string(to[2]));
  std::vector<std::pair<std::uint16_t, Specialty>> deal;
  for (const auto& [id, m] : fleet_.members()) {
    if (!m.lost && m.specialty) deal.emplace_back(id, to[static_cast<std::size_t>(*m.specialty)]);
  }
  for (const auto& [id, s] : deal) fleet_.redeal(id, s);
}

void Run::switch_roles_now(std::uint32_t k) {
  std::vector<RoleHolder> holders;
  for (const auto& [id, m] : fleet_.members()) {
    if (!m.lost && m.specialty && m.dealt) holders.push_back({id, *m.dealt, *m.specialty});
  }
  const auto needs = role_needs(monitor_->task().type, monitor_->frame_task().type, monitor_->subtask());
  for (const RoleSwitch& sw : switch_roles(needs, holders)) {
    spdlog::info("step {}: robot {} switches to {}", k, sw.id, to_string(sw.to));
    fleet_.set_specialty(sw.id, sw.to);
  }
}

void Run::call_couple_now(std::uint32_t k) {
  const TaskType frame = monitor_->frame_task().type;
  if (frame != TaskType::Rotate) {
    // Back to the pushers before the next deal, which moves whole teams.
    for (const std::uint16_t id : couple_called_) fleet_.set_specialty(id, Specialty::Pusher);
    if (!couple_called_.empty()) spdlog::info("step {}: {} pusher(s) leave the couple", k, couple_called_.size());
    couple_called_.clear();
    return;
  }
  if (monitor_->subtask() == SubTask::TemporaryPush) return;
  const std::array<int, 2> short_by{monitor_->couple_shortfall(Specialty::LeftAdjuster),
                                    monitor_->couple_shortfall(Specialty::RightAdjuster)};
  if (short_by[0] == 0 && short_by[1] == 0) return;
  std::vector<FreePusher> pushers;
  for (const auto& [id, m] : fleet_.members()) {
    const auto at = positions_.find(id);
    if (!m.lost && m.specialty == Specialty::Pusher && m.dealt == Specialty::Pusher && at != positions_.end()) {
      pushers.push_back({id, at->second});
    }
  }
  const auto calls = reinforce_couple(short_by, pushers,
                                      {monitor_->couple_point_at(Specialty::LeftAdjuster),
                                       monitor_->couple_point_at(Specialty::RightAdjuster)},
                                      force_needs(scenario_).min_pushers);
  if (calls.empty()) return;
  const CoupleSize need = monitor_->couple_needs();
  spdlog::info("step {}: the couple needs {} robot(s) a side in {} row(s); {} pusher(s) join it", k, need.members,
               need.rows, calls.size());
  for (const RoleSwitch& c : calls) {
    fleet_.set_specialty(c.id, c.to);
    couple_called_.push_back(c.id);
  }
}

void Run::lose(std::uint16_t id, std::uint32_t k) {
  const auto spec = fleet_.mark_lost(id);
  lost_robots_.push_back(id);
  spdlog::warn("robot {} ({}) reported lost by physics at step {}", id, spec ? std::string(to_string(*spec)) : "?", k);
  publish_fleet();
  if (const auto why = push_force_problem()) {
    fail("robot " + std::to_string(id) + " lost at step " + std::to_string(k) + "; " + *why);
    return;
  }
  // A specialty with no member left is manned by switching every step
  // (role_switch.hpp), as a team of two mans three from the start.
  if (const auto missing = fleet_.missing_specialty()) {
    spdlog::warn("no {} left after robot {}; idle robots switch to it where a step needs one",
                 to_string(*missing), id);
  }
}

void Run::record_step(std::uint32_t k) {
  TraceRow row;
  row.step = k;
  row.task_index = monitor_->task_index();
  row.task_type = monitor_->task().type;
  row.subtask = monitor_->subtask();
  row.x = object_pose_.x;
  row.y = object_pose_.y;
  row.theta = object_pose_.theta;
  // Rigor is measured on the truth; the monitor steered by the estimate.
  const auto [deviation, rotate] = monitor_->deviation_at(object_pose_.position());
  row.deviation = deviation;
  metrics_.add_deviation(deviation, rotate);
  trace_.push_back(row);
  samples_.push_back({k, object_pose_, deviation, rotate});
  if (monitor_->subtask() != last_subtask_) ++subtask_switches_;
  last_subtask_ = monitor_->subtask();
}

void Run::answer_pending(std::uint32_t k) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.query.step == k) {
      answer(it->second);
      it = pending_.erase(it);
    } else if (it->second.query.step < k) {
      drop("gc_request for a past step", "robot " + std::to_string(it->first));
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace rp::controller
