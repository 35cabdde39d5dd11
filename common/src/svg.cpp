#include "rigorpush/common/svg.hpp"

#include <cstdio>

namespace rp::svg {

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

WorkspaceSvg::WorkspaceSvg(const scenario::Scenario& s, const std::string& title) : height_(s.workspace.height) {
  const double w = s.workspace.width + 2 * margin_, h = s.workspace.height + 2 * margin_;
  o_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w, 0) << "\" height=\"" << num(h, 0)
     << "\" viewBox=\"0 0 " << num(w, 0) << " " << num(h, 0) << "\">\n";
  o_ << "<title>" << title << "</title>\n";
  o_ << "<rect x=\"" << x(0) << "\" y=\"" << y(s.workspace.height) << "\" width=\"" << num(s.workspace.width)
     << "\" height=\"" << num(s.workspace.height) << "\" fill=\"white\" stroke=\"black\"/>\n";
  for (const auto& obs : s.obstacles) polygon(obs, "fill=\"#9a9a9a\" stroke=\"#555\"");
}

void WorkspaceSvg::polygon(const geom::Polygon& p, const std::string& style) {
  o_ << "<polygon points=\"";
  for (const geom::Vec2& v : p) o_ << x(v.x()) << "," << y(v.y()) << " ";
  o_ << "\" " << style << "/>\n";
}

void WorkspaceSvg::polyline(const std::vector<geom::Vec2>& points, const std::string& style) {
  if (points.empty()) return;
  o_ << "<polyline points=\"";
  for (const geom::Vec2& v : points) o_ << x(v.x()) << "," << y(v.y()) << " ";
  o_ << "\" " << style << "/>\n";
}

void WorkspaceSvg::circle(const geom::Vec2& c, double r, const std::string& style) {
  o_ << "<circle cx=\"" << x(c.x()) << "\" cy=\"" << y(c.y()) << "\" r=\"" << num(r) << "\" " << style << "/>\n";
}

void WorkspaceSvg::text(const geom::Vec2& p, const std::string& t, int font_size) {
  o_ << "<text x=\"" << x(p.x()) << "\" y=\"" << y(p.y()) << "\" font-family=\"sans-serif\" font-size=\"" << font_size
     << "\">" << t << "</text>\n";
}

void WorkspaceSvg::start_goal(const geom::Pose& start, const geom::Pose& goal) {
  circle(start.position(), 4, "fill=\"#2a9d3a\"");
  circle(goal.position(), 4, "fill=\"#d62728\"");
}

std::string WorkspaceSvg::finish() {
  o_ << "</svg>\n";
  return o_.str();
}

}  // namespace rp::svg
