#include "rigorpush/physics/physics_world.hpp"

#include "rigorpush/common/noise.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rp::physics {

using geom::Polygon;
using geom::Vec2;

PhysicsWorldDef PhysicsWorldDef::from_scenario(const scenario::Scenario& s, std::uint64_t seed) {
  PhysicsWorldDef d;
  d.px_per_metre = s.physics.px_per_metre;
  d.velocity_iterations = s.physics.velocity_iterations;
  d.position_iterations = s.physics.position_iterations;
  d.gravity = s.physics.gravity;
  d.object_mass = s.object.mass;
  d.object_floor_friction = s.object.floor_friction;
  d.object_contact_friction = s.object.contact_friction;
  d.object_restitution = s.object.restitution;
  d.robot_diameter = s.robots.diameter;
  d.robot_mass = s.robots.mass;
  d.robot_max_force = s.robots.max_force;
  d.robot_boost_factor = s.robots.boost_factor;
  d.robot_spin_rate = s.robots.spin_rate;
  d.robot_linear_damping = s.robots.linear_damping;
  d.force_noise = s.robots.force_noise;
  d.noise_seed = seed;
  return d;
}

std::string to_string(CommandError e) {
  switch (e) {
    case CommandError::None:
      return "ok";
    case CommandError::UnknownRobot:
      return "unknown robot id";
    case CommandError::LostRobot:
      return "robot was declared lost";
    case CommandError::NotFinite:
      return "force is not finite";
    case CommandError::OverLimit:
      return "force exceeds the robot's actuator limit";
  }
  return "?";
}

std::vector<Polygon> split_convex(const Polygon& poly, std::size_t max_vertices) {
  if (poly.size() <= max_vertices) return {poly};
  std::vector<Polygon> pieces;
  // Fan from vertex 0: each piece takes vertex 0 and a run of consecutive
  // vertices; the last vertex of one run starts the next, so pieces tile.
  std::size_t i = 1;
  while (i + 1 < poly.size()) {
    Polygon piece{poly[0]};
    const std::size_t end = std::min(poly.size() - 1, i + max_vertices - 2);
    for (std::size_t k = i; k <= end; ++k) piece.push_back(poly[k]);
    pieces.push_back(std::move(piece));
    i = end;
  }
  return pieces;
}

namespace {

// Fixture user data: kind in the high bits, robot id in the low 16.
enum class Tag : std::uintptr_t { Robot = 1, Object = 2, Static = 3 };
std::uintptr_t tag(Tag t, std::uint16_t id = 0) { return (static_cast<std::uintptr_t>(t) << 16) | id; }
Tag tag_kind(std::uintptr_t v) { return static_cast<Tag>(v >> 16); }
std::uint16_t tag_id(std::uintptr_t v) { return static_cast<std::uint16_t>(v & 0xFFFF); }

class ContactRecorder final : public b2ContactListener {
 public:
  std::vector<Contact> events;
  void BeginContact(b2Contact* c) override {
    const std::uintptr_t ua = c->GetFixtureA()->GetUserData().pointer;
    const std::uintptr_t ub = c->GetFixtureB()->GetUserData().pointer;
    Tag ka = tag_kind(ua), kb = tag_kind(ub);
    std::uint16_t ia = tag_id(ua), ib = tag_id(ub);
    if (ka > kb) {
      std::swap(ka, kb);
      std::swap(ia, ib);
    }
    Contact ev{};
    if (ka == Tag::Robot && kb == Tag::Robot) {
      ev = {ContactKind::RobotRobot, std::min(ia, ib), std::max(ia, ib)};
    } else if (ka == Tag::Robot && kb == Tag::Object) {
      ev = {ContactKind::RobotObject, ia, kNoRobot};
    } else if (ka == Tag::Robot && kb == Tag::Static) {
      ev = {ContactKind::RobotObstacle, ia, kNoRobot};
    } else if (ka == Tag::Object && kb == Tag::Static) {
      ev = {ContactKind::ObjectObstacle, kNoRobot, kNoRobot};
    } else {
      return;
    }
    events.push_back(ev);
  }
};

struct RobotBody {
  b2Body* body = nullptr;
  bool lost = false;
  bool commanded = false;
  b2Vec2 force{0, 0};
  std::uint8_t flags = 0;
};

}  // namespace

struct PhysicsWorld::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  b2Body* object = nullptr;
  std::map<std::uint16_t, RobotBody> robots;
  ContactRecorder recorder;
  double k = 0.01;  // m per px
};

PhysicsWorld::PhysicsWorld(const scenario::Scenario& s) : PhysicsWorld(s, PhysicsWorldDef::from_scenario(s)) {}

