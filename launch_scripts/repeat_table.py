#!/usr/bin/env python3
"""The thesis's §5.7 for one repeat campaign (repeat.sh): per team size a
table of its runs, the summary of Figures 54-55 (maximum of the runs'
maxima, average of their averages, maximum of their standard deviations),
and Figures 52-55 as SVG, written to OUT/repeatability.md and
OUT/fig5{2,3,4,5}_*.svg. Plain SVG, no plotting library.

Exit 1 if a run did not complete (its row says why), 2 on bad input."""
import argparse
import html
import json
import math
import os
import statistics
import sys

import bounds
import sweep_figures

# Thesis §5.7: on average over its ten runs the push deviation stayed within
# 2.0 px and the rotate deviation below 3.5 px (Figures 54 and 55; the bars'
# values are not in the text).
THESIS_PUSH_AVG_PX, THESIS_ROTATE_AVG_PX = 2.0, 3.5
TEAM_COLOURS = sweep_figures.COLOURS
STAT_COLOURS = ("#d62728", "#1f77b4", "#2ca02c")


def load(run_dir):
    """One run's row, or None when the run left no summary."""
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        return {"completed": False, "failure": f"no summary.json ({e.__class__.__name__})"}
    dev = s.get("deviation") or {}
    row = {"completed": bool(s.get("completed")), "failure": s.get("failure"), "time_steps": s.get("time_steps"),
           "diameter": s.get("object_diameter"), "switches": (s.get("sensing") or {}).get("subtask_switches"),
           "final": s.get("final_error") or {}}
    for kind in ("push", "rotate"):
        d = dev.get(kind) or {}
        row[kind] = (d.get("max"), d.get("mean"), d.get("std"))
    if "object_diameter" in s:
        row["good"] = bounds.figures(s)[0]
    return row


def num(v, fmt="{:.2f}"):
    return "–" if v is None else fmt.format(v)


def run_table(n, runs):
    out = [f"### {n} robots", "",
           "| seed | completed | time-steps | push max / mean / std (px) | rotate max / mean / std (px) | "
           "final error (px / °) | sub-task switches | failure |",
           "|---:|:---:|---:|---|---|---|---:|---|"]
    for seed, r in sorted(runs.items()):
        pm, rm = r.get("push", (None,) * 3), r.get("rotate", (None,) * 3)
        fe = r.get("final", {})
        out.append(f"| {seed} | {'yes' if r['completed'] else '**no**'} | {num(r.get('time_steps'), '{}')} | "
                   f"{' / '.join(num(v) for v in pm)} | {' / '.join(num(v) for v in rm)} | "
                   f"{num(fe.get('position'))} / {num(fe.get('angle_deg'))} | {num(r.get('switches'), '{}')} | "
                   f"{r.get('failure') or ''} |")
    return out + [""]


def summarise(runs, kind):
    """(max of max, average of averages, max of std) over the runs that measured `kind`."""
    vals = [r[kind] for r in runs.values() if r.get(kind) and r[kind][0] is not None]
    if not vals:
        return None
    return max(v[0] for v in vals), statistics.fmean(v[1] for v in vals), max(v[2] for v in vals)


def load_teams(root):
    """{robots: {seed: row}} of a repeat campaign's OUT/runs/, or None if it holds none."""
    runs_dir = os.path.join(root, "runs")
    if not os.path.isdir(runs_dir):
        return None
    teams = {}
    for name in os.listdir(runs_dir):
        full = os.path.join(runs_dir, name)
        parts = name.split("r_s")
        if not os.path.isdir(full) or len(parts) != 2 or not all(p.isdigit() for p in parts):
            continue
        teams.setdefault(int(parts[0]), {})[int(parts[1])] = load(full)
    return teams or None


def against(runs, base):
    """Time-steps against a baseline campaign's runs of the same team: the
    ratio of the medians and the largest ratio of one seed's two runs."""
    if not base:
        return "–"
    done = lambda rs: {s: r["time_steps"] for s, r in rs.items() if r["completed"] and r.get("time_steps")}
    ours, theirs = done(runs), done(base)
    paired = [ours[s] / theirs[s] for s in ours if s in theirs]
    if not paired:
        return "–"
    ratio = statistics.median(ours.values()) / statistics.median(theirs.values())
    return f"{ratio:.3f} (seed at most {max(paired):.3f})"


