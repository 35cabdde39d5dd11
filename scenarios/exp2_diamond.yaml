# Experiment 2 (thesis §5.2): a square standing on a corner (a diamond),
# smallest enclosing circle 100 px. Every ray of the stabilizer tool meets a
# corner, so the balance points come from the vertex rule of Figure 19, and
# the pusher's and an adjuster's balance points fall on one edge. One
# rotation (90°: the same outline, a new frame).
name: exp2_diamond
workspace: {width: 1000, height: 800}
obstacles:
  - [[300, 0], [360, 0], [360, 450], [300, 450]]      # wall from the floor
  - [[600, 350], [660, 350], [660, 800], [600, 800]]  # wall from the ceiling
object:
  vertices: [[0, -50], [50, 0], [0, 50], [-50, 0]]
start: {x: 150, y: 150, theta: 0}
goal:  {x: 850, y: 150, theta: 90}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
