# Experiment 3 (exp3_uneven) under noise (issue 17): an overhead camera that
# errs by 0.5 px on each coordinate and 0.25° on M's heading, and drives that
# carry a command out within 5% (along it and across it), all Gaussian,
# drawn afresh every time-step from the run's seed.
name: exp3_noisy
workspace: {width: 1000, height: 800}
obstacles:
  - [[380, 0], [440, 0], [440, 420], [380, 420]]      # wall from the floor
  - [[650, 560], [820, 560], [820, 620], [650, 620]]  # shelf near the goal
object:
  vertices: [[-58.38, -23.23], [34.74, -39.55], [56.82, 10.37], [20.34, 39.17], [-42.06, 29.57]]
start: {x: 160, y: 160, theta: 0}
goal:  {x: 820, y: 300, theta: 60}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}, force_noise: 0.05}
planner: {grid_spacing: 10, angle_step: 10}
sensing: {position_noise: 0.5, heading_noise: 0.25}
