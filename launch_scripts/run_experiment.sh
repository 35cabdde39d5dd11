#!/usr/bin/env bash
# Runs one experiment as separate processes: planner, physics server,
# controller and one rp_robot per robot, all on one DDS domain. Waits for the
# controller to finish (or a timeout), stops exactly the processes it
# started, and exits non-zero if the run failed.
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
bin="${RP_BIN_DIR:-$root/build/bin}"

scenario="$root/scenarios/exp1_rectangle.yaml"
robots=""
out=""
seed=1
domain=0
transport=""
discovery=""
discovery_server=""
hosts=0
remote_robots=0
register_timeout=""
timeout=900
robot_timeout=5
log_level=info
max_steps=""
robot_trace=""
capture=0
inject_loss=0
hop_log=0
quiet=0
record=0
view_port=""
secure=0
certs="${RP_CERTS_DIR:-$root/build/certs}"

usage() {
  cat <<EOF
usage: $(basename "$0") [--scenario FILE] [--robots N] [--out DIR] [--seed S] [--domain D]
                        [--transport shm|udp] [--discovery simple|server|core] [--discovery-server IP:PORT]
                        [--hosts K | --remote-robots] [--register-timeout SECONDS]
                        [--timeout SECONDS] [--robot-timeout SECONDS]
                        [--log-level LEVEL] [--max-steps N] [--capture] [--robot-trace] [--hop-log] [--quiet]
                        [--record] [--view PORT] [--secure [--certs DIR]]

  --scenario FILE       scenario YAML (default: scenarios/exp1_rectangle.yaml)
  --robots N            robot processes to start (default: the scenario's robots.count)
  --out DIR             results directory (default: results/<scenario>_<N>r_s<seed>)
  --seed S              seed of the run (default: 1)
  --domain D            DDS domain id (default: 0); parallel runs need different ones
  --transport shm|udp   shm: shared memory (robots: + data-sharing); udp: all user data on UDPv4
  --discovery simple|server|core
                        simple (default): every participant meets every other; server: the script
                        starts a Fast DDS Discovery Server (fast-discovery-server) and every process
                        is its client; core: no multicast, every process announces itself to the
                        planner, physics server and controller (well-known ports on the core host),
                        so a robot meets those three and no other robot
  --discovery-server IP:PORT
                        where that server listens (default 127.0.0.1:7000+domain)
  --hosts K             emulate K + 1 hosts on this machine (needs root): network namespaces joined by
                        veth pairs to a bridge; the Discovery Server, planner, physics server and
                        controller on the core host 10.201.D.1, the robots spread over robot hosts
                        10.201.D.2 ... in blocks of consecutive ids; udp, and server (default) or
                        core discovery.
                        Every namespace and link is removed when the run ends, however it ends
  --remote-robots       start no robot here: the run waits for its robots to be started on other
                        machines with spawn_robot.sh --join IP:PORT (docs/scale.md, "Several hosts")
  --register-timeout S  the controller waits this long for every robot to register, and each robot
                        as long for the controller (default 120 and 60)
  --timeout SECONDS     give up on the run after this long (default: 900)
  --robot-timeout S     a robot silent this long for one step is lost (default: 5)
  --max-steps N         end the run after N time-steps (default: the scenario's controller.max_steps)
  --robot-trace         also write DIR/robots.csv: every robot's position and behaviour per step
  --quiet               no progress line (by default one refreshed line on a terminal: step, task,
                        share of the path, deviation, steps/s, ETA; a plain line every 10 s otherwise)
  --record              record every rp/ topic to DIR/run.mcap (rp_record: raw CDR per topic, a
                        foxglove.SceneUpdate /scene channel, the scenario and plan attached); replay
                        it with rp_replay, watch it with rp_view --replay, or open it in Foxglove
  --view PORT           watch the run in a browser at http://127.0.0.1:PORT/ (rp_view, live; stopped
                        with the run: watch a recording again with rp_view --replay DIR/run.mcap)
  --secure              DDS Security: every process authenticates with its own certificate, obeys
                        its signed permissions (a robot writes only its own commands and requests and
                        reads only its own state and replies) and encrypts discovery, every RTPS
                        message and the user data; make_certs.sh is run first (docs/security.md).
                        With simple or core discovery
  --certs DIR           with --secure: the certificates (default: \$RP_CERTS_DIR or build/certs);
                        identities the run needs and DIR lacks are added
  --hop-log             every process keeps the times of its lockstep hops and writes
                        DIR/logs/hops_<process>.csv at its end; launch_scripts/hop_times.py DIR
                        prints where a step's time goes
  --inject-loss P       test aid: every process silently drops this share of its lockstep samples
  --capture             with --transport udp: capture the run on lo with tshark and add the bytes
                        on the wire per topic to summary.json (traffic.rtps_bytes); needs root

Writes DIR/summary.json, DIR/trace.csv, DIR/plot_path.svg, DIR/plot_deviation.svg,
DIR/report.md and DIR/logs/<process>.log.
EOF
}

while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    --discovery) discovery="$2"; shift 2 ;;
    --discovery-server) discovery_server="$2"; shift 2 ;;
    --hosts) hosts="$2"; shift 2 ;;
    --remote-robots) remote_robots=1; shift ;;
    --register-timeout) register_timeout="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --robot-timeout) robot_timeout="$2"; shift 2 ;;
    --log-level) log_level="$2"; shift 2 ;;
    --max-steps) max_steps="$2"; shift 2 ;;
    --robot-trace) robot_trace=1; shift ;;
    --capture) capture=1; shift ;;
    --hop-log) hop_log=1; shift ;;
    --quiet) quiet=1; shift ;;
    --record) record=1; shift ;;
    --view) view_port="$2"; shift 2 ;;
    --secure) secure=1; shift ;;
    --certs) certs="$2"; shift 2 ;;
    --inject-loss) inject_loss="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run_experiment: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

