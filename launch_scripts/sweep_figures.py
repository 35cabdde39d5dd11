#!/usr/bin/env python3
"""The thesis's Figures 56 and 57 for a sweep: time-steps, and speedup over
the smallest team, against team size, one line per experiment, with the
thesis's experiment 1 (Table 14) dashed beside ours. Plain SVG, no
plotting library (the CI machine has none)."""
import math

COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f")
W, H, L, R, T, B = 720, 440, 70, 190, 40, 50


def _axes(title, xs, ymax, ylabel, log, xlabel="robots"):
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" '
           f'font-size="12"><rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="15">{title}</text>']
    pw, ph = W - L - R, H - T - B
    xmin, xmax = min(xs), max(xs)
    lx = lambda v: L + pw * (math.log(v / xmin) / math.log(xmax / xmin) if log and xmax > xmin else
                             (v - xmin) / max(1e-9, xmax - xmin))
    ly = lambda v: T + ph * (1 - v / ymax)
    out.append(f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>')
    for x in xs:
        out.append(f'<line x1="{lx(x):.1f}" y1="{T + ph}" x2="{lx(x):.1f}" y2="{T + ph + 5}" stroke="#444"/>'
                   f'<text x="{lx(x):.1f}" y="{T + ph + 18}" text-anchor="middle">{x}</text>')
    step = _nice(ymax / 5)
    v = 0.0
    while v <= ymax + 1e-9:
        out.append(f'<line x1="{L - 5}" y1="{ly(v):.1f}" x2="{L + pw}" y2="{ly(v):.1f}" stroke="#ddd"/>'
                   f'<text x="{L - 8}" y="{ly(v) + 4:.1f}" text-anchor="end">{_label(v)}</text>')
        v += step
    out.append(f'<text x="{L + pw / 2}" y="{H - 12}" text-anchor="middle">{xlabel}</text>'
               f'<text x="16" y="{T + ph / 2}" text-anchor="middle" transform="rotate(-90 16 {T + ph / 2})">'
               f'{ylabel}</text>')
    return out, lx, ly


def _nice(raw):
    e = 10 ** math.floor(math.log10(max(raw, 1e-9)))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * e:
            return m * e
    return 10 * e


def _label(v):
    return f"{v:.0f}" if v >= 10 or v == int(v) else f"{v:.1f}"


def _lines(series, lx, ly):
    """series: [(name, {robots: value}, dashed)] -> polylines with a legend."""
    out = []
    for i, (name, pts, dashed) in enumerate(series):
        c = "#000" if dashed else COLOURS[i % len(COLOURS)]
        xs = sorted(pts)
        d = " ".join(f"{lx(x):.1f},{ly(pts[x]):.1f}" for x in xs)
        dash = ' stroke-dasharray="6 4"' if dashed else ""
        out.append(f'<polyline points="{d}" fill="none" stroke="{c}" stroke-width="2"{dash}/>')
        out += [f'<circle cx="{lx(x):.1f}" cy="{ly(pts[x]):.1f}" r="3" fill="{c}"/>' for x in xs]
        yl = T + 14 + 18 * i
        out.append(f'<line x1="{W - R + 12}" y1="{yl - 4}" x2="{W - R + 36}" y2="{yl - 4}" stroke="{c}" '
                   f'stroke-width="2"{dash}/><text x="{W - R + 42}" y="{yl}">{name}</text>')
    return out


def speedups(pts):
    """{robots: time-steps} -> {robots: speedup over the smallest team}."""
    return {x: pts[min(pts)] / v for x, v in pts.items()}


def figures(steps, thesis):
    """steps: {scenario: {robots: time-steps}} of completed runs; thesis:
    {robots: time-steps} of the thesis's experiment 1. Returns the SVG text
    of Figure 56 (time-steps) and Figure 57 (speedup over each line's
    smallest team)."""
    series = [(name, pts, False) for name, pts in sorted(steps.items()) if pts]
    series.append(("thesis exp1", dict(thesis), True))
    xs = sorted({x for _, pts, _ in series for x in pts})
    ymax = max(v for _, pts, _ in series for v in pts.values()) * 1.05
    out, lx, ly = _axes("Figure 56: time-steps against team size", xs, ymax, "time-steps", True)
    fig56 = "\n".join(out + _lines(series, lx, ly) + ["</svg>"]) + "\n"
    speed = [(n, speedups(pts), d) for n, pts, d in series]
    ymax = max(1.0, max(v for _, pts, _ in speed for v in pts.values())) * 1.1
    out, lx, ly = _axes("Figure 57: speedup over the smallest team", xs, ymax, "speedup", True)
    out.append(f'<line x1="{L}" y1="{ly(1):.1f}" x2="{W - R}" y2="{ly(1):.1f}" stroke="#888" '
               f'stroke-dasharray="2 3"/>')
    fig57 = "\n".join(out + _lines(speed, lx, ly) + ["</svg>"]) + "\n"
    return fig56, fig57
