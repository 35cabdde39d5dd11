#include "rigorpush/controller/fleet.hpp"

#include "rigorpush/controller/team_sizing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace rp::controller {

using geom::Vec2;

Fleet::Fleet(const scenario::Scenario& s) : scenario_(s) {}

std::vector<Vec2> Fleet::spawn_slots(const scenario::Scenario& s, std::size_t count) {
  const double d = s.robots.diameter;
  const double pitch = 1.5 * d;
  const Vec2 h = s.robots.entrance;
  const geom::Polygon m = geom::transform(s.object.vertices, s.start);
  auto free = [&](const Vec2& p) {
    if (p.x() < d || p.y() < d || p.x() > s.workspace.width - d || p.y() > s.workspace.height - d) return false;
    for (const auto& o : s.obstacles) {
      if (geom::point_in_convex(p, o) || geom::distance_point_boundary(p, o) < d) return false;
    }
    // Outside M's buffer zone (where the team will work) with a diameter to
    // spare, so no robot starts in the way of another's taxiing path.
    return !geom::point_in_convex(p, m) && geom::distance_point_boundary(p, m) >= s.buffer() + d;
  };
  // Rings of a square lattice around h, each ring sorted by distance and
  // then angle, so the nearest free places are taken first.
  std::vector<Vec2> slots;
  for (int ring = 0; slots.size() < count && ring < 200; ++ring) {
    std::vector<std::pair<int, int>> cells;
    for (int i = -ring; i <= ring; ++i) {
      for (int j = -ring; j <= ring; ++j) {
        if (std::max(std::abs(i), std::abs(j)) == ring) cells.emplace_back(i, j);
      }
    }
    std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) {
      const int da = a.first * a.first + a.second * a.second, db = b.first * b.first + b.second * b.second;
      if (da != db) return da < db;
      return std::atan2(a.second, a.first) < std::atan2(b.second, b.first);
    });
    for (const auto& [i, j] : cells) {
      const Vec2 p = h + Vec2{i * pitch, j * pitch};
      if (free(p)) slots.push_back(p);
      if (slots.size() >= count) break;
    }
  }
  return slots;
}

const Member& Fleet::register_robot(std::uint16_t id, const std::vector<Vec2>& occupied) {
  auto it = members_.find(id);
  if (it != members_.end()) return it->second;
  Member m;
  m.id = id;
  if (started_) {
    m.specialty = m.dealt = least_staffed();
    // First slot near the entrance that no robot stands on now.
    const auto slots = spawn_slots(scenario_, members_.size() + occupied.size() + 16);
    m.spawn = slots.empty() ? scenario_.robots.entrance : slots.back();
    for (const Vec2& s : slots) {
      const bool taken = std::any_of(occupied.begin(), occupied.end(),
                                     [&](const Vec2& o) { return (o - s).norm() < 1.2 * scenario_.robots.diameter; });
      if (!taken) {
        m.spawn = s;
        break;
      }
    }
    ++revision_;
  }
  return members_.emplace(id, m).first->second;
}

void Fleet::start(std::uint32_t seed) {
  const auto slots = spawn_slots(scenario_, members_.size());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15 * scenario_.robots.diameter, 0.15 * scenario_.robots.diameter);
  // Dealt in turn, pusher, left, right, skipping a specialty whose quota is
  // full: the thesis's balanced deal where the quotas are a third each.
  const TeamSizes sizes = size_teams(force_needs(scenario_), static_cast<int>(members_.size()));
  std::array<int, 3> left{sizes.pushers, sizes.left, sizes.right};
  std::size_t k = 0, turn = 0;
  for (auto& [id, m] : members_) {  // ascending id
    for (std::size_t tries = 0; tries < left.size() && left[turn % left.size()] <= 0; ++tries) ++turn;
    --left[turn % left.size()];
    m.specialty = m.dealt = kSpecialties[turn++ % kSpecialties.size()];
    m.spawn = k < slots.size() ? slots[k] : scenario_.robots.entrance;
    const double jx = jitter(rng), jy = jitter(rng);  // drawn in id order, so reproducible
    m.spawn += Vec2{jx, jy};
    ++k;
  }
  started_ = true;
  ++revision_;
}

void Fleet::set_specialty(std::uint16_t id, Specialty s) {
  auto it = members_.find(id);
  if (it == members_.end() || it->second.specialty == s) return;
  it->second.specialty = s;
  ++revision_;
}

void Fleet::redeal(std::uint16_t id, Specialty s) {
  auto it = members_.find(id);
  if (it == members_.end()) return;
  it->second.dealt = s;
  set_specialty(id, s);
}

std::optional<Specialty> Fleet::mark_lost(std::uint16_t id) {
  auto it = members_.find(id);
  if (it == members_.end() || it->second.lost) return std::nullopt;
  it->second.lost = true;
  ++revision_;
  return it->second.specialty;
}

const Member* Fleet::find(std::uint16_t id) const {
  auto it = members_.find(id);
  return it == members_.end() ? nullptr : &it->second;
}

int Fleet::active_count(Specialty s) const {
  int n = 0;
  for (const auto& [id, m] : members_) n += (!m.lost && m.specialty == s) ? 1 : 0;
  return n;
}

std::optional<Specialty> Fleet::missing_specialty() const {
  for (Specialty s : kSpecialties) {
    if (active_count(s) == 0) return s;
  }
  return std::nullopt;
}

Specialty Fleet::least_staffed() const {
  Specialty best = Specialty::Pusher;
  for (Specialty s : kSpecialties) {
    if (active_count(s) < active_count(best)) best = s;
  }
  return best;
}

}  // namespace rp::controller
