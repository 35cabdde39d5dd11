# Experiment 4 (thesis §5.4): a near-circular 12-gon (circumradius 42.5 px,
# smallest enclosing circle 85 px), vertices at 10° + k·30° so no edge is
# perpendicular to the stabilizer axis and the balance points never lie on
# it. More than 8 vertices: Box2D gets it as several convex fixtures on one
# body. The path needs no rotation.
name: exp4_circle
workspace: {width: 1000, height: 800}
obstacles:
  - [[330, 0], [390, 0], [390, 480], [330, 480]]      # wall from the floor
  - [[620, 300], [680, 300], [680, 800], [620, 800]]  # wall from the ceiling
object:
  vertices: [[41.854, 7.38], [32.557, 27.318], [14.536, 39.937], [-7.38, 41.854], [-27.318, 32.557],
             [-39.937, 14.536], [-41.854, -7.38], [-32.557, -27.318], [-14.536, -39.937], [7.38, -41.854],
             [27.318, -32.557], [39.937, -14.536]]
start: {x: 150, y: 150, theta: 0}
goal:  {x: 850, y: 650, theta: 0}
robots: {count: 12, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
