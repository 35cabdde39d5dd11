#!/usr/bin/env bash
# A fault campaign: RUNS live experiments, each hit by 1-3 random faults
# while it runs, each then checked for what must hold whatever the faults:
#   - the run ends within its bound (no hang);
#   - it writes summary.json, completed or with a stated failure;
#   - no process of it is left behind;
#   - where the faults left every specialty manned, it completes within the
#     rigor bounds (push <= 2%, rotate <= 5% of M's diameter).
# Faults: kill (SIGKILL a robot), pause_short / pause_long (SIGSTOP a robot
# for less / more than the lost-robot timeout, then SIGCONT), restart (kill
# a robot and start it again with the same id), spawn (a new robot joins),
# planner (kill the planner and start it again; the run plans once, so this
# lands between plans), link (with --hosts K: a robot host's link down for
# 1-8 s, then up). The faults of a run come from --seed and the run's number.
#
# usage: chaos.sh --runs N [--out DIR] [--seed S] [--robots R] [--scenario FILE]
#                 [--hosts K] [--domain D] [--secure] [--transport shm|udp]
#                 [--kinds "kill restart ..."]
# Prints one line per run and a table; exits non-zero if any run hung, wrote
# no summary, left a process behind, completed outside the bounds, or failed
# for any reason but the one the faults may cause: a robot lost that left
# the team unable to move M ("robot 4 lost at step 812; 5 pusher(s) of ...",
# the controller's own judgement of manning). Such a run has failed cleanly;
# one that failed otherwise ("physics server silent", "stalled") had its
# team and is a violation.
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
runs=""
out="$root/results/chaos"
seed=1
robots=6
scenario="$root/scenarios/exp6_maze.yaml"
hosts=0
domain=98
secure=()
transport=""  # run_experiment.sh's own: shm, or udp with --hosts
kinds=""
robot_timeout=3
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --hosts) hosts="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --secure) secure=(--secure); shift ;;
    --kinds) kinds="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "chaos: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for n in "$runs" "$seed" "$robots" "$hosts" "$domain"; do
  case "$n" in ''|*[!0-9]*) echo "chaos: --runs N is required; --runs, --seed, --robots, --hosts, --domain take whole numbers" >&2; exit 2 ;; esac
done
mkdir -p "$out"
if [ -z "$kinds" ]; then
  kinds="kill pause_short pause_long restart spawn planner"
  [ "$hosts" != 0 ] && kinds="$kinds link"
fi
for k in $kinds; do
  case "$k" in
    kill|pause_short|pause_long|restart|spawn|planner) ;;
    link) [ "$hosts" != 0 ] || { echo "chaos: --kinds: link needs --hosts" >&2; exit 2; } ;;
    *) echo "chaos: --kinds: unknown fault '$k' (kill pause_short pause_long restart spawn planner link)" >&2; exit 2 ;;
  esac
done
read -r -a kind_list <<<"$kinds"
alive() { pgrep -f "rp_[a-z]* --domain $domain " >/dev/null; }
robot_pid() { pgrep -f "rp_robot --domain $domain .*--id $1( |$)" | head -1; }

# fault KIND ID R1 R2: one fault now, on robot ID (R1, R2: its random
# draws); prints what it did. It runs in $(...), and a subshell reseeds
# RANDOM: every draw is the caller's, so that --seed replays a campaign.
fault() {
  local kind="$1" id="$2" r1="$3" r2="$4" pid
  pid="$(robot_pid "$id")"
  case "$kind" in
    kill|restart|pause_short|pause_long)
      [ -n "$pid" ] || { echo "none(robot $id gone)"; return; } ;;
  esac
  case "$kind" in
    kill) kill -KILL "$pid"; echo "kill robot $id" ;;
    pause_short|pause_long)
      local s
      if [ "$kind" = pause_short ]; then s=$((r1 % 2 + 1)); else s=$((robot_timeout + 2 + r1 % 3)); fi
      kill -STOP "$pid"
      (sleep "$s"; kill -CONT "$pid" 2>/dev/null) &
      echo "$kind robot $id ${s}s" ;;
    restart)
      kill -KILL "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      "$here/spawn_robot.sh" --domain "$domain" --id "$id" --restart >/dev/null 2>&1
      echo "restart robot $id" ;;
    spawn) "$here/spawn_robot.sh" --domain "$domain" >/dev/null 2>&1; echo "spawn" ;;
    planner)
      local p cmd
      p="$(pgrep -f "rp_planner --domain $domain " | head -1)"
      [ -n "$p" ] || { echo "none(planner gone)"; return; }
      cmd="$(tr '\0' ' ' <"/proc/$p/cmdline")"
      kill -KILL "$p"
      # It stops by itself on the run's terminal status.
      (sleep 1; $cmd >>"$dir/logs/planner.restarted.log" 2>&1 &) &
      echo "planner killed and restarted" ;;
    link)
      local h=$((r1 % hosts + 1)) s=$((r2 % 8 + 1))
      "$here/partition_host.sh" --domain "$domain" --host "$h" --seconds "$s" >/dev/null 2>&1 &
      echo "link host $h ${s}s" ;;
  esac
}

