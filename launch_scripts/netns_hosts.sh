#!/usr/bin/env bash
# Emulated hosts on one machine, sourced by run_experiment.sh, spawn_robot.sh
# and partition_host.sh. A run on domain D with K robot hosts gets K + 1
# network namespaces: rp<D>h0 (the core host: Discovery Server, planner,
# physics server, controller) and rp<D>h1 ... rp<D>h<K> (robots). Each robot
# host is joined to the core host by a veth pair whose core end is a port of
# the bridge rp<D>br inside rp<D>h0, so the emulated network touches nothing
# of the machine's own: nothing is added to the root namespace but the
# namespaces' names. Addresses are 10.201.D.1 (core) and 10.201.D.(1 + i)
# (robot host i), /24. Needs root (CAP_NET_ADMIN and CAP_SYS_ADMIN).

hosts_ns() { echo "rp${1}h${2}"; }              # hosts_ns D I: host I's namespace
hosts_ip() { echo "10.201.${1}.$((1 + $2))"; }  # hosts_ip D I: host I's address
hosts_link() { echo "rp${1}v${2}"; }            # hosts_link D I: host I's veth, both ends' name

# hosts_check D K: can this machine make K robot hosts for domain D?
hosts_check() {
  local d="$1" k="$2"
  case "$k" in ''|*[!0-9]*) echo "--hosts: must be a whole number, got '$k'"; return 1 ;; esac
  case "$d" in ''|*[!0-9]*) echo "--domain: must be a whole number, got '$d'"; return 1 ;; esac
  if [ "$k" -lt 1 ] || [ "$k" -gt 250 ]; then echo "--hosts: must be 1..250, got $k"; return 1; fi
  if [ "$d" -gt 232 ]; then echo "--hosts: the domain must be at most 232 (its address is 10.201.<domain>.0/24)"; return 1; fi
  if [ "$(id -u)" -ne 0 ]; then echo "--hosts: emulating hosts needs root (network namespaces)"; return 1; fi
  if ! command -v ip >/dev/null; then echo "--hosts: needs ip (iproute2; launch_scripts/install_deps.sh installs it)"; return 1; fi
  return 0
}

# hosts_remove D: removes every namespace and link of domain D (idempotent:
# a namespace's veth ends and bridge go with it).
hosts_remove() {
  local d="$1" ns
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^rp${d}h[0-9]+$"); do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null
    ip netns del "$ns" 2>/dev/null
  done
}

# hosts_try WHAT CMD... [\; CMD...]: runs the commands in turn; at the first
# that fails prints "cannot make WHAT: <its first error line>", removes what
# domain $d's hosts made so far and fails. (Uses the caller's $d.)
hosts_try() {
  local what="$1" arg err cmd=()
  shift
  for arg in "$@" ";"; do
    if [ "$arg" != ";" ]; then
      cmd+=("$arg")
      continue
    fi
    if ! err="$("${cmd[@]}" 2>&1)"; then
      echo "cannot make $what: ${err%%$'\n'*}"
      hosts_remove "$d"
      return 1
    fi
    cmd=()
  done
}

# hosts_create D K: the core host, K robot hosts and their links, all up.
# On failure it removes what it made and prints why.
hosts_create() {
  local d="$1" k="$2" core i ns link
  core="$(hosts_ns "$d" 0)"
  hosts_remove "$d"  # what a killed run of this domain left behind
  hosts_try "the core host's namespace $core" \
    ip netns add "$core" \; ip -n "$core" link set lo up \; ip -n "$core" link add "rp${d}br" type bridge \; \
    ip -n "$core" addr add "$(hosts_ip "$d" 0)/24" dev "rp${d}br" \; ip -n "$core" link set "rp${d}br" up || return 1
  for i in $(seq 1 "$k"); do
    ns="$(hosts_ns "$d" "$i")"
    link="$(hosts_link "$d" "$i")"
    hosts_try "robot host $i ($ns)" \
      ip netns add "$ns" \; ip -n "$ns" link set lo up \; \
      ip -n "$ns" link add "$link" type veth peer name "$link" netns "$core" \; \
      ip -n "$core" link set "$link" master "rp${d}br" \; ip -n "$core" link set "$link" up \; \
      ip -n "$ns" addr add "$(hosts_ip "$d" "$i")/24" dev "$link" \; ip -n "$ns" link set "$link" up || return 1
  done
  return 0
}

# hosts_link_set D I up|down: host I's link to the bridge (its core end, so
# the host itself sees its interface stay up, as a cable pulled at the switch).
hosts_link_set() {
  ip -n "$(hosts_ns "$1" 0)" link set "$(hosts_link "$1" "$2")" "$3"
}
