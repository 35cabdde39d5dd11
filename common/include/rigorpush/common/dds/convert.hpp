#pragma once
// IDL <-> core conversions of the types every boundary shares. Node-specific
// conversions live beside each node, one place per boundary.

#include "rigorpush/common/geometry.hpp"

#include <rigorpush.h>

namespace rp::dds {

inline geom::Vec2 from_msg(const msg::Vec2& v) { return {v.x(), v.y()}; }
inline msg::Vec2 to_msg(const geom::Vec2& v) {
  msg::Vec2 m;
  m.x(static_cast<float>(v.x()));
  m.y(static_cast<float>(v.y()));
  return m;
}
inline geom::Pose from_msg(const msg::Pose2D& p) { return {p.x(), p.y(), p.theta()}; }
inline msg::Pose2D to_msg(const geom::Pose& p) {
  msg::Pose2D m;
  m.x(p.x);
  m.y(p.y);
  m.theta(p.theta);
  return m;
}

}  // namespace rp::dds
