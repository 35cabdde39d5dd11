#!/usr/bin/env bash
# Takes one emulated robot host of a run started with run_experiment.sh
# --hosts K off the network and back: its link to the bridge goes down (a
# cable pulled at the switch; the host's own interface stays up) for
# --seconds S, or only down (--down) or only up (--up).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=launch_scripts/netns_hosts.sh
. "$here/netns_hosts.sh"
domain=0
host=""
seconds=""
action=""

usage() {
  cat <<USAGE
usage: $(basename "$0") [--domain D] --host I (--seconds S | --down | --up)

  --domain D    domain of the running experiment (default: 0)
  --host I      robot host 1..K of that run
  --seconds S   link down, S seconds (decimals allowed), link up again
  --down, --up  only take the link down, or only bring it up
USAGE
}

while [ $# -gt 0 ]; do
  case "$1" in
    --domain) domain="$2"; shift 2 ;;
    --host) host="$2"; shift 2 ;;
    --seconds) seconds="$2"; action=both; shift 2 ;;
    --down) action=down; shift ;;
    --up) action=up; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "partition_host: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$action" ] || { echo "partition_host: say --seconds S, --down or --up (see --help)" >&2; exit 2; }
case "$host" in ''|*[!0-9]*) echo "partition_host: --host takes a robot host number, got '$host'" >&2; exit 2 ;; esac
case "$domain" in ''|*[!0-9]*) echo "partition_host: --domain takes a whole number, got '$domain'" >&2; exit 2 ;; esac
if [ "$action" = both ] && ! [[ "$seconds" =~ ^[0-9]+(\.[0-9]+)?$ ]]; then
  echo "partition_host: --seconds takes a number of seconds, got '$seconds'" >&2
  exit 2
fi
if [ "$host" -lt 1 ] || ! ip netns list 2>/dev/null | grep -q "^$(hosts_ns "$domain" "$host")\b"; then
  echo "partition_host: no robot host $host on domain $domain (was the run started with --hosts?)" >&2
  exit 2
fi

set_link() {
  if ! hosts_link_set "$domain" "$host" "$1"; then
    echo "partition_host: could not take host $host's link $1" >&2
    exit 1
  fi
  echo "partition_host: $(date +%H:%M:%S.%N | cut -c1-12) host $host ($(hosts_ip "$domain" "$host")) link $1"
}
case "$action" in
  down) set_link down ;;
  up) set_link up ;;
  both)
    # Up again even if this script is interrupted while the link is down.
    trap 'set_link up; exit 130' INT TERM
    set_link down
    sleep "$seconds"
    set_link up
    ;;
esac
