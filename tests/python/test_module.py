"""Every bound function of the morphplan module, against the morphplan command where one
exists (same numbers, same one-line error messages), and its error path.

Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH=<build>/python, MORPHPLAN_CLI and
MORPHPLAN_SOURCE_DIR set."""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import morphplan as mp

SOURCE = os.environ["MORPHPLAN_SOURCE_DIR"]
CLI = os.environ["MORPHPLAN_CLI"]
ROOM = os.path.join(SOURCE, "configs", "scenes", "primitives_example.yaml")
PIPELINES = os.path.join(SOURCE, "configs", "pipelines")
# A short query in the room (clear of the pillar), so a whole plan takes about a second.
START, GOAL = [1.0, 3.0, 1.5], [3.5, 3.0, 1.5]


def cli(*args):
    """Runs the morphplan command; returns (exit code, stdout, stderr)."""
    r = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300)
    return r.returncode, r.stdout, r.stderr


def cli_error(*args):
    """The one error line the command prints, without its 'error: ' prefix."""
    code, _, err = cli(*args)
    lines = [line for line in err.splitlines() if line.startswith("error: ")]
    assert code == 2 and len(lines) == 1, (code, err)
    return lines[0][len("error: "):]


def keyed(text):
    """'key value' lines as a dict."""
    return dict(line.split(" ", 1) for line in text.splitlines() if " " in line)


class SceneTest(unittest.TestCase):
    def test_load_scene_reads_the_yaml(self):
        scene = mp.load_scene(ROOM)
        self.assertEqual(scene.name, "primitives_example")
        np.testing.assert_allclose(scene.bounds_max, [12, 6, 3])
        self.assertAlmostEqual(scene.resolution, 0.05)
        np.testing.assert_allclose(scene.start["position"], [1.0, 3.0, 1.5])
        self.assertAlmostEqual(scene.goal["radius"], 0.15)
        self.assertGreater(scene.occupied_voxels, 0)

    def test_load_scene_error_is_the_cli_line(self):
        with self.assertRaises(mp.InputError) as ctx:
            mp.load_scene("/nonexistent/scene.yaml")
        self.assertEqual(str(ctx.exception), cli_error("scene", "info", "/nonexistent/scene.yaml"))
        self.assertIsInstance(ctx.exception, ValueError)
        self.assertTrue(issubclass(mp.NoSolutionError, RuntimeError))

    def test_generate_scene_matches_the_cli(self):
        scene = mp.generate_scene("grasp_transport", seed=3)
        self.assertIn("grasp_transport", mp.scene_presets())
        self.assertIsNotNone(scene.payload)
        with tempfile.TemporaryDirectory() as tmp:
            code, _, _ = cli("scene", "generate", "--preset", "grasp_transport", "--seed", "3", "--out", tmp)
            self.assertEqual(code, 0)
            _, out, _ = cli("scene", "info", os.path.join(tmp, scene.name + ".yaml"), "--field", "occupied")
            self.assertEqual(int(out.strip()), scene.occupied_voxels)
            mine = os.path.join(tmp, "mine", "copy.yaml")
            os.mkdir(os.path.dirname(mine))
            scene.save(mine)
            self.assertEqual(mp.load_scene(mine).occupied_voxels, scene.occupied_voxels)

    def test_scene_save_to_a_missing_directory(self):
        with self.assertRaisesRegex(mp.InputError, "^/nonexistent/dir/"):
            mp.load_scene(ROOM).save("/nonexistent/dir/room.yaml")

    def test_generate_scene_unknown_preset(self):
        with self.assertRaises(mp.InputError) as ctx:
            mp.generate_scene("no_such_preset")
        self.assertIn("narrow_gaps", str(ctx.exception))

    def test_payload_validates(self):
        p = mp.Payload("cylinder", size=[0.1, 0.1, 0.3], offset=[0, 0, -0.2])
        self.assertEqual(p.shape, "cylinder")
        np.testing.assert_allclose(p.offset, [0, 0, -0.2])
        with self.assertRaises(mp.InputError):
            mp.Payload("sphere")
        with self.assertRaises(mp.InputError):
            mp.Payload("box", size=[0.1, -0.1, 0.3])


