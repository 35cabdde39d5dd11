#!/usr/bin/env python3
"""The campaign's table (issue 12): one row per run — family, robots,
completed, time-steps, push and rotate max deviation %, final error, failure
reason — and the completion rate within the bounds per family and team size.

--verdict DIR prints one run's one-line verdict (the campaign's progress).
--resume CSV takes the rows of an earlier campaign.csv (a campaign stopped
part-way and resumed later, perhaps on another machine); a run directory
given as well replaces the row of the same name.
"""
import argparse
import csv
import json
import os
import re
import sys
from collections import defaultdict

import bounds


def load(d):
    try:
        s = json.load(open(os.path.join(d, "summary.json")))
    except (OSError, ValueError):
        return None
    return s


def family_of(s, d):
    m = re.match(r"gen_(.+)_s\d+_\d+$", s.get("scenario", "")) if s else None
    if m:
        return m.group(1)
    m = re.match(r"gen_(.+)_s\d+_\d+_\d+r$", os.path.basename(os.path.normpath(d)))
    return m.group(1) if m else "other"


def fmt(v, digits=2):
    return "–" if v is None else f"{v:.{digits}f}"


def row(d):
    s = load(d)
    name = os.path.basename(os.path.normpath(d))
    if s is None:
        log = d.rstrip("/") + ".log"
        reason = "no summary.json"
        if os.path.exists(log):
            tail = [l.strip() for l in open(log, errors="replace") if l.strip()]
            reason += ": " + (tail[-1] if tail else "empty log")
        n = re.search(r"_(\d+)r$", name)
        return dict(run=name, family=family_of(None, d), robots=int(n.group(1)) if n else 0, completed=False,
                    good=False, steps=None, push=None, rot=None, fpos=None, fpct=None, fang=None, reason=reason)
    good, push, rot, fpos, fpct, fang = bounds.figures(s)
    reason = s.get("failure") or ("" if good else "bound broken")
    return dict(run=name, family=family_of(s, d), robots=s["robots"], completed=bool(s["completed"]), good=good,
                steps=s["time_steps"], push=push, rot=rot, fpos=fpos, fpct=fpct, fang=fang, reason=reason)


def csv_rows(path):
    """The rows of a campaign.csv this script wrote, typed as row() makes them."""
    def num(v, kind):
        return None if v in ("", None) else kind(v)
    out = []
    with open(path, newline="") as f:
        for i, r in enumerate(csv.DictReader(f), start=2):
            try:
                out.append(dict(run=r["run"], family=r["family"], robots=int(r["robots"]),
                                completed=r["completed"] == "True", good=r["good"] == "True",
                                steps=num(r["steps"], int), push=num(r["push"], float), rot=num(r["rot"], float),
                                fpos=num(r["fpos"], float), fpct=num(r["fpct"], float), fang=num(r["fang"], float),
                                reason=r["reason"]))
            except (KeyError, ValueError) as e:
                sys.exit(f"campaign_table: {path}:{i}: bad row ({type(e).__name__}: {e})")
    return out


def verdict(r):
    if r["good"]:
        return f"ok in {r['steps']} steps (push {fmt(r['push'])}%, rotate {fmt(r['rot'])}%)"
    if r["completed"]:
        return (f"completed, bound broken (push {fmt(r['push'])}%, rotate {fmt(r['rot'])}%, "
                f"final {fmt(r['fpct'])}% / {fmt(r['fang'])}°)")
    return f"FAILED after {r['steps']} steps: {r['reason']}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--verdict", help="print one run's verdict and exit")
    ap.add_argument("--wall", type=int, default=0)
    ap.add_argument("--seed", default="?")
    ap.add_argument("--out")
    ap.add_argument("--csv")
    ap.add_argument("--resume", help="an earlier campaign.csv whose rows this table keeps")
    ap.add_argument("runs", nargs="*")
    a = ap.parse_args()
    if a.verdict:
        print(verdict(row(a.verdict)))
        return 0
    fresh = [row(d) for d in a.runs]
    names = {r["run"] for r in fresh}
    kept = [r for r in csv_rows(a.resume) if r["run"] not in names] if a.resume else []
    rows = sorted(fresh + kept, key=lambda r: (r["robots"], r["run"]))
    lines = ["| run | family | robots | completed | time-steps | push max % | rotate max % | final error px (%) / ° "
             "| failure reason |", "|---|---|---:|---|---:|---:|---:|---|---|"]
    for r in rows:
        done = "yes" if r["good"] else ("yes, bound broken" if r["completed"] else "no")
        lines.append(f"| {r['run']} | {r['family']} | {r['robots']} | {done} | {r['steps'] if r['steps'] is not None else '–'} "
                     f"| {fmt(r['push'])} | {fmt(r['rot'])} | {fmt(r['fpos'])} ({fmt(r['fpct'])}%) / {fmt(r['fang'])} "
                     f"| {r['reason'] or ''} |")
    rate = defaultdict(lambda: [0, 0])
    for r in rows:
        for key in ((r["family"], r["robots"]), ("all", r["robots"])):
            rate[key][0] += r["good"]
            rate[key][1] += 1
    teams = sorted({r["robots"] for r in rows})
    fams = sorted({r["family"] for r in rows}) + ["all"]
    rl = ["| family | " + " | ".join(f"{n} robots" for n in teams) + " |", "|---|" + "---:|" * len(teams)]
    for f in fams:
        cells = []
        for n in teams:
            g, t = rate.get((f, n), (0, 0))
            cells.append(f"{g}/{t} ({100.0 * g / t:.0f}%)" if t else "–")
        rl.append(f"| {f} | " + " | ".join(cells) + " |")
    silent = sum(1 for r in rows if not r["completed"] and not r["reason"])
    resumed = f" ({len(kept)} of them from {os.path.basename(a.resume)}; the wall time is the rest's)" if kept else ""
    text = (f"Campaign of {len(rows)} runs{resumed} (generator seed {a.seed}), wall time {a.wall} s ({a.wall / 60:.1f} min). "
            f"Runs that failed without a stated reason: {silent}.\n\n"
            "Completion within the bounds (push <= 2%, rotate <= 5% of M's diameter, final error <= 1% and <= 1°):\n\n"
            + "\n".join(rl) + "\n\n" + "\n".join(lines) + "\n")
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["run"])
            w.writeheader()
            w.writerows(rows)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