def summary_table(teams, baseline=None):
    extra = " time-steps / baseline's: medians (one seed's worst) |" if baseline is not None else ""
    out = ["| robots | runs | completed | time-steps median (min–max) | push: max of max | avg of avg | max std | "
           "rotate: max of max | avg of avg | max std | within the bounds |" + extra,
           "|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|" + ("---|" if extra else "")]
    for n, runs in sorted(teams.items()):
        steps = [r["time_steps"] for r in runs.values() if r["completed"] and r.get("time_steps")]
        diam = next((r["diameter"] for r in runs.values() if r.get("diameter")), None)
        cells = []
        for kind in ("push", "rotate"):
            s = summarise(runs, kind)
            pct = (lambda v: f" ({100 * v / diam:.2f}%)") if diam else (lambda v: "")
            cells += ["–"] * 3 if s is None else [f"{s[0]:.2f} px{pct(s[0])}", f"{s[1]:.2f} px", f"{s[2]:.2f} px"]
        done = sum(r["completed"] for r in runs.values())
        good = sum(bool(r.get("good")) for r in runs.values())
        span = f"{statistics.median(steps):.0f} ({min(steps)}–{max(steps)})" if steps else "–"
        tail = f" {against(runs, baseline.get(n))} |" if baseline is not None else ""
        out.append(f"| {n} | {len(runs)} | {done} | {span} | {' | '.join(cells)} | {good} of {len(runs)} |{tail}")
    return out + [""]


def bar_chart(title, groups, xlabel, series, refs=()):
    """Grouped bars: `groups` labels along x; series [(name, colour, [value per group])]; refs
    [(value, label, colour)] drawn as dashed lines across. Returns the SVG text."""
    W, H, L, R, T, B = 760, 420, 70, 200, 40, 50
    pw, ph = W - L - R, H - T - B
    top = max([v for _, _, vs in series for v in vs if v is not None] + [r for r, _, _ in refs] + [1e-6]) * 1.12
    ly = lambda v: T + ph * (1 - v / top)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" '
           f'font-size="12"><rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="15">{html.escape(title)}</text>',
           f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>']
    step = sweep_figures._nice(top / 5)
    v = 0.0
    while v <= top + 1e-9:
        out.append(f'<line x1="{L - 5}" y1="{ly(v):.1f}" x2="{L + pw}" y2="{ly(v):.1f}" stroke="#ddd"/>'
                   f'<text x="{L - 8}" y="{ly(v) + 4:.1f}" text-anchor="end">{v:.2f}</text>')
        v += step
    gw = pw / max(1, len(groups))
    bw = 0.8 * gw / max(1, len(series))
    for g, label in enumerate(groups):
        x0 = L + g * gw + 0.1 * gw
        out.append(f'<text x="{L + (g + 0.5) * gw:.1f}" y="{T + ph + 18}" text-anchor="middle">{label}</text>')
        for i, (_, colour, vals) in enumerate(series):
            val = vals[g]
            if val is None:
                out.append(f'<text x="{x0 + (i + 0.5) * bw:.1f}" y="{T + ph - 4}" text-anchor="middle" '
                           f'font-size="10">n/a</text>')
                continue
            out.append(f'<rect x="{x0 + i * bw:.1f}" y="{ly(val):.1f}" width="{bw * 0.92:.1f}" '
                       f'height="{T + ph - ly(val):.1f}" fill="{colour}"><title>{val:.3f}</title></rect>')
    for i, (name, colour, _) in enumerate(series):
        y = T + 14 + 18 * i
        out.append(f'<rect x="{W - R + 12}" y="{y - 10}" width="14" height="12" fill="{colour}"/>'
                   f'<text x="{W - R + 32}" y="{y}">{html.escape(name)}</text>')
    for j, (value, label, colour) in enumerate(refs):
        y = T + 14 + 18 * (len(series) + j)
        out.append(f'<line x1="{L}" y1="{ly(value):.1f}" x2="{L + pw}" y2="{ly(value):.1f}" stroke="{colour}" '
                   f'stroke-width="1.5" stroke-dasharray="6 4"/><line x1="{W - R + 12}" y1="{y - 4}" '
                   f'x2="{W - R + 26}" y2="{y - 4}" stroke="{colour}" stroke-width="1.5" stroke-dasharray="4 2"/>'
                   f'<text x="{W - R + 32}" y="{y}">{html.escape(label)}</text>')
    out.append(f'<text x="{L + pw / 2}" y="{H - 12}" text-anchor="middle">{xlabel}</text>'
               f'<text x="16" y="{T + ph / 2}" text-anchor="middle" transform="rotate(-90 16 {T + ph / 2})">'
               f'deviation (px)</text></svg>')
    return "\n".join(out) + "\n"


