# Experiment 6 (thesis §5.6): a maze of gaps that alternate between walls and
# shelves. M is a 100 x 40 bar (M' 160 x 100, smallest enclosing circle of M
# 108 px); each 130 px gap lets M' through only with its long side along the
# way, so M turns before every gap: at least four rotations.
name: exp6_maze
workspace: {width: 1000, height: 800}
obstacles:
  - [[250, 170], [280, 170], [280, 800], [250, 800]]  # wall A, gap y 40-170 at the floor
  - [[250, 0], [280, 0], [280, 40], [250, 40]]
  - [[280, 300], [400, 300], [400, 330], [280, 330]]  # shelf B, gap x 400-530
  - [[530, 300], [1000, 300], [1000, 330], [530, 330]]
  - [[600, 330], [630, 330], [630, 420], [600, 420]]  # wall C, gap y 420-550
  - [[600, 550], [630, 550], [630, 800], [600, 800]]
  - [[630, 600], [750, 600], [750, 630], [630, 630]]  # shelf D, gap x 750-880
  - [[880, 600], [1000, 600], [1000, 630], [880, 630]]
object:
  vertices: [[-50, -20], [50, -20], [50, 20], [-50, 20]]
start: {x: 125, y: 400, theta: 90}
goal:  {x: 815, y: 720, theta: 90}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 760}}
planner: {grid_spacing: 10, angle_step: 10}
