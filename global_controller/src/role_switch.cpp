#include "rigorpush/controller/role_switch.hpp"

#include <algorithm>
#include <map>

namespace rp::controller {

bool RoleNeeds::needs(Specialty s) const {
  switch (s) {
    case Specialty::Pusher:
      return pusher;
    case Specialty::LeftAdjuster:
      return left;
    case Specialty::RightAdjuster:
      return right;
  }
  return false;
}

RoleNeeds role_needs(TaskType type, TaskType frame, SubTask sub) {
  RoleNeeds n;
  if (frame == TaskType::Rotate) {
    // The reposition before a rotation already stands the couple at its
    // sides' rest slots; the temporary push is the pushers' work.
    n.pusher = type == TaskType::Rotate && sub == SubTask::TemporaryPush;
    n.left = n.right = !n.pusher;
    return n;
  }
  if (frame != TaskType::Push) return n;
  n.pusher = true;
  if (type != TaskType::Push) return n;
  const bool couple = sub == SubTask::TurnedCw || sub == SubTask::TurnedCcw;
  n.left = couple || sub == SubTask::DriftedLeft;
  n.right = couple || sub == SubTask::DriftedRight;
  return n;
}

std::vector<RoleSwitch> switch_roles(const RoleNeeds& needs, std::vector<RoleHolder> holders) {
  std::sort(holders.begin(), holders.end(), [](const RoleHolder& a, const RoleHolder& b) { return a.id < b.id; });
  std::vector<RoleSwitch> out;
  for (Specialty want : kSpecialties) {
    if (!needs.needs(want)) continue;
    std::map<Specialty, int> count;
    for (const RoleHolder& h : holders) ++count[h.now];
    if (count[want] > 0) continue;
    const RoleHolder* best = nullptr;
    auto better = [&](const RoleHolder& a, const RoleHolder& b) {
      if ((a.dealt == want) != (b.dealt == want)) return a.dealt == want;
      if (count[a.now] != count[b.now]) return count[a.now] > count[b.now];
      return a.id < b.id;
    };
    for (const RoleHolder& h : holders) {
      if (needs.needs(h.now)) continue;
      if (!best || better(h, *best)) best = &h;
    }
    if (!best) continue;
    out.push_back({best->id, want});
    for (RoleHolder& h : holders) {
      if (h.id == best->id) h.now = want;
    }
  }
  return out;
}

std::vector<RoleSwitch> reinforce_couple(std::array<int, 2> short_by, std::vector<FreePusher> pushers,
                                         const std::array<geom::Vec2, 2>& points, int keep_pushers) {
  std::vector<RoleSwitch> out;
  constexpr std::array<Specialty, 2> kSides{Specialty::LeftAdjuster, Specialty::RightAdjuster};
  for (std::size_t side = 0; static_cast<int>(pushers.size()) > keep_pushers && (short_by[0] > 0 || short_by[1] > 0);
       side = 1 - side) {
    if (short_by[side] <= 0) continue;
    const geom::Vec2 at = points[side];
    const auto nearest = std::min_element(pushers.begin(), pushers.end(), [&](const FreePusher& a, const FreePusher& b) {
      const double da = (a.position - at).norm(), db = (b.position - at).norm();
      return da < db || (da == db && a.id < b.id);
    });
    out.push_back({nearest->id, kSides[side]});
    pushers.erase(nearest);
    --short_by[side];
  }
  return out;
}

std::array<Specialty, 3> nearest_deal(const std::array<std::vector<geom::Vec2>, 3>& teams,
                                      const std::array<geom::Vec2, 3>& rest, int min_pushers) {
  std::array<int, 3> perm{0, 1, 2};  // perm[team] = the specialty it takes
  std::array<int, 3> best = perm;
  double best_cost = -1.0;
  auto cost_of = [&](const std::array<int, 3>& p) {
    double c = 0.0;
    for (std::size_t t = 0; t < 3; ++t) {
      for (const geom::Vec2& q : teams[t]) c += (q - rest[static_cast<std::size_t>(p[t])]).norm();
    }
    return c;
  };
  do {
    // The team that takes the pushers' work must be able to do it.
    const auto pushers = std::find(perm.begin(), perm.end(), 0) - perm.begin();
    if (static_cast<int>(teams[static_cast<std::size_t>(pushers)].size()) < min_pushers) continue;
    const double c = cost_of(perm);
    // The identity comes first: only a strictly shorter walk changes the deal.
    if (best_cost < 0.0 || c < best_cost - 1e-6) {
      best_cost = c;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  std::array<Specialty, 3> to{};
  for (std::size_t t = 0; t < 3; ++t) to[t] = kSpecialties[static_cast<std::size_t>(best[t])];
  return to;
}

}  // namespace rp::controller
