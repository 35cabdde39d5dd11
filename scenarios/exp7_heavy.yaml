# Experiment 7 (issue 13, not in the thesis): experiment 1's box and
# workspace, nine times as heavy. Sliding it takes mu*m*g = 0.3 * 18 kg *
# 9.81 = 53.0 N, more than five robots give at MAX_FORCE (10 N): at least six
# must push together, in columns behind the balance point, and the
# rotation's couple must beat a floor friction torque nine times exp1's.
# A team too weak for it (fewer than six pushers and an adjuster each side)
# is refused at the start.
name: exp7_heavy
workspace: {width: 1000, height: 800}
obstacles:
  - [[450, 0], [510, 0], [510, 300], [450, 300]]      # wall from the floor
  - [[450, 445], [510, 445], [510, 800], [450, 800]]  # wall from the ceiling: 145 px gap
  - [[700, 520], [780, 520], [780, 600], [700, 600]]  # block beyond the gap
object:
  vertices: [[-48, -36], [48, -36], [48, 36], [-48, 36]]
  mass: 18
start: {x: 160, y: 160, theta: 90}
goal:  {x: 850, y: 680, theta: 0}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
