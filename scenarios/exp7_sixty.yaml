# Experiment 7 at 60 kg (issue 13: "48 robots move a 60 kg M"): exp7_heavy's
# box and workspace, thirty times exp1's mass. Sliding it takes
# mu*m*g = 0.3 * 60 kg * 9.81 = 176.6 N, eighteen robots at MAX_FORCE (10 N),
# more than a 72-px edge holds in one row: the pushers stack in columns
# three and more deep, robots pushing robots, and the first rotation's
# couple needs 13 robots a side. Sized for 48 robots; not in the sweep (a
# team of 12 or 24 is refused at the start). Run it with
#   launch_scripts/run_experiment.sh --scenario scenarios/exp7_sixty.yaml
name: exp7_sixty
workspace: {width: 1000, height: 800}
obstacles:
  - [[450, 0], [510, 0], [510, 300], [450, 300]]      # wall from the floor
  - [[450, 445], [510, 445], [510, 800], [450, 800]]  # wall from the ceiling: 145 px gap
  - [[700, 520], [780, 520], [780, 600], [700, 600]]  # block beyond the gap
object:
  vertices: [[-48, -36], [48, -36], [48, 36], [-48, 36]]
  mass: 60
start: {x: 160, y: 160, theta: 90}
goal:  {x: 850, y: 680, theta: 0}
robots: {count: 48, diameter: 10, entrance: {x: 30, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
