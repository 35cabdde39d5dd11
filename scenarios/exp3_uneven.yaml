# Experiment 3 (thesis §5.3): a pentagon with no right angle (corners 83°,
# 104°, 104°, 133°, 116°), smallest enclosing circle 120 px. The lines from C
# to the balance points are never perpendicular to M's edges. The goal
# heading is 60° from the start, so M rotates on the way.
name: exp3_uneven
workspace: {width: 1000, height: 800}
obstacles:
  - [[380, 0], [440, 0], [440, 420], [380, 420]]      # wall from the floor
  - [[650, 560], [820, 560], [820, 620], [650, 620]]  # shelf near the goal
object:
  vertices: [[-58.38, -23.23], [34.74, -39.55], [56.82, 10.37], [20.34, 39.17], [-42.06, 29.57]]
start: {x: 160, y: 160, theta: 0}
goal:  {x: 820, y: 300, theta: 60}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
