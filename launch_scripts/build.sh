#!/usr/bin/env bash
# Installs what is missing, then configures and builds rigorpush in build/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/install_deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE="${RP_BUILD_TYPE:-RelWithDebInfo}"
cmake --build "$root/build" -j"$(nproc)"
