#!/usr/bin/env bash
# Runs the same experiments with two builds and compares their trace.csv
# byte for byte: the check that a restructuring left the motion unchanged.
#
#   launch_scripts/compare_traces.sh BIN_BEFORE BIN_AFTER [--runs "exp1_rectangle:3 exp4_circle:12"] [--out DIR]
#
# BIN_* are build/bin directories (build the "before" commit in a worktree:
# git worktree add /tmp/before REV && cmake -S /tmp/before -B /tmp/before/build
# && cmake --build /tmp/before/build -j2). Default runs: exp1 at 3 and 12
# robots, exp4 at 12, exp6_maze at 12, seed 1. Exit 0 when every trace is
# identical, 1 otherwise.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
if [ $# -lt 2 ]; then sed -n 2,12p "$0"; exit 2; fi
before="$1"; after="$2"; shift 2
runs="exp1_rectangle:3 exp1_rectangle:12 exp4_circle:12 exp6_maze:12"
out="$root/results/compare_traces"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "compare_traces: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
for b in "$before" "$after"; do
  [ -x "$b/rp_controller" ] || { echo "compare_traces: $b/rp_controller not found" >&2; exit 2; }
done
status=0
domain=60
for spec in $runs; do
  s=${spec%%:*}; n=${spec##*:}
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    dir="$out/$side/${s}_$n"
    mkdir -p "$out/$side"
    RP_BIN_DIR="$bin" "$root/launch_scripts/run_experiment.sh" --scenario "$root/scenarios/$s.yaml" --robots "$n" \
      --seed 1 --domain $domain --out "$dir" > "$dir.log" 2>&1 || echo "compare_traces: $s at $n ($side) failed, see $dir.log" >&2
    domain=$((domain + 1))
  done
  if cmp -s "$out/before/${s}_$n/trace.csv" "$out/after/${s}_$n/trace.csv"; then
    echo "identical  $s at $n robots ($(wc -l < "$out/after/${s}_$n/trace.csv") rows)"
  else
    echo "DIFFERENT  $s at $n robots: $(cmp "$out/before/${s}_$n/trace.csv" "$out/after/${s}_$n/trace.csv" 2>&1 | head -1)"
    status=1
  fi
done
exit $status
