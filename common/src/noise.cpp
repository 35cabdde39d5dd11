#include "rigorpush/common/noise.hpp"

#include <cmath>

namespace rp::noise {

namespace {
// SplitMix64's finaliser: a bijective mix whose every output bit depends on
// every input bit, so consecutive counters give independent-looking words.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A uniform in (0, 1]: 53 random bits, never 0 (Box-Muller takes its log).
double unit(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53; }
}  // namespace

double gauss(std::uint64_t seed, Channel channel, std::uint32_t step, std::uint32_t id) {
  const std::uint64_t key =
      mix(mix(mix(seed) ^ static_cast<std::uint64_t>(channel)) ^ ((static_cast<std::uint64_t>(step) << 32) | id));
  const double u1 = unit(mix(key)), u2 = unit(mix(key ^ 0x5851f42d4c957f2dULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * geom::kPi * u2);
}

geom::Pose Camera::object(std::uint32_t step, const geom::Pose& truth) const {
  if (exact()) return truth;
  return {truth.x + position_sd * gauss(seed, Channel::ObjectX, step, 0),
          truth.y + position_sd * gauss(seed, Channel::ObjectY, step, 0),
          truth.theta + heading_sd * gauss(seed, Channel::ObjectTheta, step, 0)};
}

geom::Vec2 Camera::robot(std::uint32_t step, std::uint16_t id, const geom::Vec2& truth) const {
  if (position_sd == 0.0) return truth;
  return truth + position_sd * geom::Vec2(gauss(seed, Channel::RobotX, step, id), gauss(seed, Channel::RobotY, step, id));
}

geom::Vec2 carried_out(std::uint64_t seed, double force_sd, std::uint32_t step, std::uint16_t id,
                       const geom::Vec2& commanded) {
  if (force_sd == 0.0) return commanded;
  const geom::Vec2 across(-commanded.y(), commanded.x());
  return commanded * (1.0 + force_sd * gauss(seed, Channel::ForceAlong, step, id)) +
         across * (force_sd * gauss(seed, Channel::ForceAcross, step, id));
}

}  // namespace rp::noise