def figures(teams):
    """{file name: SVG}: Figures 52-55."""
    seeds = sorted({seed for runs in teams.values() for seed in runs})
    sizes = sorted(teams)
    diam = next((r["diameter"] for runs in teams.values() for r in runs.values() if r.get("diameter")), None)
    out = {}
    for fig, kind, word, bound, thesis in (("52", "push", "pushing", bounds.PUSH_PCT, THESIS_PUSH_AVG_PX),
                                           ("53", "rotate", "rotating", bounds.ROTATE_PCT, THESIS_ROTATE_AVG_PX)):
        refs = [(bound * diam / 100.0, f"bound {bound:g}% of M", "#000")] if diam else []
        per_run = [(f"{n} robots", TEAM_COLOURS[i % len(TEAM_COLOURS)],
                    [(teams[n].get(s) or {}).get(kind, (None,))[0] for s in seeds]) for i, n in enumerate(sizes)]
        out[f"fig{fig}_{kind}.svg"] = bar_chart(f"Figure {fig}: maximum deviation while {word}, per run", seeds,
                                                "run (seed)", per_run, refs)
        stats = [summarise(teams[n], kind) for n in sizes]
        series = [(name, STAT_COLOURS[i], [s[i] if s else None for s in stats])
                  for i, name in enumerate(("maximum of maxima", "average of averages", "max standard deviation"))]
        summary_refs = refs + [(thesis, f"thesis average {'≤' if kind == 'push' else '<'} {thesis:g} px", "#ff7f0e")]
        out[f"fig{int(fig) + 2}_{kind}_summary.svg"] = bar_chart(
            f"Figure {int(fig) + 2}: {word} deviation over the runs", [f"{n} robots" for n in sizes], "team",
            series, summary_refs)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", help="repeat.sh's output: DIR/runs/<N>r_s<seed>/")
    ap.add_argument("--title", default="")
    ap.add_argument("--baseline", help="another repeat campaign's DIR (the same runs without noise, say): "
                                       "the summary compares time-steps with it")
    args = ap.parse_args()
    teams = load_teams(args.dir)
    if teams is None:
        print(f"repeat_table: {args.dir}/runs: no run directories (<N>r_s<seed>)", file=sys.stderr)
        return 2
    baseline = None
    if args.baseline:
        baseline = load_teams(args.baseline)
        if baseline is None:
            print(f"repeat_table: --baseline {args.baseline}/runs: no run directories (<N>r_s<seed>)", file=sys.stderr)
            return 2
    md = [f"# Repeatability{': ' + args.title if args.title else ''}", "",
          "Thesis §5.7. Deviation in px of C (the truth, not what the controller saw); % of M's diameter in brackets. "
          + (f"Baseline: {args.baseline}. " if args.baseline else "") +
          f"The thesis: on average push ≤ {THESIS_PUSH_AVG_PX:g} px, rotate < {THESIS_ROTATE_AVG_PX:g} px.", "",
          "## Summary (Figures 54 and 55)", ""] + summary_table(teams, baseline)
    md += ["![Figure 52](fig52_push.svg) ![Figure 53](fig53_rotate.svg)", "",
           "![Figure 54](fig54_push_summary.svg) ![Figure 55](fig55_rotate_summary.svg)", "", "## Runs", ""]
    for n in sorted(teams):
        md += run_table(n, teams[n])
    with open(os.path.join(args.dir, "repeatability.md"), "w") as f:
        f.write("\n".join(md))
    for name, svg in figures(teams).items():
        with open(os.path.join(args.dir, name), "w") as f:
            f.write(svg)
    print("\n".join(md[:6 + len(teams) + 2]))
    return 0 if all(r["completed"] for runs in teams.values() for r in runs.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