for exe in rp_scenario_check rp_planner rp_physics rp_controller rp_robot; do
  if [ ! -x "$bin/$exe" ]; then
    echo "run_experiment: $bin/$exe not found; build first: cmake -S . -B build && cmake --build build -j2" >&2
    exit 2
  fi
done
# shellcheck source=launch_scripts/netns_hosts.sh
. "$here/netns_hosts.sh"
if [ "$hosts" != 0 ]; then
  if ! why="$(hosts_check "$domain" "$hosts")"; then echo "run_experiment: $why" >&2; exit 2; fi
  # Hosts meet over the network: user data on UDPv4, discovery through the
  # server's locator (no multicast between machines is assumed).
  [ "${transport:-udp}" = udp ] || { echo "run_experiment: --hosts: robots on other hosts need --transport udp" >&2; exit 2; }
  [ "${discovery:-server}" != simple ] || { echo "run_experiment: --hosts: no multicast between hosts is assumed: --discovery server or core" >&2; exit 2; }
  [ $remote_robots -eq 0 ] || { echo "run_experiment: --hosts and --remote-robots: choose one" >&2; exit 2; }
  transport=udp
  discovery="${discovery:-server}"
fi
transport="${transport:-shm}"
discovery="${discovery:-simple}"
case "$transport" in shm|udp) ;; *) echo "run_experiment: --transport: must be shm or udp" >&2; exit 2 ;; esac
case "$discovery" in simple|server|core) ;; *) echo "run_experiment: --discovery: must be simple, server or core" >&2; exit 2 ;; esac
if [ "$discovery" = server ] && ! command -v fast-discovery-server >/dev/null; then
  echo "run_experiment: --discovery server needs fast-discovery-server (Debian's fastdds-tools; launch_scripts/install_deps.sh installs it)" >&2
  exit 2
fi
if [ $capture -eq 1 ]; then
  if [ "$transport" != udp ]; then
    echo "run_experiment: --capture needs --transport udp (shared-memory traffic never reaches lo)" >&2
    exit 2
  fi
  if ! command -v tshark >/dev/null; then
    echo "run_experiment: --capture needs tshark (launch_scripts/install_deps.sh installs it)" >&2
    exit 2
  fi