PhysicsWorld::PhysicsWorld(const scenario::Scenario& s, const PhysicsWorldDef& def)
    : def_(def), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.k = 1.0 / def_.px_per_metre;
  m.world.SetAllowSleeping(false);  // M must react to the first touch of a robot
  m.world.SetContactListener(&m.recorder);
  auto to_b2 = [&](const Vec2& v) { return b2Vec2(static_cast<float>(v.x() * m.k), static_cast<float>(v.y() * m.k)); };

  // A convex polygon of any size as fixtures of at most 8 vertices each.
  auto add_polygon = [&](b2Body* body, const Polygon& poly, b2FixtureDef fd) {
    for (const Polygon& piece : split_convex(poly, b2_maxPolygonVertices)) {
      std::vector<b2Vec2> pts;
      for (const Vec2& v : piece) pts.push_back(to_b2(v));
      b2PolygonShape shape;
      shape.Set(pts.data(), static_cast<int32>(pts.size()));
      fd.shape = &shape;
      body->CreateFixture(&fd);
    }
  };

  b2BodyDef ground_def;
  m.ground = m.world.CreateBody(&ground_def);
  b2FixtureDef static_fd;
  static_fd.friction = static_cast<float>(def_.robot_friction);
  static_fd.userData.pointer = tag(Tag::Static);
  auto add_static_polygon = [&](const Polygon& poly) { add_polygon(m.ground, poly, static_fd); };
  const double w = s.workspace.width, h = s.workspace.height, t = def_.wall_thickness;
  add_static_polygon({{-t, -t}, {w + t, -t}, {w + t, 0}, {-t, 0}});
  add_static_polygon({{-t, h}, {w + t, h}, {w + t, h + t}, {-t, h + t}});
  add_static_polygon({{-t, 0}, {0, 0}, {0, h}, {-t, h}});
  add_static_polygon({{w, 0}, {w + t, 0}, {w + t, h}, {w, h}});
  for (const Polygon& o : s.obstacles) add_static_polygon(o);

  b2BodyDef od;
  od.type = b2_dynamicBody;
  od.position = to_b2(s.start.position());
  od.angle = static_cast<float>(s.start.theta);
  od.bullet = true;  // robots must never tunnel into M
  m.object = m.world.CreateBody(&od);
  const double area_m2 = geom::signed_area(s.object.vertices) * m.k * m.k;
  b2FixtureDef object_fd;
  object_fd.density = static_cast<float>(def_.object_mass / area_m2);
  object_fd.friction = static_cast<float>(def_.object_contact_friction);
  object_fd.restitution = static_cast<float>(def_.object_restitution);
  object_fd.userData.pointer = tag(Tag::Object);
  add_polygon(m.object, s.object.vertices, object_fd);
  // Floor friction: Coulomb force μ m g, and the torque of that friction
  // spread uniformly under M's footprint.
  b2FrictionJointDef fj;
  fj.Initialize(m.ground, m.object, m.object->GetWorldCenter());
  const double normal = def_.object_mass * def_.gravity;
  fj.maxForce = static_cast<float>(def_.object_floor_friction * normal);
  fj.maxTorque = static_cast<float>(def_.object_floor_friction * normal * geom::mean_radius(s.object.vertices) * m.k);
  // The joint ties M to the ground body, which also holds the walls and
  // obstacles; Box2D skips collisions between jointed bodies unless told.
  fj.collideConnected = true;
  m.world.CreateJoint(&fj);
}

PhysicsWorld::~PhysicsWorld() = default;

bool PhysicsWorld::add_robot(std::uint16_t id, const Vec2& spawn) {
  Impl& m = *impl_;
  if (m.robots.count(id)) return false;
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position.Set(static_cast<float>(spawn.x() * m.k), static_cast<float>(spawn.y() * m.k));
  bd.linearDamping = static_cast<float>(def_.robot_linear_damping);
  bd.angularDamping = static_cast<float>(def_.robot_angular_damping);
  bd.bullet = true;
  b2Body* body = m.world.CreateBody(&bd);
  b2CircleShape circle;
  const double r = 0.5 * def_.robot_diameter * m.k;
  circle.m_radius = static_cast<float>(r);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = static_cast<float>(def_.robot_mass / (geom::kPi * r * r));
  fd.friction = static_cast<float>(def_.robot_friction);
  fd.restitution = 0.0f;  // the thesis keeps bounces out
  fd.userData.pointer = tag(Tag::Robot, id);
  body->CreateFixture(&fd);
  m.robots[id].body = body;
  return true;
}

