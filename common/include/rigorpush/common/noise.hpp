#pragma once
// Seeded, counter-based noise (issue 17): the overhead camera's error on
// what it measures and the drive's error on how a command is carried out.
//
// Every draw is a pure function of (seed, channel, step, id): no generator
// state is carried from sample to sample, so a noisy run is byte-for-byte
// reproducible whatever order samples arrive in, on any transport and any
// number of hosts, and two processes that measure the same thing (the
// physics server telling robot 3 where it is, the controller seeing robot 3)
// draw the same value without talking.
//
// Units: px, radians, time-steps; force_noise is relative (a share of the
// commanded force).

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"

#include <cstdint>

namespace rp::noise {

/// What a draw is for: each is an independent stream.
enum class Channel : std::uint32_t {
  ObjectX = 1,
  ObjectY,
  ObjectTheta,
  RobotX,
  RobotY,
  ForceAlong,
  ForceAcross,
};

/// A standard normal draw, N(0, 1), for (seed, channel, step, id).
double gauss(std::uint64_t seed, Channel channel, std::uint32_t step, std::uint32_t id);

/// The overhead camera: Gaussian error of standard deviation
/// `position_sd` px on each coordinate and `heading_sd` rad on the heading,
/// drawn afresh every time-step. With both 0 it returns the truth.
struct Camera {
  std::uint64_t seed = 1;
  double position_sd = 0.0;  ///< px
  double heading_sd = 0.0;   ///< rad

  /// The scenario's camera (sensing.*) for a run's `seed`: every process
  /// that sees through it makes it here, so they all draw alike.
  static Camera of(const scenario::Scenario& s, std::uint64_t seed) {
    return {seed, s.sensing.position_noise, s.sensing.heading_noise};
  }
  bool exact() const { return position_sd == 0.0 && heading_sd == 0.0; }
  /// M's pose as the camera sees it at step `step`.
  geom::Pose object(std::uint32_t step, const geom::Pose& truth) const;
  /// Robot `id`'s position as the camera sees it at step `step`.
  geom::Vec2 robot(std::uint32_t step, std::uint16_t id, const geom::Vec2& truth) const;
};

/// The force a drive puts on the floor when told `commanded` (N): off by
/// relative standard deviation `force_sd` along the command (wheels slip or
/// overshoot) and as much across it (the push goes a little astray), drawn
/// for robot `id` at step `step`. With force_sd 0 it is the command.
geom::Vec2 carried_out(std::uint64_t seed, double force_sd, std::uint32_t step, std::uint16_t id,
                       const geom::Vec2& commanded);

}  // namespace rp::noise
