#!/usr/bin/env python3
"""Turns the sweep's run directories into one markdown table (results.md).

Each run's summary.json gives our figures; the thesis's own figures for the
same experiment and team size (chapter 5, Tables 2-14; its deviation
figures are read off the text where it quotes them) sit beside them. Exit 1
if a run failed or broke an acceptance bound.
"""
import argparse
import json
import os
import sys

import bounds
import sweep_figures

# Thesis chapter 5: behaviour % (pushing, rotating, realignment,
# reorientation, repositioning, avoiding, waiting) and repositioning collisions
# (robot-robot, robot-M) per experiment and team size.
THESIS = {
    "exp1_rectangle": {
        3: ((20.03, 26.58, 20.03, 0.00, 0.04, 33.33), (6.33, 6.67)),
        12: ((20.87, 21.86, 19.70, 2.62, 0.15, 34.79), (684.58, 14.25)),
        24: ((19.05, 24.95, 18.73, 1.35, 0.24, 35.68), (642.63, 24.46)),
        48: ((18.57, 24.35, 18.18, 2.90, 0.30, 36.69), (601.02, 43.48)),
    },
    "exp2_diamond": {
        3: ((29.36, 7.91, 29.35, 0.00, 0.07, 33.31), (12, 6)),
        12: ((28.86, 7.16, 28.78, 0.98, 0.19, 34.03), (434.50, 10.33)),
        24: ((27.10, 6.61, 27.14, 2.61, 0.29, 36.25), (495.83, 10.96)),
        48: ((25.83, 7.47, 26.98, 2.35, 0.47, 36.89), (727.48, 56.17)),
    },
    "exp3_uneven": {
        3: ((25.62, 15.35, 25.62, 0.00, 0.06, 33.34), (19.00, 11.67)),
        12: ((26.20, 12.61, 26.20, 0.82, 0.15, 34.02), (417.00, 12.83)),
        24: ((24.64, 15.50, 24.64, 0.76, 0.38, 34.07), (860.71, 31.50)),
        48: ((22.64, 10.39, 23.61, 7.51, 0.97, 34.88), (2516.88, 191.94)),
    },
    "exp4_circle": {
        3: ((None,) * 6, (5, 0)),
        12: ((None,) * 6, (340, 6.25)),
        24: ((None,) * 6, (383.79, 21.00)),
        48: ((None,) * 6, (442.94, 38.60)),
    },
    "exp5_coarse": {12: ((27.84, 6.08, 27.77, 2.37, 0.11, 35.83), (362.92, 9.58))},
    "exp5_fine": {12: ((25.61, 9.13, 25.61, 2.77, 0.53, 36.35), (1038.08, 27.50))},
    "exp6_maze": {
        3: ((26.83, 13.55, 26.34, 0.00, 0.15, 33.14), (6.67, 1.06)),
        12: ((25.62, 11.93, 23.38, 3.15, 0.28, 35.65), (1470.83, 23.38)),
        24: ((22.21, 14.11, 22.64, 3.13, 0.41, 37.49), (2472.71, 57.29)),
        48: (("failed",) * 6, (None, None)),
    },
}
# Deviation the thesis quotes in the text (max push %, max rotate % of M's
# diameter) where it gives one.
THESIS_DEV = {
    ("exp1_rectangle", 3): "push ≤2.5%",
    ("exp1_rectangle", 12): "push ≤2.5%",
    ("exp1_rectangle", 24): "push ≤2.5%",
    ("exp1_rectangle", 48): "push ≤2.5%",
    ("exp2_diamond", 3): "≤5%",
    ("exp2_diamond", 12): "≤5%",
    ("exp2_diamond", 24): "≤5%",
    ("exp2_diamond", 48): "~10%",
    ("exp3_uneven", 3): "push 0.4-2%, rot 6-9%",
    ("exp3_uneven", 12): "push 0.4-2%, rot 6-9%",
    ("exp3_uneven", 24): "push 0.4-2%, rot 6-9%",
    ("exp3_uneven", 48): "push 14%, rot 19%",
    ("exp4_circle", 3): "push 0.3%",
    ("exp4_circle", 48): "push 3.5% (6 px)",
    ("exp6_maze", 48): "failed (M irrecoverable)",
}
# Table 14 (experiment 1 workspace): bytes per time-step per robot, time-steps.
THESIS_T14 = {3: (41.33, 15952), 12: (38.74, 6307), 24: (34.28, 4908), 48: (30.41, 3773)}
BEHAVIOURS = ("pushing", "rotating", "realignment", "reorientation", "repositioning", "avoiding", "waiting")


