#!/usr/bin/env bash
# What DDS Security costs a run: the same experiment over UDP, plain and
# --secure, RUNS times each in turn (so drift hits both alike), captured on
# lo with tshark (needs root); prints per team size the medians of steps/s
# (of the lockstep, from summary.json) and of bytes on the wire per
# robot-step (every frame of the run's ports, discovery and handshakes
# included, over robots x time-steps), and the secure/plain ratios. Usage:
#   launch_scripts/bench_secure.sh [--robots "3 12 48"] [--runs 3] [--scenario FILE] [--out DIR]
#                                  [--discovery simple|core]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
robots="3 12 48"
runs=3
scenario="$root/scenarios/exp1_rectangle.yaml"
out="$root/results/bench_secure"
discovery=simple
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --discovery) discovery="$2"; shift 2 ;;
    *) echo "bench_secure: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
"$here/make_certs.sh" --dir "$out/certs" --robots "$(echo "$robots" | tr ' ' '\n' | sort -n | tail -1)" >/dev/null
for n in $robots; do
  for r in $(seq "$runs"); do
    for s in plain secure; do
      dir="$out/${n}r_${s}_$r"
      args=(--scenario "$scenario" --robots "$n" --domain 97 --out "$dir" --quiet --transport udp --capture
        --discovery "$discovery")
      [ "$s" = secure ] && args+=(--secure --certs "$out/certs")
      rm -f /dev/shm/fast_datasharing_* /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_* 2>/dev/null || true
      "$here/run_experiment.sh" "${args[@]}" >"$dir.log" 2>&1 || echo "bench_secure: $dir failed (see $dir.log)" >&2
      rm -f "$dir/capture.pcapng"  # large; the figures are in summary.json
      echo "bench_secure: $dir done" >&2
    done
  done
done
python3 - "$out" "$robots" "$runs" <<'PY'
import json, statistics, sys, os
out, robots, runs = sys.argv[1], sys.argv[2].split(), int(sys.argv[3])
print(f"| robots | plain steps/s | secure steps/s | ratio | plain B/robot-step | secure B/robot-step | ratio | secure runs completed |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|")
for n in robots:
    figs = {}
    for s in ("plain", "secure"):
        sps, bps, done = [], [], 0
        for r in range(1, runs + 1):
            p = os.path.join(out, f"{n}r_{s}_{r}", "summary.json")
            if not os.path.exists(p):
                continue
            d = json.load(open(p))
            if not d.get("completed"):
                continue
            done += 1
            sps.append(d["steps_per_second"])
            bps.append(d["traffic"]["rtps_bytes"]["all_frames"] / (int(n) * d["time_steps"]))
        figs[s] = (statistics.median(sps) if sps else float("nan"), statistics.median(bps) if bps else float("nan"), done)
    (ps, pb, _), (ss, sb, sd) = figs["plain"], figs["secure"]
    print(f"| {n} | {ps:.0f} | {ss:.0f} | {ss / ps:.2f} | {pb:.0f} | {sb:.0f} | {sb / pb:.2f} | {sd} of {runs} |")
PY
