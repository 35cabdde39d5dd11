#pragma once
// A running run's progress for the terminal (run_experiment.sh prints it):
// how far M is along its planned path, and what that says about the time
// left. Pure: no DDS, no clock of its own.

#include "rigorpush/common/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rp::controller {

/// M's share of the planned path: the arc length (px) to the point of the
/// path nearest M's centre, over the path's length. It only moves forward:
/// the nearest point is searched from the segment M was last nearest to
/// onwards, so a path passing near its own earlier part never jumps back.
class PathProgress {
 public:
  explicit PathProgress(const std::vector<geom::Pose>& plan);
  /// M's centre now (px); returns the share of the path done, 0..1.
  double update(const geom::Vec2& centre);
  double fraction() const { return fraction_; }
  /// px from M's centre to the nearest path point the last update found.
  double distance() const { return distance_; }

 private:
  std::vector<geom::Vec2> points_;
  std::vector<double> along_;  ///< arc length at each point, px
  std::size_t segment_ = 0;
  double fraction_ = 0.0;
  double distance_ = 0.0;
};

struct Progress {
  std::uint32_t step = 0;
  std::size_t task = 0;   ///< 1-based
  std::size_t tasks = 0;
  double path_fraction = 0.0;  ///< 0..1
  double deviation_px = 0.0;
  double diameter_px = 1.0;  ///< M's, for the deviation as a share
  double steps_per_second = 0.0;
};

/// Seconds left at the present rate, from the steps taken for the share of
/// the path done; negative while that share is too small to say (< 1%).
double eta_seconds(const Progress& p);

/// "step 1234 · task 3/7 · 41% of the path · deviation 0.62% · 812 steps/s · ETA 2 s"
std::string progress_line(const Progress& p);

}  // namespace rp::controller
