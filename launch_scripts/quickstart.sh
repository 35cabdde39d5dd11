#!/usr/bin/env bash
# Installs, builds and runs the default experiment: thesis experiment 1 (a
# rectangular box with a rotation) pushed by 12 robots, each its own
# process. Extra arguments go to run_experiment.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/build.sh"
exec "$root/launch_scripts/run_experiment.sh" --scenario "$root/scenarios/exp1_rectangle.yaml" --robots 12 \
  --out "$root/results/quickstart" "$@"
