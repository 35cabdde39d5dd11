# Planner benchmark workspace (issue 3): 1000 x 800 px, ten convex obstacles
# of mixed shapes; M a 100 x 66 box (M' 160 x 126 with the default buffer)
# that starts upright and must turn to pass the 155 px gap in the wall.
name: bench_1000x800
workspace: {width: 1000, height: 800}
obstacles:
  - [[250, 0], [290, 0], [290, 290], [250, 290]]                  # wall from the floor
  - [[250, 445], [290, 445], [290, 800], [250, 800]]              # wall from the ceiling: 155 px gap
  - [[420, 120], [520, 80], [560, 180], [460, 220]]               # tilted block
  - [[420, 600], [490, 560], [540, 650], [470, 700]]              # tilted block
  - [[600, 400], [700, 400], [650, 480]]                          # triangle
  - [[640, 0], [680, 0], [680, 150], [640, 150]]                  # post from the floor
  - [[800, 560], [840, 540], [880, 580], [860, 640], [810, 630]]  # pentagon
  - [[600, 720], [700, 740], [680, 800], [590, 800]]              # wedge from the ceiling
  - [[850, 250], [960, 250], [960, 290], [850, 290]]              # shelf
  - [[380, 720], [420, 720], [420, 760], [380, 760]]              # small post
object:
  vertices: [[-50, -33], [50, -33], [50, 33], [-50, 33]]
start: {x: 120, y: 400, theta: 90}
goal:  {x: 900, y: 120, theta: 0}
robots: {count: 12, diameter: 10, entrance: {x: 40, y: 40}}
planner: {grid_spacing: 10, angle_step: 10}
