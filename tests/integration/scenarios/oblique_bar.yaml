# The issue-12 long bar through a gap with the push rule turned off: the plan
# turns the bar to 150° and pushes it 10 px north with its edges 30° off
# the push direction, where the realignment never ends. The stall detector
# must notice, and the run recover or fail with the stall named, long
# before its step limit.
name: oblique_bar
workspace: {width: 1400, height: 1000}
obstacles:
  - [[650, 0], [750, 0], [750, 400], [650, 400]]
  - [[650, 620], [750, 620], [750, 1000], [650, 1000]]
object:
  vertices: [[-100, -20], [100, -20], [100, 20], [-100, 20]]
start: {x: 300, y: 500, theta: 90}
goal:  {x: 1100, y: 500, theta: 90}
robots: {count: 3, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10, push_obliquity: 180}
