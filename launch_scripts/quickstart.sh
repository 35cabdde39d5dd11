#!/usr/bin/env bash
# Installs, builds and runs the default experiment: the corridor scenario
# pushed by 3 robots. Extra arguments go to run_experiment.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/build.sh"
exec "$root/launch_scripts/run_experiment.sh" --scenario "$root/scenarios/corridor.yaml" --robots 3 \
  --out "$root/results/quickstart" "$@"
