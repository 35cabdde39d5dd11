#pragma once
// A scenario's workspace as an SVG drawing: the frame every plot of a path
// shares (workspace, obstacles, start and goal), in scenario px with y up.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace rp::svg {

/// Fixed-point number for SVG attributes.
std::string num(double v, int decimals = 1);

class WorkspaceSvg {
 public:
  /// Opens the drawing and draws the workspace border and obstacles.
  WorkspaceSvg(const scenario::Scenario& s, const std::string& title);
  /// A polygon in scenario px; style is SVG attribute text, e.g. fill="none".
  void polygon(const geom::Polygon& p, const std::string& style);
  void polyline(const std::vector<geom::Vec2>& points, const std::string& style);
  void circle(const geom::Vec2& c, double r, const std::string& style);
  /// Text whose baseline starts at p (scenario px).
  void text(const geom::Vec2& p, const std::string& text, int font_size = 14);
  /// Draws the start (green) and goal (red) markers.
  void start_goal(const geom::Pose& start, const geom::Pose& goal);
  /// Closes the drawing; call once.
  std::string finish();

 private:
  std::string x(double px) const { return num(px + margin_); }
  std::string y(double py) const { return num(height_ - py + margin_); }
  double height_;
  double margin_ = 10.0;
  std::ostringstream o_;
};

}  // namespace rp::svg
