# The entrance (40, 30) walled in by four obstacles and the workspace edge:
# the robots could never reach M, so validation refuses the file.
name: walled_in
workspace: {width: 1000, height: 800}
obstacles:
  - [[10, 60], [100, 60], [100, 80], [10, 80]]
  - [[80, 0], [100, 0], [100, 60], [80, 60]]
  - [[0, 0], [10, 0], [10, 80], [0, 80]]
  - [[10, 0], [80, 0], [80, 5], [10, 5]]
object:
  vertices: [[-48, -36], [48, -36], [48, 36], [-48, 36]]
start: {x: 400, y: 400, theta: 0}
goal:  {x: 800, y: 400, theta: 0}
robots: {count: 3, diameter: 10, entrance: {x: 40, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
