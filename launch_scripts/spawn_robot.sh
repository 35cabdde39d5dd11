#!/usr/bin/env bash
# Adds one more robot agent to an experiment running on a DDS domain: the
# controller gives it the specialty with the fewest members and the physics
# server a body near the entrance. It stops by itself when the run ends.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
bin="${RP_BIN_DIR:-$root/build/bin}"
domain=0
id=""
discovery=""
discovery_server=""
host=""
join=""
join_core=""
scenario=""
count=1
log_dir=""
log_level=info
secure=""
certs=""
restart=0

usage() {
  cat <<EOF
usage: $(basename "$0") [--domain D] [--id N] [--discovery simple|server|core] [--discovery-server IP:PORT]
                        [--host I] [--secure [--certs DIR]] [--restart]
       $(basename "$0") (--join IP:PORT | --join-core IP) --scenario FILE --id N [--count M] [--domain D]
                        [--log-dir DIR] [--log-level LEVEL] [--secure --certs DIR]

  --domain D   domain of the running experiment (default: 0)
  --id N       robot id (default: one more than the highest id of the run)
  --discovery simple|server|core, --discovery-server IP:PORT
               how the robot finds the run (default: as the run does; with
               server it joins through the run's Discovery Server)
  --host I     with a run of run_experiment.sh --hosts K: start the robot on
               emulated robot host I (default: (id - 1) mod K + 1)
  --restart    --id N again after robot N died (its old log is kept as
               robot_N.K.log); refused while a robot N still runs
  --secure, --certs DIR
               DDS Security with the identity robot_<id> from DIR (made there
               with make_certs.sh if missing). The first form follows the run:
               a --secure run's robots are secure, with its certificates

The first form adds a robot to an experiment that run_experiment.sh started
on this machine; its log goes to the run's DIR/logs/robot_<id>.log.

The second form starts robots N ... N + M - 1 on this machine for a run on
another one (there: run_experiment.sh --remote-robots --transport udp and
--discovery server --discovery-server IP:PORT, or --discovery core
--core-host IP): on UDPv4, through that server (--join IP:PORT) or meeting
that core host's nodes directly (--join-core IP), with the same scenario
file; logs in --log-dir (default: the current directory) as robot_<id>.log.
EOF
}

while [ $# -gt 0 ]; do
  case "$1" in
    --domain) domain="$2"; shift 2 ;;
    --id) id="$2"; shift 2 ;;
    --discovery) discovery="$2"; shift 2 ;;
    --discovery-server) discovery_server="$2"; shift 2 ;;
    --host) host="$2"; shift 2 ;;
    --join) join="$2"; shift 2 ;;
    --join-core) join_core="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --count) count="$2"; shift 2 ;;
    --log-dir) log_dir="$2"; shift 2 ;;
    --log-level) log_level="$2"; shift 2 ;;
    --secure) secure=1; shift ;;
    --restart) restart=1; shift ;;
    --certs) certs="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "spawn_robot: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# make_secure FIRST LAST: with --secure, the identities robot_FIRST ...
# robot_LAST made where missing, and the robots' flags in secure_args.
secure_args=()
make_secure() {
  [ "$secure" = 1 ] || return 0
  certs="${certs:-${RP_CERTS_DIR:-$root/build/certs}}"
  "$here/make_certs.sh" --dir "$certs" --robots 0 --ids "$1-$2" >/dev/null ||
    { echo "spawn_robot: --secure: make_certs.sh failed" >&2; exit 2; }
  secure_args=(--secure --certs "$(cd "$certs" && pwd)")
}

