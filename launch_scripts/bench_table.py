#!/usr/bin/env python3
"""The table of bench_throughput.sh: one row per robot count, from the
summaries of OUT/<N>r_<set-up>/ (and the memory each shm run sampled).

usage: bench_table.py OUT SCENARIO DISCOVERY MAX_STEPS "COUNTS" "SET-UPS"
"""
import json
import os
import sys


def summary(out, n, v):
    try:
        with open(os.path.join(out, f"{n}r_{v}", "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def rate(s):
    if s is None:
        return "–"
    failure = s.get("failure") or ""
    if s["time_steps"] == 0:
        return f"– ({failure})" if failure else "–"
    return f"{s['steps_per_second']:.1f}"


def discovery(s):
    if s is None:
        return "–"
    if s["time_steps"] == 0:
        return f"– ({s.get('failure') or 'no step'})"
    return f"{s['discovery_seconds']:.1f}"


def memory(out, n):
    try:
        with open(os.path.join(out, f"{n}r_memory", "memory.txt")) as f:
            pss, rss = (int(x) for x in f.read().split())
        return f"{pss / 1024:.0f}", f"{rss / 1024:.0f}"
    except (OSError, ValueError):
        return "–", "–"


def main():
    if len(sys.argv) != 7:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out, scenario, disc, max_steps, counts, variants = sys.argv[1:]
    variants = variants.split()
    print(f"Lockstep throughput and discovery, {scenario}, {os.cpu_count()} cores, at most {max_steps} steps "
          f"per run; shm / udp / 3 hosts through {disc} discovery unless named")
    print()
    print("| robots | processes | total PSS MB | total RSS MB | discovery s simple | discovery s server "
          "| discovery s core | steps/s shm | steps/s shm, core | steps/s udp | steps/s 3 hosts |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in (int(c) for c in counts.split()):
        s = {v: summary(out, n, v) for v in variants}
        get = lambda v: s.get(v)
        shm_disc = discovery(get("shm"))
        server = shm_disc if disc == "server" else "–"
        simple = discovery(get("simple")) if "simple" in variants else ("–" if disc != "simple" else shm_disc)
        core = discovery(get("core")) if "core" in variants else "–"
        pss, rss = memory(out, n)
        procs = n + 3 + (disc == "server")
        print(f"| {n} | {procs} | {pss} | {rss} | {simple} | {server} | {core} | {rate(get('shm'))} "
              f"| {rate(get('core'))} | {rate(get('udp'))} | {rate(get('hosts'))} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
