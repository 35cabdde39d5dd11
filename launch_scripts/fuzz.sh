#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, ASan and UBSan (build-fuzz/) and
# runs each for a fixed number of executions from its seed corpus; a crash
# or sanitizer report, or an input that runs for a minute, stops the run,
# leaves the input as build-fuzz/crashes/<target>-{crash,leak,timeout,oom}-*,
# and exits non-zero. Usage:
#   launch_scripts/fuzz.sh [--runs N] [--targets "fuzz_scenario fuzz_samples"]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs=200000
targets="fuzz_scenario fuzz_samples"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --targets) targets="$2"; shift 2 ;;
    *) echo "fuzz: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (apt-get install clang)" >&2; exit 2; }
b="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$b" -DRP_BUILD_FUZZERS=ON -DRP_SANITIZE=address,undefined \
  -DRP_BUILD_TESTS=OFF -DRP_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
# shellcheck disable=SC2086
cmake --build "$b" -j"$(nproc)" --target $targets fuzz_seeds
mkdir -p "$b/corpus/fuzz_scenario" "$b/corpus/fuzz_samples" "$b/seeds/fuzz_scenario"
cp "$root"/scenarios/*.yaml "$root"/tests/integration/scenarios/*.yaml "$b/seeds/fuzz_scenario/" 2>/dev/null || true
"$b/bin/fuzz_seeds" "$b/seeds/fuzz_samples"
mkdir -p "$b/crashes"
for t in $targets; do
  echo "fuzz: $t, $runs executions"
  rm -f "$b/crashes/$t"-*
  # -timeout: an input that takes a minute is a hang, and fails the run.
  (cd "$b" && "$b/bin/$t" -runs="$runs" -max_len=8192 -timeout=60 -print_final_stats=1 \
    -artifact_prefix="$b/crashes/$t-" "corpus/$t" "seeds/$t" 2>&1 |
    grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY)|runtime error" || true)
  # A slow unit (over 10 s) is reported, not failed: the sanitizers slow
  # the code 10-100 times, so time it in the release build (rp_scenario_check).
  if ls "$b/crashes/$t"-slow-unit-* >/dev/null 2>&1; then
    echo "fuzz: $t: slow inputs (over 10 s under the sanitizers): $(ls "$b/crashes/$t"-slow-unit-*)"
  fi
  if ls "$b/crashes/$t"-{crash,leak,timeout,oom}-* >/dev/null 2>&1; then
    echo "fuzz: $t failed; inputs: $(ls "$b/crashes/$t"-{crash,leak,timeout,oom}-* 2>/dev/null)" >&2
    exit 1
  fi
done
echo "fuzz: no crash"
