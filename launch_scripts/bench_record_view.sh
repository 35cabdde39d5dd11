#!/usr/bin/env bash
# What watching costs a run: steps/s of the same experiment plain, recorded
# (--record), served live (--view, no page), watched (--view with a headless
# Chromium page open on it for the whole run) and recorded and watched, RUNS times each in turn (so drift hits every set-up alike),
# at each team size; prints the medians, the ratios to plain and the
# recordings' sizes. Usage:
#   launch_scripts/bench_record_view.sh [--robots "3 12 48"] [--runs 3] [--scenario FILE] [--out DIR]
#                                       [--setups "plain record view page both"]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
robots="3 12 48"
runs=3
scenario="$root/scenarios/exp1_rectangle.yaml"
out="$root/results/bench_record_view"
setups="plain record view page both"
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --setups) setups="$2"; shift 2 ;;
    *) echo "bench_record_view: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
js="$root/build/js"
[ -d "$js/node_modules/playwright-core" ] || (cd "$js" && npm ci --no-audit --no-fund --loglevel=error)
mkdir -p "$out"
for n in $robots; do
  for r in $(seq "$runs"); do
    for s in $setups; do
      dir="$out/${n}r_${s}_$r"
      args=(--scenario "$scenario" --robots "$n" --domain 96 --out "$dir" --quiet)
      case "$s" in record) args+=(--record) ;; view|page) args+=(--view 0) ;; both) args+=(--record --view 0) ;; esac
      rm -f /dev/shm/fast_datasharing_* /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_* 2>/dev/null || true
      if [ "$s" = page ] || [ "$s" = both ]; then
        # A page open on the live view for the whole run, as a person would have.
        "$here/run_experiment.sh" "${args[@]}" >"$dir.log" 2>&1 &
        pid=$!
        for _ in $(seq 100); do grep -q "watch the run at" "$dir.log" 2>/dev/null && break; sleep 0.1; done
        url="$(grep -o 'http://[^ ]*' "$dir.log" | head -1)"
        (cd "$js" && exec node view_check.mjs "$url" --seconds 600 --shot "$dir.png" >"$dir.page.json" 2>&1) &
        page=$!
        wait "$pid" || true
        kill "$page" 2>/dev/null || true
        wait "$page" 2>/dev/null || true
      else
        "$here/run_experiment.sh" "${args[@]}" >"$dir.log" 2>&1 || true
      fi
      sps="$(python3 -c "import json;print(json.load(open('$dir/summary.json'))['steps_per_second'])" 2>/dev/null || echo nan)"
      echo "$n $s $r $sps $( [ -f "$dir/run.mcap" ] && stat -c %s "$dir/run.mcap" || echo 0)" | tee -a "$out/raw.txt"
    done
  done
done
python3 - "$out/raw.txt" <<'PY'
import statistics, sys, collections
rows = collections.defaultdict(list); size = collections.defaultdict(list)
for line in open(sys.argv[1]):
    n, s, r, sps, b = line.split()
    rows[(int(n), s)].append(float(sps)); size[(int(n), s)].append(int(b))
print("| robots | plain steps/s | --record | --view, no page | --view, page open | --record --view, page open | recording MB |")
print("|---:|---:|---:|---:|---:|---:|---:|")
for n in sorted({k[0] for k in rows}):
    med = {s: statistics.median(rows[(n, s)]) for s in ("plain", "record", "view", "page", "both") if (n, s) in rows}
    cell = lambda s: f"{med[s]:.0f} ({med[s] / med['plain']:.2f})" if s in med else "–"
    mb = statistics.median(size[(n, "record")]) / 1e6 if (n, "record") in size else 0
    print(f"| {n} | {med['plain']:.0f} | {cell('record')} | {cell('view')} | {cell('page')} | {cell('both')} | {mb:.1f} |")
PY
