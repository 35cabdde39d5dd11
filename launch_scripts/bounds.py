"""The acceptance bounds every table checks a run against (DESIGN.md
"Results"): push deviation <= 2% and rotate deviation <= 5% of M's
diameter, final error <= 1% of it and <= 1 degree."""

PUSH_PCT, ROTATE_PCT, FINAL_PCT, FINAL_DEG = 2.0, 5.0, 1.0, 1.0


def figures(s):
    """(good, push %, rotate %, final px, final %, final degrees) of one summary.json."""
    diam = s["object_diameter"]
    pct = lambda v: None if v is None else 100.0 * v / diam
    push, rot = pct(s["deviation"]["push"]["max"]), pct(s["deviation"]["rotate"]["max"])
    fe = s["final_error"]
    fpos, fang = fe["position"], fe["angle_deg"]
    good = bool(s["completed"]) and (push is None or push <= PUSH_PCT) and (rot is None or rot <= ROTATE_PCT) \
        and fpos is not None and pct(fpos) <= FINAL_PCT and fang is not None and fang <= FINAL_DEG
    return good, push, rot, fpos, pct(fpos), fang
