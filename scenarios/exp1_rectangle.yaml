# Experiment 1 (thesis §5.1): a rectangular box, 96 x 72 px (smallest
# enclosing circle 120 px, as the thesis's). The rays from C meet its edges
# at right angles, so the balance points sit on the stabilizer axis. M starts
# upright and the 145 px gap in the wall only lets M' (156 x 132) through
# lying down, so the path rotates at least once.
name: exp1_rectangle
workspace: {width: 1000, height: 800}
obstacles:
  - [[450, 0], [510, 0], [510, 300], [450, 300]]      # wall from the floor
  - [[450, 445], [510, 445], [510, 800], [450, 800]]  # wall from the ceiling: 145 px gap
  - [[700, 520], [780, 520], [780, 600], [700, 600]]  # block beyond the gap
object:
  vertices: [[-48, -36], [48, -36], [48, 36], [-48, 36]]
start: {x: 160, y: 160, theta: 90}
goal:  {x: 850, y: 680, theta: 0}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
