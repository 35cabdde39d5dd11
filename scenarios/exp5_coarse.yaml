# Experiment 5 (thesis §5.5), coarse graph: the same workspace as exp5_fine.
# M (100 x 60, M' 160 x 120) starts upright; the 150 px gap in the wall lets
# M' through only lying flat with C between y 445 and 475.
# grid 40 px / angle 45°: its rows miss the gap's 30 px band (445-475), so it goes over the wall's top.
name: exp5_coarse
workspace: {width: 1000, height: 800}
obstacles:
  - [[480, 0], [520, 0], [520, 385], [480, 385]]      # wall from the floor
  - [[480, 535], [520, 535], [520, 640], [480, 640]]  # upper wall: 150 px gap below it, a passage above
object:
  vertices: [[-50, -30], [50, -30], [50, 30], [-50, 30]]
start: {x: 200, y: 200, theta: 90}
goal:  {x: 800, y: 200, theta: 0}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 40, angle_step: 45}
