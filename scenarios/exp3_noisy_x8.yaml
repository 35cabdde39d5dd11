# Experiment 3 (exp3_uneven) under eight times exp3_noisy's noise (issue 17):
# a camera that errs by 4 px on each coordinate and 2° on M's heading, and
# drives within 40%. Where rigor breaks: at 12 robots the push deviation
# passes 2% of M's diameter here (2.3%, 5 seeds) and not at four times
# (1.9%); the camera's share alone does it (2.2%), the drives' alone does
# not (1.1%). docs/results.md "Repeatability and noise".
name: exp3_noisy_x8
workspace: {width: 1000, height: 800}
obstacles:
  - [[380, 0], [440, 0], [440, 420], [380, 420]]      # wall from the floor
  - [[650, 560], [820, 560], [820, 620], [650, 620]]  # shelf near the goal
object:
  vertices: [[-58.38, -23.23], [34.74, -39.55], [56.82, 10.37], [20.34, 39.17], [-42.06, 29.57]]
start: {x: 160, y: 160, theta: 0}
goal:  {x: 820, y: 300, theta: 60}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}, force_noise: 0.4}
planner: {grid_spacing: 10, angle_step: 10}
sensing: {position_noise: 4, heading_noise: 2}
