#!/usr/bin/env bash
# Builds, then benchmarks the planner: layered-grid build + search at
# 10 px / 10° and 40 px / 45° on a 1000 x 800 workspace (timings, memory),
# and the OMPL planners on the same problem over many seeds. Prints markdown
# tables and writes them to OUT/planner.md. Extra flags go to rp_plan_bench
# (--scenario FILE, --repeats N, --seeds N, --ompl-budget-ms MS, --skip-ompl).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
out="$root/results/bench"
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    -h|--help)
      echo "usage: $(basename "$0") [--out DIR] [rp_plan_bench flags...]"
      "$root/build/bin/rp_plan_bench" --help 2>/dev/null || true
      exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
"$root/launch_scripts/build.sh" >/dev/null
mkdir -p "$out"
"$root/build/bin/rp_plan_bench" "${args[@]}" | tee "$out/planner.md"
echo "written: $out/planner.md"
