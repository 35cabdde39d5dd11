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

usage() {
  cat <<EOF
usage: $(basename "$0") [--domain D] [--id N] [--discovery simple|server] [--discovery-server IP:PORT]

  --domain D   domain of the running experiment (default: 0)
  --id N       robot id (default: one more than the highest id of the run)
  --discovery simple|server, --discovery-server IP:PORT
               how the robot finds the run (default: as the run does; with
               server it joins through the run's Discovery Server)

The experiment must have been started by run_experiment.sh on this machine;
the new robot's log goes to the run's DIR/logs/robot_<id>.log.
EOF
}

while [ $# -gt 0 ]; do
  case "$1" in
    --domain) domain="$2"; shift 2 ;;
    --id) id="$2"; shift 2 ;;
    --discovery) discovery="$2"; shift 2 ;;
    --discovery-server) discovery_server="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "spawn_robot: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

run_file="${RP_RUN_DIR:-/tmp/rigorpush}/domain_${domain}.env"
if [ ! -f "$run_file" ]; then
  echo "spawn_robot: no experiment is running on domain $domain ($run_file not found)" >&2
  exit 2
fi
# shellcheck source=/dev/null
. "$run_file"   # RP_SCENARIO, RP_TRANSPORT, RP_OUT, RP_LOG_LEVEL, RP_DISCOVERY, RP_DISCOVERY_SERVER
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
if [ -e "$log" ]; then
  echo "spawn_robot: robot $id already has a log in this run; pick another --id" >&2
  exit 2
fi
nohup "$bin/rp_robot" --domain "$domain" --transport "$RP_TRANSPORT" --log-level "$RP_LOG_LEVEL" \
  --discovery "$discovery" --discovery-server "$discovery_server" \
  --scenario "$RP_SCENARIO" --id "$id" >"$log" 2>&1 &
echo "spawn_robot: robot $id started (pid $!), log $log"
