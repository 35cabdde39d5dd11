#!/usr/bin/env python3
"""campaign_table.py: a campaign resumed from its campaign.csv gives the
table of the campaign run whole; a run directory replaces the row of the
same name; a broken csv names its file and line. Usage: campaign_table_test.py SCRIPT"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = sys.argv.pop(1) if len(sys.argv) > 1 else "launch_scripts/campaign_table.py"


def summary(name, robots, steps, push_px, completed=True, failure=None):
    return {"scenario": name, "robots": robots, "completed": completed, "failure": failure,
            "time_steps": steps, "object_diameter": 100.0,
            "deviation": {"push": {"max": push_px}, "rotate": {"max": 1.5}},
            "final_error": {"position": 0.4, "angle_deg": 0.3}}


class CampaignTableTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def run_dir(self, name, robots, s):
        d = os.path.join(self.root, "runs", f"{name}_{robots}r")
        os.makedirs(d, exist_ok=True)
        if s is not None:
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump(s, f)
        else:
            with open(d + ".log", "w") as f:
                f.write("run_experiment: the controller did not start\n")
        return d

    def table(self, *args):
        p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
        return p.returncode, p.stdout, p.stderr

    def read(self, path):
        with open(path) as f:
            return f.read()

    def three_runs(self):
        return [self.run_dir("gen_bar_s1_1", 48, summary("gen_bar_s1_1", 48, 7033, 0.8)),
                self.run_dir("gen_acute_s1_2", 48, summary("gen_acute_s1_2", 48, 21560, 2.9)),
                self.run_dir("gen_hull_s1_6", 48, None)]

    def test_resumed_table_equals_the_whole(self):
        runs = self.three_runs()
        whole, part, resumed = (os.path.join(self.root, n) for n in ("whole.csv", "part.csv", "resumed.csv"))
        self.assertEqual(self.table("--csv", whole, *runs)[0], 0)
        self.assertEqual(self.table("--csv", part, *runs[:2])[0], 0)
        rc, out, _ = self.table("--resume", part, "--csv", resumed, runs[2])
        self.assertEqual(rc, 0)
        self.assertEqual(self.read(resumed), self.read(whole))
        self.assertIn("2 of them from part.csv", out)
        self.assertIn("| all | 1/3 (33%) |", out)
        self.assertIn("| gen_acute_s1_2_48r | acute | 48 | yes, bound broken | 21560 | 2.90 |", out)
        self.assertIn("no summary.json: run_experiment: the controller did not start", out)

    def test_a_directory_replaces_the_row_of_its_name(self):
        runs = self.three_runs()
        part = os.path.join(self.root, "part.csv")
        self.table("--csv", part, *runs)
        rerun = self.run_dir("gen_hull_s1_6", 48, summary("gen_hull_s1_6", 48, 9000, 1.0))
        rc, out, _ = self.table("--resume", part, rerun)
        self.assertEqual(rc, 0)
        self.assertIn("| all | 2/3 (67%) |", out)
        self.assertNotIn("no summary.json", out)

    def test_a_broken_csv_names_its_file_and_line(self):
        bad = os.path.join(self.root, "bad.csv")
        with open(bad, "w") as f:
            f.write("run,family,robots,completed,good,steps,push,rot,fpos,fpct,fang,reason\n"
                    "gen_bar_s1_1_48r,bar,many,True,True,7033,0.8,1.5,0.4,0.4,0.3,\n")
        rc, _, err = self.table("--resume", bad)
        self.assertNotEqual(rc, 0)
        self.assertIn("bad.csv:2: bad row", err)


if __name__ == "__main__":
    unittest.main()
