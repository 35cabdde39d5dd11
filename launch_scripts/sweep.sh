#!/usr/bin/env bash
# The acceptance sweep (issue 4): every experiment scenario at 3, 12, 24 and
# 48 robot processes, one run after another, then one markdown table of the
# results beside the thesis's own figures for the same experiment and team
# size. Prints the table and writes it to OUT/results.md (and the runs under
# OUT/<scenario>_<N>r/).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
scenarios="exp1_rectangle exp2_diamond exp3_uneven exp4_circle exp5_coarse exp5_fine exp6_maze exp7_heavy"
counts="3 12 24 48"
out="$root/results/sweep"
seed=1
domain=40
transport=shm

usage() {
  cat <<EOF2
usage: $(basename "$0") [--scenarios "exp1_rectangle ..."] [--robots "3 12 24 48"] [--seed S]
                        [--out DIR] [--domain D] [--transport shm|udp]

Runs each scenario (scenarios/<name>.yaml) with each robot count, then writes
OUT/results.md: per run completed, time-steps, push and rotate max deviation
as % of M's diameter, final error, repositioning collisions, behaviour %,
bytes per time-step per robot (thesis model and real payload), next to the
thesis's figures, and the sweep's wall time; time-steps against the
physical bound and the speedup over the smallest team, drawn as the
thesis's Figures 56 and 57 (OUT/fig56_steps.svg, OUT/fig57_speedup.svg).
Exits non-zero if any run
failed or broke a bound (push <= 2%, rotate <= 5%, final <= 1% and 1 deg).
EOF2
}

while [ $# -gt 0 ]; do
  case "$1" in
    --scenarios) scenarios="$2"; shift 2 ;;
    --robots) counts="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "sweep: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

mkdir -p "$out"
start=$(date +%s)
runs=()
for name in $scenarios; do
  file="$root/scenarios/$name.yaml"
  [ -f "$file" ] || { echo "sweep: $file: no such scenario" >&2; exit 2; }
  for n in $counts; do
    dir="$out/${name}_${n}r"
    rm -rf "$dir"
    t0=$(date +%s)
    rc=0
    "$here/run_experiment.sh" --scenario "$file" --robots "$n" --seed "$seed" --out "$dir" \
      --domain "$domain" --transport "$transport" --timeout 1800 >"$out/${name}_${n}r.log" 2>&1 || rc=$?
    echo "sweep: $name with $n robots: exit $rc after $(( $(date +%s) - t0 )) s" >&2
    echo "$rc" >"$dir/exit_code" 2>/dev/null || true
    runs+=("$dir")
  done
done
wall=$(( $(date +%s) - start ))
python3 "$here/sweep_table.py" --wall "$wall" --out "$out/results.md" "${runs[@]}"
