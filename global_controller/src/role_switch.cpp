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

}  // namespace rp::controller
