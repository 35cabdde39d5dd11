# shellcheck shell=bash
# Runs a plan of jobs a few at a time, each in a numbered slot (a DDS domain
# offset): slots_run J FUNC ITEM... calls `FUNC index slot item` in the
# background for every item, at most J at once, and a job takes a slot no
# running job holds, so two runs never share a domain however long one of
# them takes. Returns when every job has ended. Sourced by campaign.sh and
# repeat.sh.
slots_run() {
  local jobs="$1" func="$2"
  shift 2
  local -a slots=() items=("$@")
  local j k free
  for (( j = 0; j < jobs; j++ )); do slots[j]=""; done
  for k in "${!items[@]}"; do
    while true; do
      free=-1
      for (( j = 0; j < jobs; j++ )); do
        if [ -z "${slots[j]}" ] || ! kill -0 "${slots[j]}" 2>/dev/null; then free=$j; break; fi
      done
      [ "$free" -ge 0 ] && break
      wait -n 2>/dev/null || sleep 1
    done
    "$func" "$k" "$free" "${items[$k]}" &
    slots[free]=$!
  done
  wait
}
