#!/usr/bin/env bash
# Installs, builds and runs every test: unit tests in parallel, then the
# integration tests (real processes) one at a time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/build.sh"
# The independent tools the recording and viewer tests check against
# (@mcap/core, playwright-core driving Debian's Chromium), from npm.
(cd "$root/build/js" && npm ci --no-audit --no-fund --loglevel=error)
cd "$root/build"
ctest --output-on-failure -j"$(nproc)" "$@"
