#pragma once
// Registered robots, their specialties and spawn points.
//
// Specialties are balanced: the team registered before the start is dealt
// pusher, left adjuster, right adjuster in ascending id order (so a run is
// reproducible whatever order the processes registered in); a robot joining
// later takes the specialty with the fewest members.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rp::controller {

struct Member {
  std::uint16_t id = 0;
  std::optional<Specialty> specialty;  ///< the one it holds now; empty until the team is dealt
  std::optional<Specialty> dealt;      ///< the one it was dealt (role_switch.hpp may lend it out)
  geom::Vec2 spawn{0, 0};
  bool lost = false;
};

class Fleet {
 public:
  explicit Fleet(const scenario::Scenario& s);

  /// Registers a robot (idempotent). Before start() it waits for the deal;
  /// after it, it gets a specialty and a spawn point not occupied by any of
  /// `occupied` (robot positions, px).
  const Member& register_robot(std::uint16_t id, const std::vector<geom::Vec2>& occupied = {});
  /// Deals specialties and spawn points to everyone registered so far. The
  /// seed jitters each spawn point by up to 0.15 robot diameters, so runs
  /// with different seeds differ while one seed always gives one run.
  void start(std::uint32_t seed);
  bool started() const { return started_; }
  /// Robot `id` holds specialty `s` from now on (a switch on the fly).
  void set_specialty(std::uint16_t id, Specialty s);
  /// Robot `id` is dealt specialty `s` anew (a new deal for a reposition).
  void redeal(std::uint16_t id, Specialty s);
  /// Marks a robot lost; returns its specialty.
  std::optional<Specialty> mark_lost(std::uint16_t id);

  const Member* find(std::uint16_t id) const;
  const std::map<std::uint16_t, Member>& members() const { return members_; }
  std::size_t size() const { return members_.size(); }
  int active_count(Specialty s) const;
  /// A specialty that has no active member left, if any.
  std::optional<Specialty> missing_specialty() const;
  std::uint32_t revision() const { return revision_; }

  /// Candidate spawn points near the entrance h, nearest first, each at
  /// least 1.5 robot diameters from the others, clear of obstacles, walls
  /// and M's start. Deterministic for a scenario.
  static std::vector<geom::Vec2> spawn_slots(const scenario::Scenario& s, std::size_t count);

 private:
  Specialty least_staffed() const;

  const scenario::Scenario& scenario_;
  std::map<std::uint16_t, Member> members_;
  bool started_ = false;
  std::uint32_t revision_ = 0;
};

}  // namespace rp::controller