fi
for n in "$seed" "$domain" "$timeout" ${register_timeout:+"$register_timeout"}; do
  case "$n" in ''|*[!0-9]*) echo "run_experiment: --seed, --domain, --timeout and --register-timeout take whole numbers" >&2; exit 2 ;; esac
done
if [ $capture -eq 1 ] && [ "$hosts" != 0 ]; then
  echo "run_experiment: --capture sees lo only; with --hosts the traffic crosses the namespaces' bridge" >&2
  exit 2
fi

if [ -n "$view_port" ]; then
  case "$view_port" in ''|*[!0-9]*) echo "run_experiment: --view: '$view_port' is not a port number" >&2; exit 2 ;; esac
  [ "$hosts" = 0 ] || { echo "run_experiment: --view: the page would be served inside the core host's namespace, out of the browser's reach; use --record and rp_view --replay" >&2; exit 2; }
fi

if [ $secure -eq 1 ] && [ "$discovery" = server ]; then
  echo "run_experiment: --secure with --discovery server: the Discovery Server has no identity of its own here; use --discovery core (or simple)" >&2
  exit 2
fi

# Refuse a bad scenario before starting anything.
count_args=()
[ -n "$robots" ] && count_args=(--robots "$robots")
if ! count="$("$bin/rp_scenario_check" "$scenario" "${count_args[@]}" --print-count)"; then
  exit 2
