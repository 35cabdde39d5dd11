#!/usr/bin/env python3
"""Where a lockstep step's time goes: reads the hop logs of a run made with
run_experiment.sh --hop-log (DIR/logs/hops_*.csv) and prints, in
microseconds, the median over the run's steps of each hop of the critical
path, for a typical robot (the median over robots) and for the slowest one
(the robot whose command came last, which the step waits for).

usage: hop_times.py RUN_DIR [--skip N]   (the first N steps, default 50, are left out)
"""
import csv
import glob
import os
import statistics
import sys


def load(path):
    events = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            events.setdefault(row["hop"], {}).setdefault(int(row["step"]), int(row["t_ns"]))
    return events


def med(xs):
    return statistics.median(xs) if xs else float("nan")


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) >= 2 else 2
    run = sys.argv[1]
    skip = int(sys.argv[sys.argv.index("--skip") + 1]) if "--skip" in sys.argv else 50
    logs = os.path.join(run, "logs")
    physics_file = os.path.join(logs, "hops_physics.csv")
    if not os.path.exists(physics_file):
        print(f"hop_times: {physics_file}: not found (was the run made with --hop-log?)", file=sys.stderr)
        return 2
    physics = load(physics_file)
    controller = load(os.path.join(logs, "hops_controller.csv")) if os.path.exists(os.path.join(logs, "hops_controller.csv")) else {}
    robots = [load(p) for p in sorted(glob.glob(os.path.join(logs, "hops_robot_*.csv")))]
    publish = physics.get("physics_publish", {})
    commands = physics.get("physics_commands", {})
    steps = sorted(k for k in publish if k >= skip and k + 1 in publish and k in commands)
    if not steps or not robots:
        print("hop_times: no complete steps in the hop logs", file=sys.stderr)
        return 2
    hops = ("robot_state", "robot_request", "robot_reply", "robot_command")
    names = ("physics publish -> robot has its state", "state -> request written (robot decides what to ask)",
             "request -> reply settled (controller round trip)", "reply -> command written (robot decides)")
    typical = {h: [] for h in hops}
    slowest = {h: [] for h in hops}
    world, last_command, physics_step, total = [], [], [], []
    for k in steps:
        p = publish[k]
        per_robot = []
        for r in robots:
            t = [r.get(h, {}).get(k) for h in hops]
            if None in t:
                continue
            per_robot.append([t[0] - p] + [t[i] - t[i - 1] for i in range(1, 4)] + [t[3] - p])
        if not per_robot:
            continue
        for i, h in enumerate(hops):
            typical[h].append(med([x[i] for x in per_robot]))
        last = max(per_robot, key=lambda x: x[4])
        for i, h in enumerate(hops):
            slowest[h].append(last[i])
        if k in controller.get("controller_world", {}):
            world.append(controller["controller_world"][k] - p)
        last_command.append(commands[k] - p)
        physics_step.append(publish[k + 1] - commands[k])
        total.append(publish[k + 1] - p)
    us = lambda xs: f"{med(xs) / 1000:.0f}"
    print(f"Hops of a lockstep step, {len(robots)} robots, median over {len(total)} steps (from step {skip}), µs")
    print()
    print("| hop | typical robot | slowest robot |")
    print("|---|---:|---:|")
    for h, n in zip(hops, names):
        print(f"| {n} | {us(typical[h])} | {us(slowest[h])} |")
    print(f"| physics publish -> controller has the world | {us(world)} | |")
    print(f"| physics publish -> last command taken by physics | | {us(last_command)} |")
    print(f"| last command -> next step published (physics steps the world) | | {us(physics_step)} |")
    print(f"| **whole step** | | **{us(total)}** ({1e9 / med(total):.0f} steps/s) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
