# The corridor (scenarios/corridor.yaml) under exp3_noisy's noise: a camera
# off by 0.5 px and 0.25°, drives off by 5%. For the noise tests.
name: corridor_noisy
workspace: {width: 1000, height: 800}
obstacles:
  - [[300, 0], [360, 0], [360, 450], [300, 450]]     # wall from the floor
  - [[600, 350], [660, 350], [660, 800], [600, 800]] # wall from the ceiling
object:
  vertices: [[-50, -33], [50, -33], [50, 33], [-50, 33]]
start: {x: 150, y: 150, theta: 0}
goal:  {x: 850, y: 150, theta: 0}
robots: {count: 3, diameter: 10, entrance: {x: 40, y: 40}, force_noise: 0.05}
planner: {grid_spacing: 10, angle_step: 10}
sensing: {position_noise: 0.5, heading_noise: 0.25}
