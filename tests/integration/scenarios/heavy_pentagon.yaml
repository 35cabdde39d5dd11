# A regular pentagon 100 px across at 15 kg: sliding it takes 0.3 * 15 kg *
# 9.81 m/s^2 = 44 N, more than one pusher's 10 N.
name: heavy_pentagon
workspace: {width: 1000, height: 800}
obstacles: []
object:
  vertices: [[0.0, 50.0], [-47.553, 15.451], [-29.389, -40.451], [29.389, -40.451], [47.553, 15.451]]
  mass: 15
start: {x: 200, y: 400, theta: 0}
goal:  {x: 800, y: 400, theta: 0}
robots: {count: 3, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
