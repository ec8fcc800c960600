"""examples/payload_collision_study.py on its small (CI) setting: the table, the figure, and
numbers that are the bench's own (missed <= FCL collisions, the exact check's count shared by
every sampling of a case)."""

import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from helpers import SOURCE, plots, png_size

EXAMPLE = os.path.join(SOURCE, "examples", "payload_collision_study.py")


class PayloadStudyTest(unittest.TestCase):
    def test_small_study_writes_table_and_figure(self):
        tmp = tempfile.mkdtemp(prefix="morphplan_study_")
        try:
            r = subprocess.run([sys.executable, EXAMPLE, "--out", tmp, "--small"], capture_output=True, text=True,
                               timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "payload_study.csv")) as f:
                rows = list(csv.DictReader(f))
            cases = {row["case"] for row in rows}
            self.assertEqual(cases, {"none", "box z-0.10", "cylinder z-0.25"})
            self.assertEqual(len(rows), 3 * 2 * 2)
            for case in cases:
                sel = [row for row in rows if row["case"] == case]
                self.assertEqual(len({row["fcl_collisions"] for row in sel}), 1, case)
                for row in sel:
                    self.assertLessEqual(int(row["missed"]), int(row["fcl_collisions"]))
                    self.assertGreater(float(row["clearance_cpu_ns"]), 0.0)
            # A payload adds sample points.
            points = {row["case"]: int(row["points"]) for row in rows if row["n_theta"] == "8" and row["n_l"] == "1"}
            self.assertGreater(points["box z-0.10"], points["none"])
            self.assertIn("| case | N_theta |", open(os.path.join(tmp, "payload_study.md")).read())
            self.assertIn("**cylinder z-0.25**", r.stdout)
            png_size(os.path.join(tmp, "payload_study.png"))
            os.remove(os.path.join(tmp, "payload_study.png"))
            code, _, err = plots(tmp)
            self.assertEqual(code, 0, err)
            png_size(os.path.join(tmp, "payload_study.png"))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def test_bad_setting_is_one_error_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([sys.executable, EXAMPLE, "--out", tmp, "--small", "--n-theta", "2"],
                               capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr.splitlines()[-1], "error: --n-theta: values must be at least 3, got 2")


if __name__ == "__main__":
    unittest.main()
