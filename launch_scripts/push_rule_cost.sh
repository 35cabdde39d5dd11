#!/usr/bin/env bash
# What the planner's push rule costs (issue 12): plans every generated
# scenario (rp_scenario_gen) with the rule and without it (push_obliquity
# 180°) and prints path length, rotations and total turn per scenario, and
# the medians and totals of the ratio.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
bin="${RP_BIN_DIR:-$root/build/bin}"
count=24
seed=1
while [ $# -gt 0 ]; do
  case "$1" in
    --count) count="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    -h|--help) echo "usage: $(basename "$0") [--count N] [--seed S]"; exit 0 ;;
    *) echo "push_rule_cost: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bin/rp_scenario_gen" --seed "$seed" --count "$count" --out "$work/on" >/dev/null
mkdir -p "$work/off"
for f in "$work"/on/*.yaml; do
  sed 's/^planner: {\(.*\)}$/planner: {\1, push_obliquity: 180}/' "$f" >"$work/off/$(basename "$f")"
done
for f in "$work"/on/*.yaml; do
  b=$(basename "$f" .yaml)
  "$bin/rp_plan" --scenario "$f" --json "$work/$b.on.json" >/dev/null
  "$bin/rp_plan" --scenario "$work/off/$b.yaml" --json "$work/$b.off.json" >/dev/null
  echo "$b"
done >"$work/names"
python3 - "$work" <<'PY'
import json, math, statistics, sys, os
work = sys.argv[1]
rows = []
def turn(plan):
    poses = plan["poses"]
    t = 0.0
    for a, b in zip(poses, poses[1:]):
        d = (b["theta_deg"] - a["theta_deg"] + 180) % 360 - 180
        t += abs(d)
    return t
for name in open(os.path.join(work, "names")).read().split():
    on = json.load(open(os.path.join(work, name + ".on.json")))
    off = json.load(open(os.path.join(work, name + ".off.json")))
    rows.append((name, off["length"], on["length"], off["rotations"], on["rotations"], turn(off), turn(on)))
print("| scenario | length off / on px | rotations off / on | total turn off / on ° |")
print("|---|---:|---:|---:|")
for r in rows:
    print(f"| {r[0]} | {r[1]:.0f} / {r[2]:.0f} | {r[3]} / {r[4]} | {r[5]:.0f} / {r[6]:.0f} |")
lr = [r[2] / r[1] for r in rows if r[1] > 0]
print()
print(f"{len(rows)} scenarios. Length with/without the rule: median ratio {statistics.median(lr):.3f}, "
      f"total {sum(r[2] for r in rows):.0f} / {sum(r[1] for r in rows):.0f} px. "
      f"Rotations: {sum(r[4] for r in rows)} / {sum(r[3] for r in rows)}; "
      f"total turn {sum(r[6] for r in rows):.0f}° / {sum(r[5] for r in rows):.0f}°.")
PY
