#!/usr/bin/env bash
# Repeatability (thesis §5.7, issue 17): one scenario at each team size over
# seeds 1..N, a few runs at a time on separate DDS domains, then
# OUT/repeatability.md (a table per team size, the thesis's summary of
# Figures 54-55) and Figures 52-55 as SVG. A scenario's sensing and
# robots.force_noise keys make the runs noisy; the seed draws the noise.
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
bin="${RP_BIN_DIR:-$root/build/bin}"
scenario="$root/scenarios/exp3_uneven.yaml"
counts="3 12 24"
seeds=10
out=""
jobs=""
domain=70
timeout=1800
max_steps=""
baseline=""

usage() {
  cat <<EOF2
usage: $(basename "$0") [--scenario FILE] [--robots "3 12 24"] [--seeds N] [--out DIR]
                        [--jobs J] [--domain D] [--timeout SECONDS] [--max-steps N] [--baseline DIR]

  --scenario FILE  scenario YAML (default: scenarios/exp3_uneven.yaml, the thesis's choice)
  --robots "..."   team sizes (default "3 12 24", the thesis's)
  --seeds N        runs per team size, seeds 1..N (default 10)
  --out DIR        results (default: results/repeat_<scenario>)
  --jobs J         runs at a time (default: one per two cores, at least 1)
  --domain D       first DDS domain; the J runs at a time use D .. D+J-1 (default 70)
  --timeout S      wall-clock limit of one run (default 1800)
  --max-steps N    end every run after N time-steps (a short check; such runs fail)
  --baseline DIR   another repeat.sh OUT (the same runs without noise, say): the summary
                   gives each team's time-steps against it

Writes OUT/runs/<N>r_s<seed>/ (each run's results), OUT/repeatability.md,
OUT/fig52_push.svg, OUT/fig53_rotate.svg, OUT/fig54_push_summary.svg and
OUT/fig55_rotate_summary.svg. Exits 1 if a run did not complete (its row
says why), 2 on bad arguments.
EOF2
}

while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --robots) counts="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --max-steps) max_steps="$2"; shift 2 ;;
    --baseline) baseline="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "repeat: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for n in "$seeds" "$domain" "$timeout" ${jobs:+"$jobs"} ${max_steps:+"$max_steps"} $counts; do
  case "$n" in ''|*[!0-9]*) echo "repeat: --seeds, --robots, --jobs, --domain, --timeout and --max-steps take whole numbers, got '$n'" >&2; exit 2 ;; esac
done
[ "$seeds" -ge 1 ] || { echo "repeat: --seeds must be at least 1" >&2; exit 2; }
[ -n "$counts" ] || { echo "repeat: --robots names no team size" >&2; exit 2; }
[ -z "$baseline" ] || [ -d "$baseline/runs" ] || { echo "repeat: --baseline $baseline: no runs/ there (not a repeat.sh OUT)" >&2; exit 2; }
[ -x "$bin/rp_scenario_check" ] || { echo "repeat: $bin/rp_scenario_check not found; build first" >&2; exit 2; }
for n in $counts; do
  "$bin/rp_scenario_check" "$scenario" --robots "$n" --print-count >/dev/null || exit 2
done
name="$(basename "$scenario" .yaml)"
[ -n "$out" ] || out="$root/results/repeat_$name"
if [ -z "$jobs" ]; then
  jobs=$(( $(nproc) / 2 ))
  [ "$jobs" -ge 1 ] || jobs=1
fi
mkdir -p "$out/runs" "$out/bin"
# The runs use a copy of the binaries: a rebuild during a long campaign must
# not change (or crash) the runs still to come.
cp "$bin"/rp_* "$out/bin/" || { echo "repeat: cannot copy the binaries from $bin" >&2; exit 1; }
export RP_BIN_DIR="$out/bin"
cp "$scenario" "$out/scenario.yaml"

# The largest teams first, so the long runs overlap with the short ones.
plan=()
for n in $(echo "$counts" | tr ' ' '\n' | sort -rn); do
  for (( s = 1; s <= seeds; s++ )); do plan+=("$n $s"); done
done
total=${#plan[@]}
start=$(date +%s)
echo "repeat: $name at robots {$counts} x seeds 1..$seeds = $total runs, $jobs at a time, in $out" >&2

run_one() {  # index slot "robots seed"
  local k="$1" slot="$2" n="${3% *}" s="${3#* }"
  local dir="$out/runs/${n}r_s$s" t0 rc=0
  rm -rf "$dir"
  t0=$(date +%s)
  "$here/run_experiment.sh" --scenario "$out/scenario.yaml" --robots "$n" --seed "$s" --out "$dir" \
    --domain $(( domain + slot )) --timeout "$timeout" --quiet ${max_steps:+--max-steps "$max_steps"} \
    >"$out/runs/${n}r_s$s.log" 2>&1 || rc=$?
  echo "$rc" >"$dir/exit_code" 2>/dev/null || true
  local verdict
  verdict=$(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); d=s.get("deviation") or {}
f=lambda k: "%.2f" % d[k]["max"] if (d.get(k) or {}).get("max") is not None else "-"
print(("completed" if s.get("completed") else "failed: %s" % s.get("failure")) + " in %s steps, push max %s px, rotate max %s px" % (s.get("time_steps"), f("push"), f("rotate")))' \
    "$dir/summary.json" 2>/dev/null || echo "no summary (exit $rc)")
  echo "repeat: [$(( k + 1 ))/$total] $n robots, seed $s: $verdict ($(( $(date +%s) - t0 )) s)" >&2
}

# shellcheck source=launch_scripts/job_slots.sh
. "$here/job_slots.sh"
slots_run "$jobs" run_one "${plan[@]}"
echo "repeat: $total runs in $(( $(date +%s) - start )) s" >&2
python3 "$here/repeat_table.py" --title "$name" ${baseline:+--baseline "$baseline"} "$out"
