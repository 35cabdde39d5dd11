name: bad_nonconvex
workspace: {width: 1000, height: 800}
obstacles:
  - [[300, 0], [360, 0], [330, 100], [360, 450], [300, 450]]
object:
  vertices: [[-50, -33], [50, -33], [50, 33], [-50, 33]]
start: {x: 150, y: 150, theta: 0}
goal:  {x: 850, y: 150, theta: 0}
robots: {count: 3, diameter: 10, entrance: {x: 40, y: 40}}
planner: {grid_spacing: 10, angle_step: 10}
