#!/usr/bin/env bash
# Measures whole-system lockstep throughput (time-steps per second),
# discovery time (launch until every robot registered) and memory for
# several robot counts on one scenario, each robot its own process, in
# several set-ups: shared memory through the Discovery Server, by simple and
# by core discovery, on UDP, over 3 emulated robot hosts, and once more on
# shared memory with the run's total PSS and RSS sampled (apart, since
# reading every process's memory map slowed the run it measured: 131
# instead of 152 steps/s at 48 robots). Prints a markdown table and writes it to
# OUT/throughput.md (one run's summary per set-up in OUT/<N>r_<set-up>/).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
scenario="$root/scenarios/corridor.yaml"
counts="3 12 24 48"
discovery=server
variants=""
simple_max=96
out="$root/results/bench"
max_steps=3000
domain=60
register_timeout=300

usage() {
  cat <<EOF
usage: $(basename "$0") [--scenario FILE] [--robots "3 12 24 48"] [--discovery simple|server|core]
                        [--variants "shm simple core udp hosts memory"] [--simple-max N]
                        [--max-steps N] [--out DIR] [--domain D]

Each count runs the scenario for at most N time-steps (default 3000; the
lockstep rate is what is measured, a capped run is not a failed benchmark),
once per set-up (--variants, default all):
  shm     shared memory, --discovery (default server)
  simple  shared memory, simple discovery (skipped above --simple-max robots, default 96:
          at 192 robots it registers a fraction of the team in minutes)
  core    shared memory, core discovery
  udp     UDPv4, --discovery
  hosts   --hosts 3 (UDPv4 over emulated hosts, needs root), --discovery (simple: server)
  memory  as shm, at most 1000 steps, with the run's largest total PSS and RSS sampled
EOF
}
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --robots) counts="$2"; shift 2 ;;
    --transport) [ "$2" = udp ] && variants="${variants:-udp}"; shift 2 ;;  # the former single-set-up flag
    --discovery) discovery="$2"; shift 2 ;;
    --variants) variants="$2"; shift 2 ;;
    --simple-max) simple_max="$2"; shift 2 ;;
    --max-steps) max_steps="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "bench_throughput: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
variants="${variants:-shm simple core udp hosts memory}"
host_discovery="$discovery"
[ "$host_discovery" = simple ] && host_discovery=server

# The largest total PSS and RSS (kB) of the run's processes, sampled until
# the launcher $1 exits, written to $2: every 0.3 s, plus 1 s per 100 robots
# ($3), for reading 200 processes' smaps costs a tenth of a second.
sample_memory() {
  local launcher="$1" file="$2" every max_pss=0 max_rss=0
  every="$(awk -v n="$3" 'BEGIN{print 0.3 + n / 100}')"
  while kill -0 "$launcher" 2>/dev/null; do
    read -r pss rss < <(for p in $(pgrep -f -- "--domain $domain " || true); do
      awk '/^Pss:/{p=$2} /^Rss:/{r=$2} END{print p+0, r+0}' "/proc/$p/smaps_rollup" 2>/dev/null
    done | awk '{p+=$1; r+=$2} END{print p+0, r+0}')
    [ "$pss" -gt "$max_pss" ] && max_pss=$pss
    [ "$rss" -gt "$max_rss" ] && max_rss=$rss
    sleep "$every"
  done
  echo "$max_pss $max_rss" >"$file"
}

run_one() {  # run_one N VARIANT: one run, its summary in OUT/<N>r_<VARIANT>/
  local n="$1" v="$2" dir="$out/${1}r_$2" args=() steps="$max_steps"
  case "$v" in
    shm) args=(--transport shm --discovery "$discovery") ;;
    memory) args=(--transport shm --discovery "$discovery"); steps=$((max_steps < 1000 ? max_steps : 1000)) ;;
    simple) args=(--transport shm --discovery simple) ;;
    core) args=(--transport shm --discovery core) ;;
    udp) args=(--transport udp --discovery "$discovery") ;;
    hosts) args=(--hosts 3 --discovery "$host_discovery") ;;
  esac
  rm -f /dev/shm/fast_datasharing_* /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_* 2>/dev/null || true
  mkdir -p "$dir"
  "$here/run_experiment.sh" --scenario "$scenario" --robots "$n" "${args[@]}" --domain "$domain" \
    --max-steps "$steps" --register-timeout "$register_timeout" --out "$dir" --timeout 1800 >"$dir.log" 2>&1 &
  local launcher=$!
  if [ "$v" = memory ]; then sample_memory "$launcher" "$dir/memory.txt" "$n" & fi
  wait "$launcher" || true
  wait
  echo "bench_throughput: $n robots, $v: $(tail -1 "$dir.log")" >&2
}

mkdir -p "$out"
for n in $counts; do
  for v in $variants; do
    if [ "$v" = simple ] && [ "$n" -gt "$simple_max" ]; then continue; fi
    run_one "$n" "$v"
  done
done
python3 "$here/bench_table.py" "$out" "$(basename "$scenario" .yaml)" "$discovery" "$max_steps" "$counts" "$variants" \
  >"$out/throughput.md"
cat "$out/throughput.md"
