#!/usr/bin/env bash
# Measures whole-system lockstep throughput (time-steps per second) and
# discovery time (launch until every robot registered) for several robot
# counts on one scenario, each robot its own process. Prints a markdown
# table and writes it to OUT/throughput.md.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
scenario="$root/scenarios/corridor.yaml"
counts="3 12 24 48"
transport=shm
discovery=simple
out="$root/results/bench"
max_steps=3000
domain=60

usage() {
  cat <<EOF
usage: $(basename "$0") [--scenario FILE] [--robots "3 12 24 48"] [--transport shm|udp]
                        [--discovery simple|server]
                        [--max-steps N] [--out DIR] [--domain D]

Each count runs the scenario for at most N time-steps (default 3000; the
lockstep rate is what is measured, a capped run is not a failed benchmark).
EOF
}
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --robots) counts="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    --discovery) discovery="$2"; shift 2 ;;
    --max-steps) max_steps="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "bench_throughput: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

mkdir -p "$out"
table="$out/throughput.md"
{
  echo "Lockstep throughput, $(basename "$scenario" .yaml), transport $transport, $discovery discovery, $(nproc) cores, at most $max_steps steps"
  echo
  echo "| robots | processes | time-steps | wall s | steps/s | discovery s | completed |"
  echo "|---:|---:|---:|---:|---:|---:|:---|"
} >"$table"
for n in $counts; do
  dir="$out/${n}r"
  "$here/run_experiment.sh" --scenario "$scenario" --robots "$n" --transport "$transport" --discovery "$discovery" --domain "$domain" \
    --max-steps "$max_steps" --out "$dir" --timeout 1800 >"$dir.log" 2>&1 || true
  python3 - "$dir/summary.json" "$n" "$discovery" >>"$table" <<'PY'
import json, sys
path, n = sys.argv[1], int(sys.argv[2])
procs = n + 3 + (sys.argv[3] == "server")  # planner, physics, controller (and the Discovery Server)
try:
    s = json.load(open(path))
except OSError:
    print(f"| {n} | {procs} | - | - | - | - | no summary |")
    sys.exit(0)
state = "yes" if s["completed"] else ("capped" if "step limit" in (s["failure"] or "") else "no: " + s["failure"])
print(f"| {n} | {procs} | {s['time_steps']} | {s['wall_seconds']:.2f} | {s['steps_per_second']:.1f} | "
      f"{s['discovery_seconds']:.2f} | {state} |")
PY
done
cat "$table"
