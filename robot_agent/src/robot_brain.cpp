#include "rigorpush/robot/robot_brain.hpp"

#include "rigorpush/robot/seek.hpp"

namespace rp::robot {

RobotParams RobotParams::from_scenario(const scenario::Scenario& s) {
  RobotParams p;
  p.diameter = s.robots.diameter;
  p.mass = s.robots.mass;
  p.max_speed = s.robots.max_speed;
  p.max_force = s.robots.max_force;
  p.boost_factor = s.robots.boost_factor;
  p.px_per_metre = s.physics.px_per_metre;
  p.crowd_force = avoiding_crowd_force(s.slide_force(), p.max_force);
  return p;
}

RobotBrain::RobotBrain(Specialty specialty, RobotParams params)
    : specialty_(specialty), params_(params), drive_(params_) {}

namespace {
// Where point `p` is and whether the robot sees it.
Needs point_needs(PointType p) {
  Needs n;
  n.queries = query::kTargets | query::kVisibility;
  n.targets = {p};
  n.visibility_target = p;
  return n;
}
}  // namespace

Needs RobotBrain::initial_needs() const {
  constexpr std::uint8_t kEveryStep = query::kTask | query::kCollision;
  Needs n;
  switch (taxiing_.phase()) {
    case Taxiing::Phase::NeedPath:
      n.queries = kEveryStep | query::kTaxiPath;
      return n;
    case Taxiing::Phase::Taxiing:
      n.queries = kEveryStep;
      return n;
    case Taxiing::Phase::Done:
      break;
  }
  n = point_needs(last_want_);
  n.queries |= kEveryStep;
  return n;
}

std::variant<Needs, Want> RobotBrain::choose_want(const Situation& s) {
  const ControllerInfo& info = s.info;
  Want w = wanted_point(specialty_, info.task, info.subtask, info.rotation_dir);
  const Want rest = rest_want(specialty_);
  if (detour_ && detour_->balance != w.point) detour_.reset();  // the task moved on
  if (detour_ && !detour_->reached_rest) {
    if (info.points.count(rest.point) && parked(s, rest)) {
      detour_->reached_rest = true;
    } else {
      w = rest;
    }
  }
  // Every behaviour at M needs its point and whether the robot sees it.
  if (!info.points.count(w.point) || info.visibility_of != w.point) return point_needs(w.point);
  if (w.balance && !info.visible && !detour_) {
    // Straight at a point M hides, a robot rubs round M's side and pushes
    // it on the way: a temporary push's pushers, called from the far side,
    // moved a hull's C 4 px off p_i before the push began.
    detour_ = Detour{w.point};
    return point_needs(rest.point);
  }
  return w;
}

Outcome RobotBrain::propose(Behavior b, const Situation& s, std::optional<Want>& want) {
  if (b == Behavior::Taxiing) return taxiing_.propose(s);
  if (!want) {
    auto w = choose_want(s);
    if (auto* n = std::get_if<Needs>(&w)) return *n;
    want = std::get<Want>(w);
  }
  switch (b) {
    case Behavior::Repositioning:
      return repositioning_.propose(s, *want);
    case Behavior::Reorientation:
      return reorientation(s, *want);
    case Behavior::Realignment:
      return realignment(s, *want);
    case Behavior::Pushing:
      return pushing(s, *want);
    case Behavior::Rotating:
      return rotating(s, *want);
    case Behavior::Waiting:
      return waiting(s, *want);
    default:
      return {};
  }
}

Decision RobotBrain::drive(const Situation& s, const Arbitration& a) {
  const Motion& m = a.motion;
  drive_.retarget(m.key);
  // A rest point moves with M; carried, a robot keeps it at any cruise. A
  // point that jumps further than MAX_SPEED and a half carries it in a
  // step is a new point. Only a push's slot is carried: a rotation swings
  // the pusher's slot round M, and a pusher carried round a corner spun
  // into an adjuster's way (a trapezoid at 3 robots never finished).
  geom::Vec2 carry{0, 0};
  if (m.arrive && station_ && station_->key == m.key && s.info.task == TaskType::Push) {
    carry = target_velocity(station_->target, m.target, params_.time_step, 1.5 * params_.max_speed * params_.time_step);
  }
  station_ = m.arrive ? std::optional<Station>(Station{m.key, m.target}) : std::nullopt;
  const Seek sk =
      seek(s.self.position, s.self.velocity, m.target, m.speed, m.arrive ? 2.0 * params_.diameter : 0.0, carry);
  Decision d;
  d.force = drive_.force(sk, a.spin ? avoiding_force_limit(params_, m.force_limit) : m.force_limit);
  d.target = m.target;
  d.behavior = a.winner;
  if (d.force.norm() > params_.max_force + 1e-9) d.flags |= command_flags::kBoost;
  if (a.spin) d.flags |= command_flags::kSpin;  // Behaviour 4.10: spin out of a jam
  return d;
}

void RobotBrain::switch_to(Specialty s) {
  // The old work's state belongs to the old points: a detour to a rest
  // point, a path round M.
  specialty_ = s;
  detour_.reset();
  repositioning_ = Repositioning{};
}

std::variant<Needs, Decision> RobotBrain::decide(const SelfState& self, const ControllerInfo& info) {
  Needs needs;
  if (!info.have_task || !info.collision) needs.queries |= query::kTask | query::kCollision;
  if (taxiing_.needs_path(info)) needs.queries |= query::kTaxiPath;
  if (!needs.empty()) return needs;
  if (info.specialty && *info.specialty != specialty_) switch_to(*info.specialty);

  const Situation s{self, info, specialty_, params_, *info.collision};
  std::optional<Want> want;
  auto out = Arbiter::arbitrate([&](Behavior b) { return propose(b, s, want); },
                                [&](const Motion& m) { return avoiding_applies(s, m); });
  if (auto* n = std::get_if<Needs>(&out)) return *n;
  const Arbitration& a = std::get<Arbitration>(out);
  // The point to predict next step's first question from (a robot holding
  // for its turn to go round M keeps predicting the last one).
  if (want && a.motion.key.kind != DriveTarget::TurnHold) last_want_ = want->point;
  return drive(s, a);
}

}  // namespace rp::robot