if [ -n "$join" ] || [ -n "$join_core" ]; then
  [ -z "$join" ] || [ -z "$join_core" ] || { echo "spawn_robot: --join and --join-core: choose one" >&2; exit 2; }
  if [ -n "$join" ]; then how=(--discovery server --discovery-server "$join"); else how=(--discovery core --core-host "$join_core"); fi
  # Robots for a run whose core is on another machine: nothing of that run
  # is on this one but the scenario file.
  [ -n "$scenario" ] && [ -f "$scenario" ] || { echo "spawn_robot: --join needs --scenario FILE (the run's scenario)" >&2; exit 2; }
  for n in "$id" "$count" "$domain"; do
    case "$n" in ''|*[!0-9]*) echo "spawn_robot: --join needs --id N; --id, --count and --domain take whole numbers" >&2; exit 2 ;; esac
  done
  log_dir="${log_dir:-.}"
  mkdir -p "$log_dir"
  make_secure "$id" $((id + count - 1))
  for i in $(seq "$id" $((id + count - 1))); do
    nohup "$bin/rp_robot" --domain "$domain" --transport udp --log-level "$log_level" \
      "${how[@]}" "${secure_args[@]}" --scenario "$scenario" --id "$i" >"$log_dir/robot_$i.log" 2>&1 &
    echo "spawn_robot: robot $i started (pid $!), log $log_dir/robot_$i.log"
  done
  exit 0
fi

run_file="${RP_RUN_DIR:-/tmp/rigorpush}/domain_${domain}.env"
if [ ! -f "$run_file" ]; then
  echo "spawn_robot: no experiment is running on domain $domain ($run_file not found)" >&2
  exit 2
fi
# shellcheck source=/dev/null
. "$run_file"   # RP_SCENARIO, RP_TRANSPORT, RP_OUT, RP_LOG_LEVEL, RP_DISCOVERY, RP_DISCOVERY_SERVER, RP_HOSTS, RP_CORE_HOST, RP_SECURE, RP_CERTS
[ -n "$secure" ] || secure="${RP_SECURE:-0}"
[ -n "$certs" ] || certs="${RP_CERTS:-}"
[ -n "$discovery" ] || discovery="${RP_DISCOVERY:-simple}"
[ -n "$discovery_server" ] || discovery_server="${RP_DISCOVERY_SERVER:-127.0.0.1:$((7000 + domain))}"

exec 9>"$run_file.lock"
flock 9
if [ -z "$id" ]; then
  max=0
  for f in "$RP_OUT"/logs/robot_*.log; do
    [ -e "$f" ] || continue
    n="${f##*/robot_}"; n="${n%.log}"
    [ "$n" -gt "$max" ] && max="$n"
  done
  id=$((max + 1))
fi
log="$RP_OUT/logs/robot_$id.log"
if [ -e "$log" ] && [ $restart -eq 1 ]; then
  if pgrep -f "rp_robot --domain $domain .*--id $id( |$)" >/dev/null; then
    echo "spawn_robot: --restart: robot $id still runs on domain $domain" >&2
    exit 2
  fi
  k=1
  while [ -e "$RP_OUT/logs/robot_$id.$k.log" ]; do k=$((k + 1)); done
  mv "$log" "$RP_OUT/logs/robot_$id.$k.log"
fi
if [ -e "$log" ]; then
  echo "spawn_robot: robot $id already has a log in this run; pick another --id (or --restart)" >&2
  exit 2
fi
netns_exec=""
if [ "${RP_HOSTS:-0}" != 0 ]; then
  # shellcheck source=launch_scripts/netns_hosts.sh
  . "$here/netns_hosts.sh"
  [ -n "$host" ] || host=$(( (id - 1) % RP_HOSTS + 1 ))
  case "$host" in *[!0-9]*) echo "spawn_robot: --host takes a whole number, got '$host'" >&2; exit 2 ;; esac
  if [ "$host" -lt 1 ] || [ "$host" -gt "$RP_HOSTS" ]; then
    echo "spawn_robot: --host: the run has robot hosts 1..$RP_HOSTS, got $host" >&2
    exit 2
  fi
  netns_exec="ip netns exec $(hosts_ns "$domain" "$host")"
elif [ -n "$host" ]; then
  echo "spawn_robot: --host: the run on domain $domain was not started with --hosts" >&2
  exit 2
fi
make_secure "$id" "$id"
nohup $netns_exec "$bin/rp_robot" --domain "$domain" --transport "$RP_TRANSPORT" --log-level "$RP_LOG_LEVEL" \
  --discovery "$discovery" --discovery-server "$discovery_server" --core-host "${RP_CORE_HOST:-127.0.0.1}" \
  "${secure_args[@]}" --scenario "$RP_SCENARIO" --id "$id" >"$log" 2>&1 &
echo "spawn_robot: robot $id started (pid $!), log $log"