class CheckTest(unittest.TestCase):
    scene = None

    @classmethod
    def setUpClass(cls):
        cls.scene = mp.load_scene(ROOM)

    def assert_same_as_cli(self, position, radius, *flags, **kwargs):
        result = mp.check(self.scene, position, radius, **kwargs)
        code, out, _ = cli("check", "--scene", ROOM, "--position", ",".join(map(str, position)),
                           "--radius", str(radius), *flags)
        fields = keyed(out)
        self.assertEqual(code, 1 if result.fcl_collision else 0)
        self.assertEqual(fields["verdict"], result.verdict)
        self.assertAlmostEqual(float(fields["clearance_m"]), result.clearance_m, places=4)
        self.assertEqual(int(fields["sample_points"]), result.sample_points)
        return result

    def test_free_and_colliding_poses_as_the_cli(self):
        free = self.assert_same_as_cli([1.0, 3.0, 1.5], 0.2)
        self.assertEqual(free.verdict, "free")
        self.assertGreater(free.clearance_m, 0.0)
        # The ring's centre in the pillar at (2.5, 2.0): a collision both ways.
        hit = self.assert_same_as_cli([2.5, 2.0, 1.5], 0.15)
        self.assertEqual(hit.verdict, "collision")
        self.assertLess(hit.clearance_m, 0.0)

    def test_payload_and_attitude_as_the_cli(self):
        r = self.assert_same_as_cli([2.5, 2.45, 1.5], 0.131, "--payload", "--roll", "20", "--n-theta", "24",
                                    payload=True, roll=20.0, n_theta=24)
        self.assertTrue(r.payload)

    def test_check_errors_are_the_cli_lines(self):
        with self.assertRaises(mp.InputError) as ctx:
            mp.check(self.scene, [1.0, 3.0, 1.5], 0.5)
        self.assertEqual(str(ctx.exception),
                         cli_error("check", "--scene", ROOM, "--position", "1,3,1.5", "--radius", "0.5"))
        with self.assertRaises(mp.InputError) as ctx:
            mp.check(self.scene, [20.0, 3.0, 1.5], 0.2)
        self.assertEqual(str(ctx.exception),
                         cli_error("check", "--scene", ROOM, "--position", "20,3,1.5", "--radius", "0.2"))
        with self.assertRaises(mp.InputError):
            mp.check(self.scene, [1.0, 3.0, 1.5], 0.2, n_theta=1)


class ClearanceTest(unittest.TestCase):
    def test_batch_equals_single_checks(self):
        scene = mp.load_scene(ROOM)
        rng = np.random.default_rng(7)
        positions = np.column_stack([rng.uniform(1.8, 3.2, 40), rng.uniform(1.3, 2.7, 40), np.full(40, 1.5)])
        radii = rng.uniform(0.131, 0.211, 40)
        clearance, collision = mp.clearance(scene, positions, radii)
        self.assertEqual(clearance.shape, (40,))
        self.assertEqual(collision.dtype, np.bool_)
        self.assertTrue(collision.any() and not collision.all())
        for i in range(0, 40, 5):
            one = mp.check(scene, positions[i], radii[i])
            self.assertAlmostEqual(clearance[i], one.clearance_m, places=9)
            self.assertEqual(bool(collision[i]), one.fcl_collision)

    def test_rotations_and_payload_change_the_answer(self):
        scene = mp.load_scene(ROOM)
        p = np.array([[2.5, 2.6, 1.5]])
        upright, _ = mp.clearance(scene, p, np.array([0.131]))
        rolled = np.array([[[1, 0, 0], [0, 0, -1], [0, 1, 0]]], dtype=float)  # 90 deg about x
        tilted, _ = mp.clearance(scene, p, np.array([0.131]), rotations=rolled)
        boxed, _ = mp.clearance(scene, p, np.array([0.131]), payload=mp.Payload("box", offset=[0, -0.3, 0]))
        self.assertNotAlmostEqual(upright[0], tilted[0], places=3)
        self.assertLess(boxed[0], upright[0])

    def test_batch_shape_errors(self):
        scene = mp.load_scene(ROOM)
        with self.assertRaisesRegex(mp.InputError, "^positions: expected an \\(N, 3\\) array$"):
            mp.clearance(scene, np.zeros((3, 2)), np.full(3, 0.2))
        with self.assertRaisesRegex(mp.InputError, "^radii: "):
            mp.clearance(scene, np.zeros((3, 3)), np.full(2, 0.2))
        with self.assertRaisesRegex(mp.InputError, "^radii: row 1 "):
            mp.clearance(scene, np.ones((3, 3)), np.array([0.2, 0.9, 0.2]))
        with self.assertRaisesRegex(mp.InputError, "^rotations: "):
            mp.clearance(scene, np.ones((3, 3)), np.full(3, 0.2), rotations=np.zeros((3, 3)))