RANDOM=$seed
completed=0 clean=0 hangs=0 nosummary=0 leftover=0 violations=0 faults=0
results="$out/chaos.tsv"
printf 'run\tfaults\toutcome\tfailure\n' >"$results"
for run in $(seq "$runs"); do
  RANDOM=$((seed * 1000 + run))
  dir="$out/run_$run"
  rm -rf "$dir"
  args=(--scenario "$scenario" --robots "$robots" --domain "$domain" --out "$dir" --quiet --seed "$run"
    --robot-timeout "$robot_timeout" --timeout 240 "${secure[@]}")
  [ -n "$transport" ] && args+=(--transport "$transport")
  [ "$hosts" != 0 ] && args+=(--hosts "$hosts" --discovery core)
  "$here/run_experiment.sh" "${args[@]}" >"$dir.log" 2>&1 &
  launcher=$!
  # Faults start once the lockstep runs (progress past step 50).
  for _ in $(seq 600); do
    step="$(sed -n 's/^step \([0-9]*\).*/\1/p' "$dir/progress.txt" 2>/dev/null)"
    [ -n "$step" ] && [ "$step" -gt 50 ] && break
    kill -0 "$launcher" 2>/dev/null || break
    sleep 0.1
  done
  did=()
  nf=$((RANDOM % 3 + 1))
  for _ in $(seq "$nf"); do
    kill -0 "$launcher" 2>/dev/null || break
    fkind="${kind_list[$((RANDOM % ${#kind_list[@]}))]}" fid=$((RANDOM % robots + 1)) r1=$RANDOM r2=$RANDOM
    did+=("$(fault "$fkind" "$fid" "$r1" "$r2")")
    faults=$((faults + 1))
    sleep "0.$((RANDOM % 9 + 1))"
  done
  # The launcher's own --timeout is 240 s; 300 s here is a hang.
  outcome=""
  for _ in $(seq 3000); do kill -0 "$launcher" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$launcher" 2>/dev/null; then
    outcome="hang"; hangs=$((hangs + 1))
    kill -INT "$launcher"; sleep 5; kill -KILL "$launcher" 2>/dev/null
  fi
  wait "$launcher" 2>/dev/null
  # Processes of the run (a restarted planner or a spawned robot included)
  # leave by themselves within their peer bounds once the run is over: a
  # robot spawned as the run ended, which never met its controller, waits
  # out its 60-s join bound.
  for _ in $(seq 750); do alive || break; sleep 0.1; done
  if alive; then
    leftover=$((leftover + 1))
    # Which ones, so that a left process can be told from the log.
    left="$(pgrep -af "rp_[a-z]* --domain $domain " | sed -n 's/^[0-9]* [^ ]*\/\(rp_[a-z]*\) .*--id \([0-9]*\).*/\1 \2/p; t; s/^[0-9]* [^ ]*\/\(rp_[a-z]*\) .*/\1/p' | paste -sd+)"
    outcome="${outcome:+$outcome,}left_behind($left)"
    pkill -KILL -f "rp_[a-z]* --domain $domain "
  fi
  failure=""
  if [ ! -f "$dir/summary.json" ]; then
    nosummary=$((nosummary + 1)); outcome="${outcome:+$outcome,}no_summary"
  else
    verdict="$(python3 - "$dir/summary.json" <<'PY'
import json, re, sys
s = json.load(open(sys.argv[1]))
d = s.get("object_diameter") or 1.0
def pct(v):
    return None if v is None else 100.0 * v / d
dev = s.get("deviation") or {}
push = pct((dev.get("push") or {}).get("max"))
rot = pct((dev.get("rotate") or {}).get("max"))
within = (push is None or push <= 2.0) and (rot is None or rot <= 5.0)
if s.get("completed"):
    print("completed" if within else "completed_out_of_bounds", "")
else:
    f = (s.get("failure") or "").replace("\t", " ")
    if not f:
        print("failed_without_reason", f)
    elif re.match(r"robot [0-9]+ lost at step [0-9]+; ", f):
        print("failed", f)
    else:
        print("failed_though_manned", f)
PY
)"
    kind="${verdict%% *}"
    failure="${verdict#* }"
    case "$kind" in
      completed) completed=$((completed + 1)) ;;
      failed) clean=$((clean + 1)) ;;
      *) violations=$((violations + 1)) ;;
    esac
    outcome="${outcome:+$outcome,}$kind"
  fi
  list="$(IFS=';'; echo "${did[*]}")"
  printf '%s\t%s\t%s\t%s\n' "$run" "$list" "$outcome" "$failure" >>"$results"
  echo "chaos: run $run: $list -> $outcome${failure:+ ($failure)}"
done

echo
echo "| runs | faults injected | completed | failed cleanly | manned but failed, out of bounds or no reason | hangs | without a summary | left processes |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|"
echo "| $runs | $faults | $completed | $clean | $violations | $hangs | $nosummary | $leftover |"
echo "chaos: per run in $results"
[ $hangs -eq 0 ] && [ $nosummary -eq 0 ] && [ $leftover -eq 0 ] && [ $violations -eq 0 ]