def fmt(v, digits=2):
    if v is None:
        return "–"
    if isinstance(v, str):
        return v
    return f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--wall", type=int, default=0, help="the sweep's wall time, s")
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    loaded, steps_of = [], {}
    for d in a.runs:
        try:
            s = json.load(open(os.path.join(d, "summary.json")))
        except (OSError, ValueError) as e:
            loaded.append((d, e))
            continue
        loaded.append((d, s))
        if s["completed"]:
            steps_of.setdefault(s["scenario"], {})[s["robots"]] = s["time_steps"]
    speedup = {name: sweep_figures.speedups(pts) for name, pts in steps_of.items()}
    rows, ok = [], True
    for d, s in loaded:
        if isinstance(s, Exception):
            rows.append(f"| {os.path.basename(d)} | no summary ({s.__class__.__name__}) |" + " |" * 15)
            ok = False
            continue
        good, push, rot, fpos, fpct, fang = bounds.figures(s)
        ok = ok and good
        steps = s["time_steps"] or 1
        n = s["robots"]
        real = (s["traffic"]["payload_bytes"]["robot_controller"] or 0) / steps / max(1, n)
        model = s["traffic"]["thesis_model"]["bytes_per_step_per_robot"]
        beh = "/".join(fmt(s["behavior_pct"].get(k), 1) for k in BEHAVIOURS)
        th = THESIS.get(s["scenario"], {}).get(n)
        th_beh = "/".join(fmt(x, 1) for x in th[0]) if th else "–"
        th_col = f"{fmt(th[1][0], 0)}/{fmt(th[1][1], 0)}" if th else "–"
        t14 = THESIS_T14.get(n) if s["scenario"] == "exp1_rectangle" else None
        rows.append(
            f"| {s['scenario']} | {n} | {'yes' if s['completed'] else 'NO: ' + str(s['failure'])}"
            f"{'' if good or not s['completed'] else ' (bound broken)'} | {s['time_steps']} "
            f"| {fmt(s.get('physical_bound_steps'), 0)} | {fmt(s.get('steps_over_bound'))} "
            f"| {fmt(speedup.get(s['scenario'], {}).get(n))} "
            f"| {fmt(push)} | {fmt(rot)} | {fmt(fpos)} ({fmt(fpct)}%) / {fmt(fang)}° "
            f"| {s['collisions_reposition']['robot_robot']}/{s['collisions_reposition']['robot_object']} "
            f"| {beh} | {fmt(model)} | {fmt(real, 1)} "
            f"| {THESIS_DEV.get((s['scenario'], n), '–')} | {th_col} | {th_beh} "
            f"| {fmt(t14[0]) + ' / ' + str(t14[1]) if t14 else '–'} |")
    head = ("| scenario | robots | completed | time-steps | physical bound | × bound | speedup | push max % | rotate max % | final error px (%) / angle "
            "| repos. collisions r-r/r-M | behaviour % push/rot/realign/reorient/repos/avoid/wait "
            "| model B/step/robot | real B/step/robot | thesis deviation | thesis collisions r-r/r-M "
            "| thesis behaviour % | thesis Table 14 B/step/robot / steps |\n"
            "|---|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---|---:|---:|---|---:|---|---|")
    text = (f"Sweep of {len(a.runs)} runs, wall time {a.wall} s ({a.wall / 60:.1f} min).\n\n" + head + "\n"
            + "\n".join(rows) + "\n")
    with open(a.out, "w") as f:
        f.write(text)
    fig56, fig57 = sweep_figures.figures(steps_of, {n: t[1] for n, t in THESIS_T14.items()})
    for name, svg in (("fig56_steps.svg", fig56), ("fig57_speedup.svg", fig57)):
        with open(os.path.join(os.path.dirname(os.path.abspath(a.out)), name), "w") as f:
            f.write(svg)
    print(text)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
