#!/usr/bin/env python3
"""Where rigor breaks under noise (issue 17), for noise_sweep.sh.

  noise_sweep.py scale FILE K OUT [--only camera|drives]
      writes FILE with its sensing.position_noise, sensing.heading_noise and
      robots.force_noise times K (0: none), named <name>_x<K>; --only keeps
      one source and zeroes the other.
  noise_sweep.py table DIR
      DIR/levels.tsv (label, K, campaign dir per line) -> DIR/noise_sweep.md
      and DIR/noise_sweep.svg: per level the runs completed, push and rotate
      max of max, time-steps against level 0 and the sub-task switches.
Exit 2 on bad input."""
import json
import os
import re
import statistics
import sys

import bounds
import repeat_table
import sweep_figures

KEYS = {"camera": ("position_noise", "heading_noise"), "drives": ("force_noise",)}


def scale(path, k, out, only=None):
    with open(path) as f:
        text = f.read()
    found = 0
    for source, keys in KEYS.items():
        for key in keys:
            factor = k if only in (None, source) else 0.0

            def times(m, factor=factor):
                return f"{m.group(1)}{float(m.group(2)) * factor:g}"
            text, n = re.subn(rf"(\b{key}:\s*)([0-9.eE+-]+)", times, text)
            found += n
    if not found:
        sys.exit(f"noise_sweep: {path}: no sensing.position_noise, heading_noise or robots.force_noise to scale")
    text, n = re.subn(r"^name:\s*(\S+)", lambda m: f"name: {m.group(1)}_x{k:g}" + (f"_{only}" if only else ""),
                      text, count=1, flags=re.M)
    if not n:
        sys.exit(f"noise_sweep: {path}: no 'name:' line")
    with open(out, "w") as f:
        f.write(text)


def level_row(label, k, teams, base):
    runs = [r for team in teams.values() for r in team.values()]
    push, rot = repeat_table.summarise({i: r for i, r in enumerate(runs)}, "push"), \
        repeat_table.summarise({i: r for i, r in enumerate(runs)}, "rotate")
    diam = next((r["diameter"] for r in runs if r.get("diameter")), None)
    pct = lambda v: f" ({100 * v / diam:.2f}%)" if diam else ""
    steps = [r["time_steps"] for r in runs if r["completed"] and r.get("time_steps")]
    switches = [r["switches"] for r in runs if r.get("switches") is not None]
    ratio = "–"
    if base and steps:
        b = [r["time_steps"] for team in base.values() for r in team.values() if r["completed"]]
        ratio = f"{statistics.median(steps) / statistics.median(b):.3f}" if b else "–"
    cell = lambda s, i: "–" if s is None else f"{s[i]:.2f} px{pct(s[i]) if i == 0 else ''}"
    return (f"| {label} | {k:g} | {sum(r['completed'] for r in runs)} of {len(runs)} | {cell(push, 0)} | "
            f"{cell(push, 1)} | {cell(rot, 0)} | {statistics.median(steps) if steps else '–'} | {ratio} | "
            f"{statistics.median(switches) if switches else '–'} |"), push, diam


def table(root):
    try:
        with open(os.path.join(root, "levels.tsv")) as f:
            levels = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    except OSError as e:
        sys.exit(f"noise_sweep: {root}/levels.tsv: {e.strerror}")
    loaded = [(label, float(k), repeat_table.load_teams(d)) for label, k, d in levels]
    base = next((t for label, k, t in loaded if k == 0), None)
    md = ["# Where rigor breaks under noise", "",
          "Each level is every noise source of the scenario times K (camera σ in px and degrees, the drives' relative "
          "σ); `only` rows keep one source. Deviation of the true C; time-steps against K = 0 (medians).", "",
          "| level | K | completed | push max of max | push avg of avg | rotate max of max | time-steps median | "
          "vs no noise | sub-task switches median |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    curve = {}
    diam = None
    for label, k, teams in loaded:
        if teams is None:
            md.append(f"| {label} | {k:g} | no runs | | | | | | |")
            continue
        row, push, d = level_row(label, k, teams, base)
        md.append(row)
        diam = diam or d
        if push and "only" not in label and k > 0:
            curve[k] = push[0]
    with open(os.path.join(root, "noise_sweep.md"), "w") as f:
        f.write("\n".join(md) + "\n\n![push deviation against the noise](noise_sweep.svg)\n")
    if curve:
        xs = sorted(curve)
        bound = bounds.PUSH_PCT * diam / 100.0 if diam else 0.0
        ymax = max(list(curve.values()) + [bound]) * 1.15
        out, lx, ly = sweep_figures._axes("Push deviation against the noise", xs, ymax, "max of max push (px)",
                                          len(xs) > 1, xlabel="noise level K (times the scenario's)")
        svg = out + sweep_figures._lines([("push max of max", curve, False)] +
                                         ([(f"bound {bounds.PUSH_PCT:g}% of M", {x: bound for x in xs}, True)]
                                          if bound else []), lx, ly)
        with open(os.path.join(root, "noise_sweep.svg"), "w") as f:
            f.write("\n".join(svg + ["</svg>"]) + "\n")
    print("\n".join(md))


def main(argv):
    if len(argv) >= 4 and argv[0] == "scale":
        only = None
        if len(argv) == 6 and argv[4] == "--only" and argv[5] in KEYS:
            only = argv[5]
        elif len(argv) != 4:
            sys.exit(__doc__)
        try:
            k = float(argv[2])
        except ValueError:
            sys.exit(f"noise_sweep: K must be a number, got '{argv[2]}'")
        scale(argv[1], k, argv[3], only)
        return 0
    if len(argv) == 2 and argv[0] == "table":
        table(argv[1])
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