void PhysicsWorld::mark_lost(std::uint16_t id) {
  auto it = impl_->robots.find(id);
  if (it == impl_->robots.end()) return;
  it->second.lost = true;
  it->second.commanded = false;
}

bool PhysicsWorld::has_robot(std::uint16_t id) const { return impl_->robots.count(id) != 0; }

bool PhysicsWorld::is_lost(std::uint16_t id) const {
  auto it = impl_->robots.find(id);
  return it != impl_->robots.end() && it->second.lost;
}

std::vector<std::uint16_t> PhysicsWorld::robot_ids() const {
  std::vector<std::uint16_t> ids;
  for (const auto& [id, r] : impl_->robots) ids.push_back(id);
  return ids;
}

CommandError PhysicsWorld::set_command(std::uint16_t id, const Vec2& force, std::uint8_t flags) {
  auto it = impl_->robots.find(id);
  if (it == impl_->robots.end()) return CommandError::UnknownRobot;
  if (it->second.lost) return CommandError::LostRobot;
  if (!std::isfinite(force.x()) || !std::isfinite(force.y())) return CommandError::NotFinite;
  const double limit = def_.robot_max_force * ((flags & command_flags::kBoost) ? def_.robot_boost_factor : 1.0);
  if (force.norm() > limit * (1.0 + 1e-4)) return CommandError::OverLimit;
  it->second.commanded = true;
  it->second.force = b2Vec2(static_cast<float>(force.x()), static_cast<float>(force.y()));
  it->second.flags = flags;
  return CommandError::None;
}

void PhysicsWorld::step() {
  Impl& m = *impl_;
  const float dt = static_cast<float>(def_.time_step);
  for (auto& [id, r] : m.robots) {  // std::map: ascending id, a fixed order
    if (!r.commanded) continue;
    // The drive carries the command out with its error; the limit was
    // checked on the command (set_command), as a real drive is told it.
    const Vec2 f = noise::carried_out(def_.noise_seed, def_.force_noise, steps_, id, {r.force.x, r.force.y});
    r.body->ApplyForceToCenter(b2Vec2(static_cast<float>(f.x()), static_cast<float>(f.y())), true);
    // The spin of the avoiding behaviour: a wheel torque towards spin_rate,
    // limited to what the drive's force can produce at the rim.
    const float target = (r.flags & command_flags::kSpin) ? static_cast<float>(def_.robot_spin_rate) : 0.0f;
    const float inertia = r.body->GetInertia();
    const float max_torque = static_cast<float>(def_.robot_max_force * 0.5 * def_.robot_diameter * m.k);
    const float torque = std::clamp(inertia * (target - r.body->GetAngularVelocity()) / dt, -max_torque, max_torque);
    r.body->ApplyTorque(torque, true);
    r.commanded = false;
  }
  m.recorder.events.clear();
  m.world.Step(dt, def_.velocity_iterations, def_.position_iterations);
  ++steps_;
}

namespace {
BodyState read_body(const b2Body* b, double px_per_m) {
  BodyState s;
  const b2Vec2 p = b->GetPosition();
  const b2Vec2 v = b->GetLinearVelocity();
  s.position = {p.x * px_per_m, p.y * px_per_m};
  s.theta = b->GetAngle();
  s.velocity = {v.x * px_per_m, v.y * px_per_m};
  s.omega = b->GetAngularVelocity();
  return s;
}
}  // namespace

BodyState PhysicsWorld::object() const { return read_body(impl_->object, def_.px_per_metre); }

BodyState PhysicsWorld::robot(std::uint16_t id) const {
  auto it = impl_->robots.find(id);
  if (it == impl_->robots.end()) throw std::out_of_range("no robot " + std::to_string(id));
  return read_body(it->second.body, def_.px_per_metre);
}

const std::vector<Contact>& PhysicsWorld::contacts() const { return impl_->recorder.events; }

std::uint64_t PhysicsWorld::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto mix = [&h](double v, double quantum) {
    const auto q = static_cast<std::int64_t>(std::llround(v / quantum));
    for (int i = 0; i < 8; ++i) {
      h ^= static_cast<std::uint64_t>((q >> (8 * i)) & 0xFF);
      h *= 1099511628211ull;
    }
  };
  auto mix_body = [&](const BodyState& b) {
    mix(b.position.x(), 1e-3);
    mix(b.position.y(), 1e-3);
    mix(b.theta, 1e-5);
    mix(b.velocity.x(), 1e-3);
    mix(b.velocity.y(), 1e-3);
  };
  mix_body(object());
  for (const auto& [id, r] : impl_->robots) mix_body(read_body(r.body, def_.px_per_metre));
  mix(static_cast<double>(steps_), 1.0);
  return h;
}

}  // namespace rp::physics
