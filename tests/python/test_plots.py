"""The benchmark figures: every bench command writes its PNG beside its CSV (real runs on small
settings), the figures are drawn again from the CSV files alone (copied into an empty
directory), and the error paths (no CSV, no matplotlib) say so in one line."""

import glob
import os
import shutil
import tempfile
import unittest

from helpers import cli, plots, png_size, run, PLOTS


class BenchFiguresTest(unittest.TestCase):
    tmp = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="morphplan_plots_")
        cls.out = os.path.join(cls.tmp, "bench")
        runs = [
            ("collision", "--samples", "80", "--n-theta", "8,16", "--n-l", "1,2"),
            ("figure8", "--speeds", "1.0,1.5", "--laps", "1", "--controllers", "geometric,nmpc_enhanced"),
            ("table1", "--runs", "1"),
        ]
        cls.logs = {}
        for name, *args in runs:
            code, _, err = cli("bench", name, *args, "--out", cls.out)
            assert code == 0, (name, err)
            cls.logs[name] = err

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    FIGURES = ["table1.png", "figure8_rmse.png", "figure8_tracks.png", "figure8_error.png", "collision.png"]

    def test_bench_commands_write_their_figures(self):
        for name in self.FIGURES:
            width, height = png_size(os.path.join(self.out, name))
            self.assertGreater(width, 500, name)
            self.assertGreater(height, 300, name)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "figure8_tracks.csv")))

    def test_tracks_csv_has_every_controller(self):
        with open(os.path.join(self.out, "figure8_tracks.csv")) as f:
            header = f.readline().strip().split(",")
            names = {line.split(",")[header.index("controller")] for line in f}
        self.assertEqual(names, {"geometric", "nmpc_enhanced"})

    def test_figures_regenerated_from_the_csv_alone(self):
        fresh = os.path.join(self.tmp, "csv_only")
        os.makedirs(fresh)
        for path in glob.glob(os.path.join(self.out, "*.csv")):
            shutil.copy(path, fresh)
        code, out, err = plots(fresh)
        self.assertEqual(code, 0, err)
        self.assertEqual(sorted(os.path.basename(p) for p in out.split()), sorted(self.FIGURES))
        for name in self.FIGURES:
            png_size(os.path.join(fresh, name))
        # The command-line entry point and the bare script do the same.
        for name in self.FIGURES:
            os.remove(os.path.join(fresh, name))
        code, _, err = cli("bench", "plots", fresh)
        self.assertEqual(code, 0, err)
        for name in self.FIGURES:
            png_size(os.path.join(fresh, name))
        other = os.path.join(self.tmp, "other_out")
        os.makedirs(other)
        code, _, err = run(["/usr/bin/python3", PLOTS, fresh, "--out", other])
        self.assertEqual(code, 0, err)
        self.assertEqual(sorted(os.listdir(other)), sorted(self.FIGURES))

    def test_no_csv_is_one_error_line(self):
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty)
        code, out, err = plots(empty)
        self.assertEqual(code, 2)
        self.assertEqual(out, "")
        self.assertRegex(err, r"^error: .*empty: no benchmark CSV found \(looked for table1.csv, .*\)\n$")
        code, _, err = cli("bench", "plots", os.path.join(self.tmp, "missing"))
        self.assertEqual(code, 2)
        self.assertRegex(err, r"^error: .*missing: not a directory\n$")

    def test_malformed_csv_is_one_error_line(self):
        bad = os.path.join(self.tmp, "bad")
        os.makedirs(bad)
        with open(os.path.join(bad, "collision.csv"), "w") as f:
            f.write("scene,n_theta\nx,8\n")
        code, _, err = plots(bad)
        self.assertEqual(code, 2)
        self.assertRegex(err, r"^error: .*bad: malformed benchmark CSV")

    def test_without_matplotlib_the_bench_still_succeeds(self):
        out = os.path.join(self.tmp, "no_python")
        code, _, err = cli("bench", "collision", "--samples", "20", "--n-theta", "8", "--n-l", "1", "--out", out,
                           env={"MORPHPLAN_PYTHON": "/nonexistent/python3"})
        self.assertEqual(code, 0, err)
        self.assertIn("figures skipped: /nonexistent/python3 not found\n", err)
        self.assertTrue(os.path.isfile(os.path.join(out, "collision.csv")))
        self.assertFalse(os.path.exists(os.path.join(out, "collision.png")))
        code, _, err = cli("bench", "plots", out, env={"MORPHPLAN_PYTHON": "/nonexistent/python3"})
        self.assertEqual((code, err), (2, "error: figures: /nonexistent/python3 not found\n"))


if __name__ == "__main__":
    unittest.main()
