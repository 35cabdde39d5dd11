#!/usr/bin/env bash
# The generality campaign (issue 12): generates N random scenarios from the
# object families (rp_scenario_gen), runs each at every team size, a few runs
# at a time on separate DDS domains, and writes OUT/campaign.md: one row per
# run and the completion rate within the bounds per family and team size.
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
bin="${RP_BIN_DIR:-$root/build/bin}"
count=24
seed=1
counts="3 12 48"
out=""
jobs=""
domain=60
families=()
timeout=1800
resume=""

usage() {
  cat <<EOF2
usage: $(basename "$0") [--count N] [--seed S] [--robots "3 12 48"] [--out DIR] [--jobs J]
                        [--domain D] [--family NAME]... [--timeout SECONDS] [--resume CSV]

  --count N        generated scenarios (default 24; every family in turn)
  --seed S         generator seed (default 1); the runs use seed 1
  --robots "..."   team sizes (default "3 12 48")
  --out DIR        results (default: results/campaign_s<seed>)
  --jobs J         runs at a time (default: one per two cores, at least 1)
  --domain D       first DDS domain; the J runs at a time use D .. D+J-1 (default 60)
  --family NAME    only this family (repeatable; see rp_scenario_gen --help)
  --timeout S      wall-clock limit of one run (default 1800)
  --resume CSV     the campaign.csv of this campaign stopped part-way (same seed,
                   count and binaries' behaviour): its runs are not run again,
                   its rows join the table

Writes OUT/scenarios/*.yaml, OUT/runs/<scenario>_<N>r/, OUT/campaign.md and
OUT/campaign.csv. Exits non-zero if the generator or the table fails (a run
that fails is a row of the table, not an error of the campaign).
EOF2
}

while [ $# -gt 0 ]; do
  case "$1" in
    --count) count="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --robots) counts="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --family) families+=(--family "$2"); shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --resume) resume="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "campaign: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || out="$root/results/campaign_s$seed"
if [ -z "$jobs" ]; then
  jobs=$(( $(nproc) / 2 ))
  [ "$jobs" -ge 1 ] || jobs=1
fi

if [ -n "$resume" ]; then
  [ -r "$resume" ] || { echo "campaign: --resume: cannot read '$resume'" >&2; exit 2; }
  resume="$(cd "$(dirname "$resume")" && pwd)/$(basename "$resume")"
  head -1 "$resume" | grep -q '^run,' || { echo "campaign: --resume: $resume: not a campaign.csv (no 'run' column)" >&2; exit 2; }
fi
mkdir -p "$out/scenarios" "$out/runs" "$out/bin"
# The runs use a copy of the binaries: a rebuild during a long campaign must
# not change (or crash) the runs still to come.
cp "$bin"/rp_* "$out/bin/" || { echo "campaign: cannot copy the binaries from $bin" >&2; exit 1; }
bin="$out/bin"
export RP_BIN_DIR="$bin"
"$bin/rp_scenario_gen" --seed "$seed" --count "$count" --out "$out/scenarios" "${families[@]}" \
  >"$out/generator.log" || { cat "$out/generator.log" >&2; echo "campaign: the generator failed" >&2; exit 1; }
mapfile -t files < <(awk '{print $1}' "$out/generator.log")

# One line per run: "file robots"; the largest teams first so the long runs
# overlap with the short ones instead of ending the campaign alone.
declare -A done_runs=()
if [ -n "$resume" ]; then
  while IFS=, read -r run _; do done_runs[$run]=1; done < <(tail -n +2 "$resume")
fi
plan=()
for n in $(echo "$counts" | tr ' ' '\n' | sort -rn); do
  for f in "${files[@]}"; do
    [ -n "${done_runs[$(basename "$f" .yaml)_${n}r]:-}" ] || plan+=("$f $n")
  done
done
total=${#plan[@]}
start=$(date +%s)
kept=""
[ -z "$resume" ] || kept=" (${#done_runs[@]} more from $resume)"
echo "campaign: $count scenarios x robots {$counts} = $total runs$kept, $jobs at a time, in $out" >&2

run_one() {  # index slot "file robots"
  local k="$1" slot="$2" f="${3% *}" n="${3#* }"
  local name dir t0 rc
  name=$(basename "$f" .yaml)
  dir="$out/runs/${name}_${n}r"
  rm -rf "$dir"
  t0=$(date +%s)
  rc=0
  "$here/run_experiment.sh" --scenario "$f" --robots "$n" --out "$dir" --domain $(( domain + slot )) \
    --timeout "$timeout" >"$out/runs/${name}_${n}r.log" 2>&1 || rc=$?
  echo "$rc" >"$dir/exit_code" 2>/dev/null || true
  local verdict
  verdict=$(python3 "$here/campaign_table.py" --verdict "$dir" 2>/dev/null || echo "no summary")
  echo "campaign: [$(( k + 1 ))/$total] $name at $n robots: $verdict ($(( $(date +%s) - t0 )) s)" >&2
}

# shellcheck source=launch_scripts/job_slots.sh
. "$here/job_slots.sh"
slots_run "$jobs" run_one "${plan[@]}"
wall=$(( $(date +%s) - start ))
shopt -s nullglob
dirs=("$out"/runs/*/)
python3 "$here/campaign_table.py" --wall "$wall" --seed "$seed" --out "$out/campaign.md" --csv "$out/campaign.csv" \
  ${resume:+--resume "$resume"} "${dirs[@]}"
