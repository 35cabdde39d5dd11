# A first scenario: a 100x66 box pushed through a corridor that turns four
# times around two walls. No rotation needed (goal heading = start heading).
name: corridor
workspace: {width: 1000, height: 800}
obstacles:
  - [[300, 0], [360, 0], [360, 450], [300, 450]]     # wall from the floor
  - [[600, 350], [660, 350], [660, 800], [600, 800]] # wall from the ceiling
object:
  vertices: [[-50, -33], [50, -33], [50, 33], [-50, 33]]
start: {x: 150, y: 150, theta: 0}
goal:  {x: 850, y: 150, theta: 0}
robots: {count: 3, diameter: 10, entrance: {x: 40, y: 40}}
planner: {grid_spacing: 10, angle_step: 10}
