#!/usr/bin/env bash
# Where rigor breaks under noise (issue 17): a noisy scenario's noise times
# each level K (0: none), repeat.sh at one team size over a few seeds per
# level, and, with --split K, each source alone at K. Writes
# OUT/noise_sweep.md (a row per level: completed, push and rotate max of
# max, time-steps against no noise, sub-task switches) and
# OUT/noise_sweep.svg (push deviation against K, with the 2% bound).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
scenario="$root/scenarios/exp3_noisy.yaml"
robots=12
seeds=3
levels="0 1 2 4 8 16"
split=""
out=""
domain=74
jobs=""

usage() {
  cat <<EOF2
usage: $(basename "$0") [--scenario FILE] [--robots N] [--seeds S] [--levels "0 1 2 4 8 16"]
                        [--split K] [--out DIR] [--domain D] [--jobs J]

  --scenario FILE  a scenario with noise keys (default: scenarios/exp3_noisy.yaml); level K
                   multiplies its sensing.position_noise, heading_noise and robots.force_noise
  --robots N       team size (default 12)
  --seeds S        runs per level, seeds 1..S (default 3)
  --levels "..."   the K's (default "0 1 2 4 8 16"; 0 is the noise-free reference)
  --split K        also run the camera alone and the drives alone at K
  --out DIR        results (default: results/noise_sweep_<scenario>)
  --domain D, --jobs J   as repeat.sh's

Exits 2 on bad arguments; a level whose runs fail is a row of the table.
EOF2
}

while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --levels) levels="$2"; shift 2 ;;
    --split) split="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "noise_sweep: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -r "$scenario" ] || { echo "noise_sweep: $scenario: cannot be read" >&2; exit 2; }
for k in $levels $split; do
  case "$k" in ''|*[!0-9.]*) echo "noise_sweep: levels are numbers, got '$k'" >&2; exit 2 ;; esac
done
name="$(basename "$scenario" .yaml)"
[ -n "$out" ] || out="$root/results/noise_sweep_$name"
mkdir -p "$out/scenarios"
: >"$out/levels.tsv"

one_level() {  # label K only
  local label="$1" k="$2" only="$3" file dir
  file="$out/scenarios/${name}_x${k}${only:+_$only}.yaml"
  python3 "$here/noise_sweep.py" scale "$scenario" "$k" "$file" ${only:+--only "$only"} || exit 2
  dir="$out/x${k}${only:+_$only}"
  echo "noise_sweep: $label" >&2
  "$here/repeat.sh" --scenario "$file" --robots "$robots" --seeds "$seeds" --out "$dir" --domain "$domain" \
    ${jobs:+--jobs "$jobs"} >"$dir.log" 2>&1
  case $? in 0|1) ;; *) cat "$dir.log" >&2; exit 2 ;; esac
  printf '%s\t%s\t%s\n' "$label" "$k" "$dir" >>"$out/levels.tsv"
}

for k in $levels; do one_level "x$k" "$k" ""; done
if [ -n "$split" ]; then
  one_level "x$split, camera only" "$split" camera
  one_level "x$split, drives only" "$split" drives
fi
python3 "$here/noise_sweep.py" table "$out"
