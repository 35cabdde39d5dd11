#!/usr/bin/env python3
"""repeat_table.py and noise_sweep.py on made-up campaigns: the thesis's
summary statistics (max of the maxima, average of the averages, max of the
standard deviations), a failed or missing run, the baseline ratio, the
noise scaling and its refusals. Usage: noise_tables_test.py LAUNCH_SCRIPTS_DIR"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = sys.argv.pop(1) if len(sys.argv) > 1 else "launch_scripts"


def summary(steps, push, rotate, completed=True):
    return {"completed": completed, "failure": None if completed else "stalled", "time_steps": steps,
            "object_diameter": 100.0, "final_error": {"position": 0.3, "angle_deg": 0.2},
            "deviation": {"push": dict(zip(("max", "mean", "std"), push)),
                          "rotate": dict(zip(("max", "mean", "std"), rotate))},
            "sensing": {"subtask_switches": 10}}


def read(path):
    with open(path) as f:
        return f.read()


def run(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True)


class Campaign:
    def __init__(self, root, runs):
        """runs: {(robots, seed): summary or None (no summary.json)}."""
        self.root = root
        for (n, s), doc in runs.items():
            d = os.path.join(root, "runs", f"{n}r_s{s}")
            os.makedirs(d)
            if doc is not None:
                with open(os.path.join(d, "summary.json"), "w") as f:
                    json.dump(doc, f)


class RepeatTableTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.table = os.path.join(SCRIPTS, "repeat_table.py")

    def tearDown(self):
        self.tmp.cleanup()

    def test_the_thesis_summary(self):
        c = Campaign(os.path.join(self.tmp.name, "a"), {
            (3, 1): summary(1000, (1.0, 0.4, 0.2), (2.0, 1.0, 0.5)),
            (3, 2): summary(1100, (1.5, 0.6, 0.3), (1.0, 0.5, 0.7)),
        })
        r = run(self.table, c.root)
        self.assertEqual(r.returncode, 0, r.stderr)
        md = read(os.path.join(c.root, "repeatability.md"))
        # push: max of max 1.5 (1.50% of 100 px), avg of avg 0.5, max std 0.3; rotate 2.0, 0.75, 0.7.
        self.assertIn("| 3 | 2 | 2 | 1050 (1000–1100) | 1.50 px (1.50%) | 0.50 px | 0.30 px | "
                      "2.00 px (2.00%) | 0.75 px | 0.70 px | 2 of 2 |", md)
        for f in ("fig52_push.svg", "fig53_rotate.svg", "fig54_push_summary.svg", "fig55_rotate_summary.svg"):
            self.assertTrue(os.path.exists(os.path.join(c.root, f)), f)

    def test_a_failed_or_missing_run_is_a_row_and_exit_1(self):
        c = Campaign(os.path.join(self.tmp.name, "b"), {
            (12, 1): summary(900, (3.0, 0.4, 0.2), (1.0, 0.5, 0.5)),  # over the 2% bound
            (12, 2): summary(5000, (1.0, 0.4, 0.2), (1.0, 0.5, 0.5), completed=False),
            (12, 3): None,
        })
        r = run(self.table, c.root)
        self.assertEqual(r.returncode, 1)
        md = read(os.path.join(c.root, "repeatability.md"))
        self.assertIn("| 12 | 3 | 1 | 900 (900–900) |", md)
        self.assertIn("| 0 of 3 |", md)
        self.assertIn("| 3 | **no** |", md)
        self.assertIn("no summary.json", md)

    def test_against_a_baseline(self):
        base = Campaign(os.path.join(self.tmp.name, "base"), {
            (3, 1): summary(1000, (1, 1, 1), (1, 1, 1)), (3, 2): summary(2000, (1, 1, 1), (1, 1, 1))})
        noisy = Campaign(os.path.join(self.tmp.name, "noisy"), {
            (3, 1): summary(1100, (1, 1, 1), (1, 1, 1)), (3, 2): summary(2100, (1, 1, 1), (1, 1, 1))})
        r = run(self.table, noisy.root, "--baseline", base.root)
        self.assertEqual(r.returncode, 0, r.stderr)
        # medians 1600 / 1500; seed 1 is the worst, 1.1.
        self.assertIn("| 1.067 (seed at most 1.100) |", read(os.path.join(noisy.root, "repeatability.md")))

    def test_bad_input_exits_2_with_a_reason(self):
        r = run(self.table, os.path.join(self.tmp.name, "nowhere"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("no run directories", r.stderr)


class NoiseSweepTest(unittest.TestCase):
    SCENARIO = ("name: box\nrobots: {count: 3, diameter: 10, entrance: {x: 30, y: 30}, force_noise: 0.05}\n"
                "sensing: {position_noise: 0.5, heading_noise: 0.25}\n")

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.tool = os.path.join(SCRIPTS, "noise_sweep.py")
        self.src = os.path.join(self.tmp.name, "box.yaml")
        with open(self.src, "w") as f:
            f.write(self.SCENARIO)

    def tearDown(self):
        self.tmp.cleanup()

    def scaled(self, *args):
        out = os.path.join(self.tmp.name, "out.yaml")
        r = run(self.tool, "scale", self.src, *args[:1], out, *args[1:])
        self.assertEqual(r.returncode, 0, r.stderr)
        return read(out)

    def test_every_source_is_scaled_and_renamed(self):
        t = self.scaled("4")
        self.assertIn("name: box_x4\n", t)
        self.assertIn("force_noise: 0.2}", t)
        self.assertIn("position_noise: 2, heading_noise: 1}", t)

    def test_one_source_alone(self):
        t = self.scaled("4", "--only", "camera")
        self.assertIn("name: box_x4_camera\n", t)
        self.assertIn("force_noise: 0}", t)
        self.assertIn("position_noise: 2,", t)
        t = self.scaled("4", "--only", "drives")
        self.assertIn("force_noise: 0.2}", t)
        self.assertIn("position_noise: 0, heading_noise: 0}", t)

    def test_a_scenario_without_noise_is_refused(self):
        with open(self.src, "w") as f:
            f.write("name: box\nrobots: {count: 3}\n")
        r = run(self.tool, "scale", self.src, "2", os.path.join(self.tmp.name, "o.yaml"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(self.src, r.stderr)
        self.assertIn("no sensing.position_noise", r.stderr)

    def test_the_table_of_levels(self):
        root = self.tmp.name
        Campaign(os.path.join(root, "x0"), {(12, 1): summary(1000, (1.0, 0.4, 0.2), (1, 1, 1))})
        Campaign(os.path.join(root, "x8"), {(12, 1): summary(1500, (2.5, 0.9, 0.5), (1, 1, 1))})
        with open(os.path.join(root, "levels.tsv"), "w") as f:
            f.write(f"x0\t0\t{root}/x0\nx8\t8\t{root}/x8\n")
        r = run(self.tool, "table", root)
        self.assertEqual(r.returncode, 0, r.stderr)
        md = read(os.path.join(root, "noise_sweep.md"))
        self.assertIn("| x8 | 8 | 1 of 1 | 2.50 px (2.50%) | 0.90 px | 1.00 px (1.00%) | 1500 | 1.500 | 10 |", md)
        self.assertTrue(read(os.path.join(root, "noise_sweep.svg")).startswith("<svg"))


if __name__ == "__main__":
    unittest.main()
