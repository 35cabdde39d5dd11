#!/usr/bin/env bash
# Installs, builds and runs every test: unit tests in parallel, then the
# integration tests (real processes) one at a time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)" "$@"