class CollisionBenchTest(unittest.TestCase):
    def test_same_table_as_bench_collision(self):
        result = mp.collision_bench(n_theta=[8, 16], n_l=[1], samples=60, seed=2)
        np.testing.assert_array_equal(result["n_theta"], [8, 16])
        self.assertTrue((result["missed"] <= result["fcl_collisions"]).all())
        with tempfile.TemporaryDirectory() as tmp:
            code, _, _ = cli("bench", "collision", "--n-theta", "8,16", "--n-l", "1", "--samples", "60",
                             "--seed", "2", "--out", tmp)
            self.assertEqual(code, 0)
            with open(os.path.join(tmp, "collision.csv")) as f:
                theirs = f.read().splitlines()
        mine = result["csv"].splitlines()
        # Every column but the two CPU times.
        self.assertEqual([r.split(",")[:-2] for r in mine], [r.split(",")[:-2] for r in theirs])

    def test_bench_errors(self):
        with self.assertRaisesRegex(mp.InputError, "^--n-theta: values must be at least 3, got 2$"):
            mp.collision_bench(n_theta=[2], samples=10)
        with self.assertRaisesRegex(mp.InputError, "^--samples: "):
            mp.collision_bench(samples=0)


class PlanTrackTest(unittest.TestCase):
    result = None

    @classmethod
    def setUpClass(cls):
        cls.scene = mp.load_scene(ROOM)
        cls.pipeline = os.path.join(PIPELINES, "shape_adaptive.yaml")
        cls.result = mp.plan(cls.scene, cls.pipeline, start=START, goal=GOAL, seed=1)

    def test_plan_gives_metrics_and_samples(self):
        r = self.result
        self.assertTrue(r.success, r.message)
        self.assertEqual(r.status, "success")
        s = r.samples
        n = len(s["t"])
        self.assertGreater(n, 10)
        self.assertEqual(s["position"].shape, (n, 3))
        self.assertEqual(s["quaternion"].shape, (n, 4))
        np.testing.assert_allclose(s["position"][0], START, atol=1e-6)
        np.testing.assert_allclose(s["position"][-1], GOAL, atol=1e-6)
        self.assertAlmostEqual(s["t"][-1], r.metrics["duration_s"], places=6)
        self.assertTrue(((s["radius"] >= 0.131 - 1e-9) & (s["radius"] <= 0.211 + 1e-9)).all())
        self.assertEqual(r.waypoints.shape[1], 5)
        self.assertEqual(json.loads(r.to_json())["status"], "success")

    def test_plan_matches_the_cli(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "plan.json")
            code, stdout, _ = cli("plan", "--scene", ROOM, "--pipeline", self.pipeline, "--start", "1,3,1.5",
                                  "--goal", "3.5,3,1.5", "--seed", "1", "--out", out)
            self.assertEqual(code, 0)
            fields = keyed(stdout)
            for key in ("pce", "rce", "sorr", "duration_s", "min_clearance_m"):
                self.assertAlmostEqual(float(fields[key]), self.result.metrics[key], places=4, msg=key)

    def test_plan_errors_are_the_cli_lines(self):
        with self.assertRaises(mp.InputError) as ctx:
            mp.plan(self.scene, "/nonexistent/pipeline.yaml")
        with tempfile.TemporaryDirectory() as tmp:
            self.assertEqual(str(ctx.exception),
                             cli_error("plan", "--scene", ROOM, "--pipeline", "/nonexistent/pipeline.yaml",
                                       "--out", os.path.join(tmp, "p.json")))
        with self.assertRaisesRegex(mp.InputError, "^--frontend: unknown front-end 'nope'"):
            mp.plan(self.scene, self.pipeline, frontend="nope")
        with self.assertRaisesRegex(mp.InputError, "^--start: "):
            mp.plan(self.scene, self.pipeline, start=[50.0, 3.0, 1.5])
        with self.assertRaisesRegex(mp.InputError, "^/nonexistent/dir/plan.json: cannot write file$"):
            self.result.save("/nonexistent/dir/plan.json")

    def test_track_result_and_file_agree_with_the_cli(self):
        flown = mp.track(self.result, "geometric", seed=1)
        self.assertFalse(flown.diverged, flown.divergence)
        n = len(flown.t)
        self.assertGreater(n, 10)
        self.assertEqual(flown.position.shape, (n, 3))
        self.assertEqual(flown.thrusts.shape, (n, 4))
        np.testing.assert_allclose(flown.position_error, np.linalg.norm(flown.position - flown.position_ref, axis=1))
        self.assertAlmostEqual(flown.rmse_m, float(np.sqrt(np.mean(flown.position_error ** 2))), places=6)
        with tempfile.TemporaryDirectory() as tmp:
            plan_path, csv_path = os.path.join(tmp, "plan.json"), os.path.join(tmp, "track.csv")
            self.result.save(plan_path)
            code, out, _ = cli("track", "--trajectory", plan_path, "--controller", "geometric", "--out", csv_path)
            self.assertEqual(code, 0)
            self.assertAlmostEqual(float(keyed(out)["rmse_m"]), flown.rmse_m, places=5)
            from_file = mp.track(plan_path, "geometric", seed=1)
            self.assertAlmostEqual(from_file.rmse_m, flown.rmse_m, places=5)
            with open(csv_path) as f:
                self.assertEqual(f.readline(), flown.csv().splitlines(True)[0])

    def test_track_errors_are_the_cli_lines(self):
        with self.assertRaises(mp.InputError) as ctx:
            mp.track(self.result, "no_such_controller")
        with tempfile.TemporaryDirectory() as tmp:
            plan_path = os.path.join(tmp, "plan.json")
            self.result.save(plan_path)
            self.assertEqual(str(ctx.exception),
                             cli_error("track", "--trajectory", plan_path, "--controller", "no_such_controller",
                                       "--out", os.path.join(tmp, "t.csv")))
        with self.assertRaisesRegex(mp.InputError, "^/nonexistent/plan.json: "):
            mp.track("/nonexistent/plan.json", "geometric")
        front_only = mp.plan(self.scene, self.pipeline, start=START, goal=GOAL, frontend_only=True)
        with self.assertRaisesRegex(mp.InputError, "plan has no trajectory"):
            mp.track(front_only, "geometric")


class RegistryTest(unittest.TestCase):
    def test_plugins_lists_the_builtins(self):
        names = mp.plugins()
        self.assertIn("kinodynamic_astar", names["frontends"])
        self.assertIn("minco_shape_adaptive", names["optimizers"])
        self.assertEqual(sorted(names["controllers"]), names["controllers"])
        self.assertIn("nmpc_enhanced", names["controllers"])
        self.assertTrue(mp.describe("nmpc"))

    def test_registry_errors(self):
        with self.assertRaisesRegex(mp.InputError, "^/nonexistent/libplugin.so: "):
            mp.plugins(["/nonexistent/libplugin.so"])
        with self.assertRaisesRegex(mp.InputError, "^no_such_plugin: unknown plugin"):
            mp.describe("no_such_plugin")


if __name__ == "__main__":
    unittest.main()
