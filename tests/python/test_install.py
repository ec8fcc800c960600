"""The package after `cmake --install` (its python component, into a scratch prefix): it
imports from the prefix alone, not from the build tree, and works."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from helpers import run

BUILD = os.environ["MORPHPLAN_BINARY_DIR"]


class InstallTest(unittest.TestCase):
    def test_installed_package_imports_and_runs(self):
        prefix = tempfile.mkdtemp(prefix="morphplan_pyinstall_")
        try:
            code, _, err = run(["cmake", "--install", BUILD, "--component", "python", "--prefix", prefix])
            self.assertEqual(code, 0, err)
            found = [root for root, dirs, _ in os.walk(prefix) if "morphplan" in dirs and "dist-packages" in root]
            self.assertEqual(len(found), 1, found)
            self.assertTrue(os.path.isfile(os.path.join(prefix, "share", "morphplan", "plots.py")))
            env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
            env["PYTHONPATH"] = found[0]
            script = ("import morphplan as mp, sys; assert mp.__file__.startswith(sys.argv[1]), mp.__file__; "
                      "s = mp.generate_scene('grasp_transport', 2); "
                      "print(mp.check(s, s.start['position'], 0.15).verdict, 'nmpc' in mp.plugins()['controllers'])")
            r = subprocess.run([sys.executable, "-c", script, prefix], capture_output=True, text=True, env=env,
                               cwd=prefix, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout.split(), ["free", "True"])
        finally:
            shutil.rmtree(prefix, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