fi
name="$(basename "$scenario" .yaml)"
[ -n "$out" ] || out="$root/results/${name}_${count}r_s${seed}"
mkdir -p "$out/logs"
# A results directory holds one run: clear what an earlier run left there.
rm -f "$out/summary.json" "$out/trace.csv" "$out"/plot_*.svg "$out/report.md" "$out"/capture* "$out"/logs/*.log "$out"/logs/hops_*.csv \
  "$out"/progress.txt* "$out/run.mcap"

core_ip=127.0.0.1
[ "$hosts" != 0 ] && core_ip="$(hosts_ip "$domain" 0)"
[ -n "$discovery_server" ] || discovery_server="$core_ip:$((7000 + domain))"
case "$discovery_server" in
  *.*.*.*:[0-9]*) ;;
  *) echo "run_experiment: --discovery-server: '$discovery_server': expected IPv4:PORT" >&2; exit 2 ;;
esac
common=(--domain "$domain" --transport "$transport" --log-level "$log_level" --inject-loss "$inject_loss"
  --discovery "$discovery" --discovery-server "$discovery_server" --core-host "$core_ip")
if [ $secure -eq 1 ]; then
  if ! made="$("$here/make_certs.sh" --dir "$certs" --robots "$count")"; then
    echo "run_experiment: --secure: make_certs.sh failed" >&2
    exit 2
  fi
  certs="$(cd "$certs" && pwd)"
  # Every participant's handshakes take longer as the run grows (N of them
  # for a core node; N more for each robot with simple discovery), so the
  # wait before a rejoin does too: 10 s, and half a second per robot.
  common+=(--secure --certs "$certs" --rejoin-after $((10 + count / 2)))
fi
pids=()
names=()
[ $hop_log -eq 1 ] && export RP_HOP_LOG="$out/logs"
start() {  # start NAME CMD...: one background process, its log under DIR/logs
  local pname="$1"; shift
  $netns_exec "$@" >"$out/logs/$pname.log" 2>&1 &
  pids+=("$!")
  names+=("$pname")
}

stop_all() {
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 50); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && return
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  # A process killed hard leaves its shared-memory segments behind.
  command -v fastdds >/dev/null && fastdds shm clean >/dev/null 2>&1
}
interrupted=0
trap 'interrupted=1' INT TERM
netns_exec=""
if [ "$hosts" != 0 ]; then
  # Removed on every way out, Ctrl-C and failures included; a run killed
  # hard leaves them to the next run on its domain, which removes them first.
  trap 'hosts_remove "$domain"' EXIT
  if ! why="$(hosts_create "$domain" "$hosts")"; then echo "run_experiment: --hosts: $why" >&2; exit 2; fi
  netns_exec="ip netns exec $(hosts_ns "$domain" 0)"
fi

# spawn_robot.sh finds the running experiment of a domain through this file.
run_dir="${RP_RUN_DIR:-/tmp/rigorpush}"
mkdir -p "$run_dir"
run_file="$run_dir/domain_${domain}.env"
scenario_abs="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"
out_abs="$(cd "$out" && pwd)"
printf 'RP_SCENARIO=%q\nRP_TRANSPORT=%q\nRP_OUT=%q\nRP_LOG_LEVEL=%q\nRP_DISCOVERY=%q\nRP_DISCOVERY_SERVER=%q\nRP_HOSTS=%q\nRP_CORE_HOST=%q\nRP_SECURE=%q\nRP_CERTS=%q\n' \
  "$scenario_abs" "$transport" "$out_abs" "$log_level" "$discovery" "$discovery_server" "$hosts" "$core_ip" \
  "$secure" "$certs" >"$run_file"

capture_pid=""
if [ $capture -eq 1 ]; then
  # One line per user DATA submessage: topic (learnt from discovery, so the
  # capture starts first) and frame length. Discovery and acknacks are
  # counted apart, as all RTPS frames on the domain's ports.
  pb=$((7400 + 250 * domain))
  tshark -i lo -f "udp portrange $pb-$((pb + 249))" -w "$out/capture.pcapng" >"$out/logs/tshark.log" 2>&1 &
  capture_pid=$!
  for _ in $(seq 50); do grep -q "Capturing on" "$out/logs/tshark.log" 2>/dev/null && break; sleep 0.1; done
fi

if [ "$discovery" = server ]; then
  # The server first: a client that finds no server retries, but every
  # second of that is discovery time.
  start discovery fast-discovery-server -i 0 -l "${discovery_server%:*}" -p "${discovery_server##*:}"
  listening=0
  for _ in $(seq 50); do
    $netns_exec ss -Hlun "sport = :${discovery_server##*:}" 2>/dev/null | grep -q . && { listening=1; break; }
    kill -0 "${pids[0]}" 2>/dev/null || break
    sleep 0.1
  done
  if [ $listening -eq 0 ]; then
    echo "run_experiment: the Discovery Server did not listen on $discovery_server within 5 s; see $out/logs/discovery.log" >&2
    stop_all
    rm -f "$run_file"
    exit 2
  fi
fi
record_pid=""
if [ $record -eq 1 ]; then
  # First, so that it hears every sample from the plan request on; stopped
  # last, so that it hears every node's report. Not at a lower priority: a
  # starved recorder fell behind the robots' small shared-memory segments,
  # whose buffers are then reused under it (77 requests lost in one run).
  $netns_exec "$bin/rp_record" "${common[@]}" --scenario "$scenario" --robots "$count" --out "$out/run.mcap" \
    >"$out/logs/record.log" 2>&1 &
  record_pid=$!
  for _ in $(seq 100); do grep -q "recording every" "$out/logs/record.log" 2>/dev/null && break; sleep 0.1; done
  if ! grep -q "recording every" "$out/logs/record.log" 2>/dev/null; then
    echo "run_experiment: rp_record did not start within 10 s; see $out/logs/record.log" >&2
    kill -KILL "$record_pid" 2>/dev/null
    exit 2
  fi
fi
view_pid=""
if [ -n "$view_port" ]; then
  # At a lower priority than the run (a frame it misses is drawn by the next).
  nice -n 10 "$bin/rp_view" "${common[@]}" --scenario "$scenario" --robots "$count" --port "$view_port" >"$out/logs/view.log" 2>&1 &
  view_pid=$!
  for _ in $(seq 100); do grep -q "rp_view: " "$out/logs/view.log" 2>/dev/null && break; kill -0 "$view_pid" 2>/dev/null || break; sleep 0.1; done
  if ! grep -q "rp_view: " "$out/logs/view.log" 2>/dev/null; then
    echo "run_experiment: rp_view did not start; $(tail -1 "$out/logs/view.log" 2>/dev/null)" >&2
    kill -KILL "$view_pid" 2>/dev/null
    [ -n "$record_pid" ] && kill -KILL "$record_pid" 2>/dev/null
    exit 2
  fi
  echo "run_experiment: watch the run at $(grep -o 'http://[^ ]*' "$out/logs/view.log" | head -1)"
fi
# This run's planner: it leaves by the robots' bound if no controller comes
# (or 10 s after it left), as one restarted after the run would.
start planner "$bin/rp_planner" "${common[@]}" --scenario "$scenario" --peer-timeout "${register_timeout:-60}"
start physics "$bin/rp_physics" "${common[@]}" --scenario "$scenario" --robots "$count" --seed "$seed" --robot-timeout "$robot_timeout"
controller_args=(--scenario "$scenario" --robots "$count" --seed "$seed" --out "$out")
[ -n "$max_steps" ] && controller_args+=(--max-steps "$max_steps")
[ -n "$robot_trace" ] && controller_args+=(--robot-trace)
[ -n "$register_timeout" ] && controller_args+=(--register-timeout "$register_timeout")
start controller "$bin/rp_controller" "${common[@]}" "${controller_args[@]}"
controller_pid="${pids[$(( ${#pids[@]} - 1 ))]}"
if [ -n "$record_pid" ]; then
  # The robots once the recorder reads every topic the physics server and
  # the controller write (it says so): then it hears the first replies and
  # states too. Only the readers' side can tell who matched whom.
  for _ in $(seq 100); do grep -q "hears the run's writers" "$out/logs/record.log" 2>/dev/null && break; sleep 0.1; done
  grep -q "hears the run's writers" "$out/logs/record.log" 2>/dev/null ||
    echo "run_experiment: the recorder does not read every topic of the run after 10 s; starting the robots anyway" >&2
fi
core_netns_exec="$netns_exec"
secure_wave=8
# A robot waits for the controller as long as the controller waits for it.
robot_args=()
[ -n "$register_timeout" ] && robot_args=(--peer-timeout "$register_timeout")
[ $record -eq 1 ] && robot_args+=(--expect-readers 2)
[ $remote_robots -eq 1 ] && count_here=0 || count_here="$count"
for i in $(seq 1 "$count_here"); do
  # Consecutive ids per host: the deal goes pusher, left, right in id
  # order, so a host holds some of every team and losing one host takes a
  # share of each, not a whole specialty.
  [ "$hosts" != 0 ] && netns_exec="ip netns exec $(hosts_ns "$domain" $(( (i - 1) * hosts / count + 1 )))"
  start "robot_$i" "$bin/rp_robot" "${common[@]}" --scenario "$scenario" --id "$i" "${robot_args[@]}"
  if [ $secure -eq 1 ] && [ $((i % secure_wave)) -eq 0 ] && [ "$i" -lt "$count_here" ]; then
    # Secure robots in waves: each handshake with the core nodes is a few
    # messages and signatures, and a crowd of them at once made Fast DDS
    # 2.9 wedge or time out most of them (28 of 48 never linked). The next
    # wave starts once the controller registered this one, or after 30 s.
    for _ in $(seq 300); do
      [ "$(grep -c 'registered (' "$out/logs/controller.log" 2>/dev/null)" -ge "$i" ] && break
      kill -0 "$controller_pid" 2>/dev/null || break
      sleep 0.1
    done
  fi
done
netns_exec="$core_netns_exec"
where=""
[ "$hosts" != 0 ] && where=", core host $core_ip and $hosts robot hosts"
[ $remote_robots -eq 1 ] && where=", robots to join from elsewhere through $discovery_server"
secured=""
[ $secure -eq 1 ] && secured=", secure"
echo "run_experiment: $name with $count robots (seed $seed, domain $domain, $transport, $discovery discovery$secured$where): ${#pids[@]} processes started"

# The controller's DIR/progress.txt: refreshed in place on a terminal,
# a plain line every 10 s otherwise.
tty_progress=0
[ -t 1 ] && tty_progress=1
progress_printed=0
show_progress() {
  [ $quiet -eq 0 ] && [ -f "$out/progress.txt" ] || return 0
  local line now
  line="$(cat "$out/progress.txt" 2>/dev/null)"
  [ -n "$line" ] || return 0
  if [ $tty_progress -eq 1 ]; then
    printf '\r\033[K%s' "$line"
    progress_printed=1
  else
    now=$(date +%s)
    if [ $((now - progress_printed)) -ge 10 ]; then
      echo "run_experiment: $line"
      progress_printed=$now
    fi
  fi
}

deadline=$(( $(date +%s) + timeout ))
rc=""
while [ -z "$rc" ]; do
  show_progress
  if [ $interrupted -eq 1 ]; then
    echo "run_experiment: interrupted; stopping the processes" >&2
    kill -TERM "$controller_pid" 2>/dev/null
    wait "$controller_pid"
    rc=130
    break
  fi
  if ! kill -0 "$controller_pid" 2>/dev/null; then
    wait "$controller_pid"
    rc=$?
    break
  fi
  if [ "$(date +%s)" -ge "$deadline" ]; then
    echo "run_experiment: timed out after ${timeout} s" >&2
    kill -TERM "$controller_pid" 2>/dev/null
    wait "$controller_pid"
    rc=124
    break
  fi
  sleep 0.2
done
[ $tty_progress -eq 1 ] && [ $progress_printed -eq 1 ] && echo
stop_all
if [ -n "$view_pid" ]; then
  kill -INT "$view_pid" 2>/dev/null
  for _ in $(seq 50); do kill -0 "$view_pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$view_pid" 2>/dev/null
  wait "$view_pid" 2>/dev/null
fi
if [ -n "$record_pid" ]; then
  # The recorder drains what it heard and writes the file's summary.
  kill -INT "$record_pid" 2>/dev/null
  for _ in $(seq 600); do kill -0 "$record_pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$record_pid" 2>/dev/null
  wait "$record_pid" 2>/dev/null
  grep "rp_record: " "$out/logs/record.log" | sed 's/^rp_record: /run_experiment: recorded /'
fi
rm -f "$run_file" "$run_file.lock"
trap - INT TERM

if [ -n "$capture_pid" ]; then
  sleep 0.5
  kill -INT "$capture_pid" 2>/dev/null
  wait "$capture_pid" 2>/dev/null
  if [ -f "$out/summary.json" ]; then
    tshark -r "$out/capture.pcapng" -Y 'rtps.sm.id == 0x15 && !(rtps.sm.wrEntityId.entityKind & 0xc0)' \
      -T fields -E occurrence=f -e rtps.param.topicName -e frame.len >"$out/capture_data.tsv" 2>/dev/null
    tshark -r "$out/capture.pcapng" -T fields -e frame.len >"$out/capture_all.tsv" 2>/dev/null
    python3 "$here/add_wire_bytes.py" "$out/summary.json" "$out/capture_data.tsv" "$out/capture_all.tsv"
  fi
fi

if [ ! -f "$out/summary.json" ] && [ "$rc" -ne 130 ] && [ -x "$bin/rp_postmortem" ]; then
  # The controller died before writing its summary: say so, from the trace
  # it kept on disk (flushed twice a second).
  if [ "$rc" -gt 128 ]; then why="the controller died (signal $((rc - 128)))"; else why="the controller exited with code $rc without a summary"; fi
  "$bin/rp_postmortem" --out "$out" --reason "$why" --scenario "$name" --robots "$count" --seed "$seed" | sed 's/^rp_postmortem: /run_experiment: /'
fi
if [ -f "$out/summary.json" ]; then
  echo "run_experiment: results in $out/summary.json and $out/trace.csv (logs in $out/logs/)"
else
  echo "run_experiment: no summary written; see the logs in $out/logs/" >&2
fi
if [ "$rc" -ne 0 ]; then
  reason="$(grep -o '"failure": "[^"]*"' "$out/summary.json" 2>/dev/null | head -1)"
  echo "run_experiment: run failed (exit $rc) ${reason}" >&2
fi
exit "$rc"
