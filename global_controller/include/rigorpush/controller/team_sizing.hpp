#pragma once
// Force-aware teams (issue 13): how much force M needs, how many pushers
// give it, and whether a team can move M at all. The estimate only sizes
// the teams; the physics server stays the judge of what moves.
// Units: N, kg, m/s (SI, as the forces are) unless a name says px.

#include "rigorpush/common/scenario.hpp"

#include <optional>
#include <string>

namespace rp::controller {

/// The pushers' share of MAX_SPEED while a realignment or reorientation is
/// under way, so the adjusters' correction is not outrun.
inline constexpr double kCorrectingSpeedShare = 0.3;

/// The fastest a push cruises, as a share of MAX_SPEED: an adjuster riding
/// beside M at the cruise speed must still close on M's side at the
/// correcting pace, and its own speed is at most MAX_SPEED, so the cruise is
/// √(1 − 0.3²) = 0.95 of it.
double top_cruise_share();

/// Cruise speed of a push the sizing plans for, px/s: the top cruise.
double cruise_speed(const scenario::Scenario& s);

struct ForceNeeds {
  double slide = 0.0;        ///< N: Coulomb floor friction on M, μ·m·g
  double accelerate = 0.0;   ///< N: what takes M to cruise speed within a robot diameter
  double per_pusher = 10.0;  ///< N: what one pusher has left after its own rolling resistance at cruise
  int min_pushers = 1;       ///< pushers that together beat `slide` at all
  int cruise_pushers = 1;    ///< pushers that also give `accelerate`
  double mass = 2.0;         ///< kg, M's
  double run_up = 0.1;       ///< m: the distance M reaches cruise speed in, a robot diameter
  double max_speed = 0.5;    ///< m/s, the robots' MAX_SPEED
  /// N·m a rotation's couple must beat: the floor's friction torque on M
  /// (μ·m·g times M's mean radius, as the physics server's friction joint
  /// holds it) and what spins M up to the couple's pace within a robot
  /// diameter of arc at its farthest point.
  double turn = 0.0;
  double px_per_metre = 100.0;  ///< the scenario's scale, for a couple's levers
};

/// The share of MAX_SPEED a push with `pushers` working pushers cruises at:
/// the speed their force beyond M's friction takes M to within the run-up
/// (v = √(2·run_up·(n·per_pusher − slide)/m)), at most the top cruise, 0
/// when they cannot slide M. A light M's single pusher has the top cruise;
/// a heavy M's pushers go as fast as their force allows.
double cruise_share(const ForceNeeds& f, int pushers);

/// What M needs and what a pusher gives, from the scenario: M's mass and
/// floor friction, the robots' MAX_FORCE, mass and rolling resistance.
ForceNeeds force_needs(const scenario::Scenario& s);

/// Robots a team needs at least: enough pushers to slide M and one
/// adjuster, who serves both sides (specialties switch on the fly).
int min_team(const ForceNeeds& f);

/// The reason a team of `robots` cannot move M, if it cannot: "M needs
/// 53.0 N to slide (18 kg, floor friction 0.3): 6 pusher(s) of 10.0 N and an
/// adjuster, 7 robots; the team has 3 (30.0 N at most)".
std::optional<std::string> too_weak(const scenario::Scenario& s, int robots);

struct TeamSizes {
  int pushers = 0;
  int left = 0;
  int right = 0;
};

/// The specialties a team of `robots` is dealt at the start. A light M gets
/// the thesis's balanced deal (a third each, pushers first); a heavy one
/// gets at least `cruise_pushers` pushers while an adjuster per side is
/// left (at least `min_pushers` while one adjuster is), and the rest split
/// between the sides (left first).
TeamSizes size_teams(const ForceNeeds& f, int robots);

}  // namespace rp::controller
