#pragma once
// The path monitor's thresholds and the speed policy's shares, in one
// struct (the policy reads the monitor's thresholds too). Units: px,
// radians, steps, shares of MAX_SPEED.

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/team_sizing.hpp"

namespace rp::controller {

struct MonitorParams {
  double align_epsilon = 0.5;       ///< px lateral offset that starts a realignment
  double orient_epsilon = 0.0087;   ///< rad heading error that starts a reorientation
  double release_fraction = 0.3;    ///< a sub-task ends when its error falls below this share of its threshold
  double rotation_recentre = 10.0;  ///< px from p_i that starts the temporary push
  /// px C may be off p_i when a rotation ends: the next push starts there.
  double rotation_end_offset = 1.0;
  double push_end_tolerance = 0.5;  ///< px
  /// px of lateral drift at which a realignment's pushers stand still: three
  /// ε, but within three quarters of the push bound (from_scenario).
  double push_stop_lateral = 1.5;
  /// px from the goal the path's last task may leave C at; beyond it one
  /// re-centring push follows (from_scenario: the last push's own end
  /// window, hypot(push_end_tolerance, align_epsilon)).
  double final_tolerance = 0.71;
  /// px: three quarters of the final-error bound (1% of M's diameter). A
  /// last push whose correcting side cannot slide M at rest ends within it.
  double final_window = 0.9;
  double angle_tolerance = 0.0087;  ///< rad
  /// rad/s²: how fast the floor's friction torque alone stops M spinning
  /// (μ g r̄ / k², from_scenario); 0: unknown, a couple never lets go early.
  double spin_decel = 0.0;
  double slow_distance = 30.0;      ///< px before a segment end where the pushers slow down
  double min_speed_scale = 0.1;     ///< slowest push, as a share of MAX_SPEED
  /// Pushers' share while a realignment or reorientation is under way, so
  /// the adjusters' correction is not outrun.
  double correcting_speed_scale = kCorrectingSpeedShare;
  /// Rotating adjusters' top speed as a share of MAX_SPEED, and the
  /// remaining turn (rad) below which they slow down towards min_speed_scale.
  double rotate_speed_scale = 0.5;
  double rotate_slow_angle = 0.35;
  int ready_timeout_steps = 1200;
  /// What M needs and a pusher gives (team_sizing.hpp): a push works with
  /// `cruise_pushers` a balance point and cruises at what its workers'
  /// force allows; a new deal keeps at least `min_pushers` in the pushers'
  /// team.
  ForceNeeds force;
  /// Steps between two members of a team setting off in a reposition (one
  /// diameter apart at MAX_SPEED): a whole team going round M at once jams
  /// the lane and squeezes its inner members into M.
  int reposition_interval_steps = 12;
  double robot_diameter = 10.0;
  double settle_speed = 0.2;  ///< px/s: M counts as at rest below this
  int settle_max_steps = 240;

  static MonitorParams from_scenario(const scenario::Scenario& s);
};

}  // namespace rp::controller
